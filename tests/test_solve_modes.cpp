// The solve modes (SolveMode): the real-time iteration's two phases against
// the SQP's own first step, its gradient moved to the measured state, and
// (14b,c) for that state; the deadline against Algorithm 2 when it never
// bites and when it bites at once; each mode in the kinematic closed loop
// against the converged solve, and without allocating.

#include <gtest/gtest.h>

#include <limits>

#include "allocation_counter.hpp"
#include "kinematic_loop.hpp"
#include "ppfc/path_following_controller.hpp"
#include "ppfc/sqp_solver.hpp"
#include "random_instances.hpp"

namespace ppfc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SolverOptions options(SolveMode mode) {
  SolverOptions o;
  o.time_limit_s = kInf;
  o.mode = mode;
  return o;
}

TEST(SolveModes, RtiIsTheSqpsFirstFullStepWhenTheStateWasPredictedExactly) {
  // the feedback's QP is the first SQP iteration's (same segments, gradient,
  // Hessian, bounds): where that iteration's line search takes the full
  // step, both land on the same mu, bit for bit
  int compared = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    test::InstanceOptions io;
    io.limits = seed % 3 == 0 ? test::LimitScenario::position : test::LimitScenario::none;
    io.max_normal_tilt = 0.3;
    const test::RandomInstance t = test::random_instance(seed, io);
    OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
    OcpInput in = t.input;
    t.ocp.update_segments(in, t.mu, ws);

    SolverOptions one = options(SolveMode::converged);
    one.max_sqp_iterations = 1;
    SqpSolver sqp(t.ocp, one);
    Eigen::VectorXd mu_sqp = t.mu;
    const SolveStatus status = sqp.solve_fixed_segments(in, mu_sqp);

    SqpSolver rti(t.ocp, options(SolveMode::rti));
    Eigen::VectorXd mu_rti = t.mu;
    ASSERT_TRUE(rti.prepare(t.input, mu_rti)) << "seed " << seed;
    const SolveStats& st = rti.feedback(t.input, mu_rti);
    if (st.status == SolveStatus::qp_limit || status != SolveStatus::iteration_limit) continue;
    ASSERT_EQ(st.status, SolveStatus::real_time) << "seed " << seed;
    EXPECT_EQ(rti.problem().k_hat, in.k_hat) << "seed " << seed;
    // whether the line search's first trial, the full step, passes: from an
    // infeasible guess always, else by Armijo's rule at RTI's point
    Eigen::VectorXd g(t.mu.size());
    const double f0 = t.ocp.cost_gradient(in, t.mu, ws, g);
    const double f1 = t.ocp.cost(in, mu_rti, ws);
    const bool full =
        sqp.constraint_violation(in, t.mu) > 1e-12 || f1 <= f0 + one.armijo * g.dot(mu_rti - t.mu);
    if (!full) continue;
    ++compared;
    EXPECT_TRUE(mu_rti == mu_sqp) << "seed " << seed;
  }
  EXPECT_GE(compared, 20);
}

TEST(SolveModes, RtiFeedbackMovesTheGradientToTheMeasuredState) {
  // with k_d = k_a = k_v = 0 the cost is quadratic, the Gauss-Newton model
  // exact and the gradient affine in x0: the QP prepared at a wrong
  // prediction and fed back the measured x0 is the QP prepared at it
  OcpConfig quadratic;
  quadratic.gains.k_d = quadratic.gains.k_a = quadratic.gains.k_v = 0.0;
  std::mt19937 rng(5);
  for (unsigned seed = 2; seed <= 20; seed += 2) {
    const test::RandomInstance t = test::random_instance(seed, quadratic);
    OcpInput predicted = t.input;
    for (int j = 0; j < t.ocp.dof(); ++j) {
      predicted.q0(j) += test::uniform(rng, -2e-3, 2e-3);
      predicted.qd0(j) += test::uniform(rng, -2e-2, 2e-2);
    }
    SqpSolver off(t.ocp, options(SolveMode::rti)), exact(t.ocp, options(SolveMode::rti));
    Eigen::VectorXd mu_off = t.mu, mu_exact = t.mu;
    ASSERT_TRUE(off.prepare(predicted, mu_off));
    ASSERT_TRUE(exact.prepare(t.input, mu_exact));
    ASSERT_EQ(off.feedback(t.input, mu_off).status, SolveStatus::real_time) << "seed " << seed;
    ASSERT_EQ(exact.feedback(t.input, mu_exact).status, SolveStatus::real_time);
    // the predicted state changed the step by about 1 rad/s^2; the feedback undid it
    EXPECT_TRUE(test::near_relative(mu_off, mu_exact, 1e-8, 1e-9)) << "seed " << seed;
  }
}

TEST(SolveModes, RtiStepsSatisfyTheLimitsOfTheMeasuredState) {
  // (14b,c)'s bounds are the measured x0's, whatever the prediction was
  std::mt19937 rng(7);
  int checked = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    test::InstanceOptions io;
    io.limits = seed % 2 ? test::LimitScenario::position : test::LimitScenario::velocity;
    const test::RandomInstance t = test::random_instance(seed, io);
    OcpInput predicted = t.input;
    for (int j = 0; j < t.ocp.dof(); ++j) {
      predicted.q0(j) += test::uniform(rng, -1e-3, 1e-3);
      predicted.qd0(j) += test::uniform(rng, -1e-2, 1e-2);
    }
    SqpSolver rti(t.ocp, options(SolveMode::rti));
    Eigen::VectorXd mu = t.mu;
    ASSERT_TRUE(rti.prepare(predicted, mu));
    const SolveStatus status = rti.feedback(t.input, mu).status;
    if (status != SolveStatus::real_time) continue;  // infeasible, or the QP's bound
    ++checked;
    EXPECT_LE(rti.constraint_violation(t.input, mu), 1e-9) << "seed " << seed;
  }
  EXPECT_GE(checked, 15);
}

TEST(SolveModes, AGenerousDeadlineIsTheConvergedSolve) {
  // a deadline that never bites changes nothing: the same mu, status and
  // iterations as Algorithm 2's, bit for bit
  SolverOptions late = options(SolveMode::deadline);
  late.deadline_s = 1e3;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const test::RandomInstance t = test::random_instance(seed);
    SqpSolver converged(t.ocp, options(SolveMode::converged)), deadline(t.ocp, late);
    Eigen::VectorXd a = t.mu, b = t.mu;
    const SolveStats sa = converged.solve(t.input, a);
    const SolveStats sb = deadline.solve(t.input, b);
    EXPECT_TRUE(a == b) << "seed " << seed;
    EXPECT_EQ(sa.status, sb.status) << "seed " << seed;
    EXPECT_EQ(sa.sqp_iterations, sb.sqp_iterations) << "seed " << seed;
    EXPECT_EQ(sa.cost, sb.cost) << "seed " << seed;
  }
}

TEST(SolveModes, AnExpiredDeadlineReturnsTheFirstFeasibleIterate) {
  // a deadline already past when the solve starts: a feasible guess comes
  // back as it is, an infeasible one after the one SQP step that makes it
  // feasible; either way within (14b,c)
  SolverOptions expired = options(SolveMode::deadline);
  expired.deadline_s = 1e-12;
  int stepped = 0, kept = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    test::InstanceOptions io;
    io.limits = seed % 2 ? test::LimitScenario::position : test::LimitScenario::none;
    const test::RandomInstance t = test::random_instance(seed, io);
    SqpSolver solver(t.ocp, expired);
    const bool feasible = solver.constraint_violation(t.input, t.mu) <= 1e-12;
    Eigen::VectorXd mu = t.mu;
    const SolveStats& st = solver.solve(t.input, mu);
    if (!usable(st.status)) continue;
    EXPECT_EQ(st.status, SolveStatus::time_limit)
        << "seed " << seed << ": " << to_string(st.status);
    EXPECT_EQ(st.sqp_iterations, feasible ? 0 : 1) << "seed " << seed;
    if (feasible) {
      EXPECT_TRUE(mu == t.mu) << "seed " << seed;
    }
    EXPECT_LE(solver.constraint_violation(t.input, mu), 1e-9) << "seed " << seed;
    ++(feasible ? kept : stepped);
  }
  EXPECT_GE(kept, 5);
  EXPECT_GE(stepped, 5);
}

struct LoopResult {
  test::Rms plane, angle;
  int steps = 0, unusable = 0;
  long allocations = 0;
};

// the kinematic loop over the cylinder through the calibration error,
// errors after the first second; allocations counted during each update
LoopResult run_loop(SolveMode mode, ControllerConfig config) {
  const test::CurvedPathCase c = test::calibrated_curved_path_case();
  config.solver.time_limit_s = kInf;
  config.solver.mode = mode;
  config.solver.deadline_s = 1e-3;  // generous: the sanitizers slow every step down
  PathFollowingController controller(c.model, c.path, config,
                                     std::make_unique<LayerHeightController>());
  LoopResult out;
  const double speed = config.ocp.gains.pd_dot;
  out.steps = test::run_kinematic_loop(controller, c, 2000, [&](const test::LoopSample& s) {
    if (s.step.status == StepStatus::path_complete) return;
    out.unusable += !usable(s.step.solve.status);
    const SegmentLocation& loc = s.step.location;
    if (c.path.arc_length(loc.k) < 1.0 * speed) return;
    const Kinematics& kin = s.controller.kinematics();
    out.plane.add(c.path.plane_offset(loc.k, kin.p).norm());
    const Eigen::Vector3d nd = c.path.interpolated_normal(loc.k, loc.lambda);
    out.angle.add(std::acos(std::clamp(kin.n.dot(nd), -1.0, 1.0)));
  });
  return out;
}

TEST(SolveModes, EachModeTracksTheCurvedPathAsTheConvergedSolveDoes) {
  ControllerConfig plus;
  plus.projection = Projection::task;
  plus.ocp.alignment = AlignmentNormal::reference;
  plus.ocp.gains.k_d = 8e7;
  plus.ocp.gains.k_a = 6e5;
  plus.ocp.gains.k_qd = 0.6;
  for (const ControllerConfig& config : {ControllerConfig{}, plus}) {
    const LoopResult converged = run_loop(SolveMode::converged, config);
    for (SolveMode mode : {SolveMode::rti, SolveMode::deadline}) {
      const LoopResult r = run_loop(mode, config);
      std::printf(
          "mode %d, k_d %.0e: plane rms %.5f mm (converged %.5f), angle rms %.4f deg "
          "(converged %.4f), %d steps (%d)\n",
          static_cast<int>(mode), config.ocp.gains.k_d, 1e3 * r.plane.value(),
          1e3 * converged.plane.value(), r.angle.value() * 180 / M_PI,
          converged.angle.value() * 180 / M_PI, r.steps, converged.steps);
      EXPECT_EQ(r.unusable, 0);
      EXPECT_LT(r.steps, 2000);
      EXPECT_NEAR(r.plane.value(), converged.plane.value(), 0.02 * converged.plane.value());
      EXPECT_NEAR(r.angle.value(), converged.angle.value(), 0.02 * converged.angle.value());
    }
  }
}

TEST(SolveModes, NoHeapAllocationInAnyModeDuringAThousandSteps) {
  if (!test::kAllocationCounting) GTEST_SKIP() << "AddressSanitizer owns malloc here";
  const test::CurvedPathCase c = test::curved_path_case(0.04);
  // the paper's scheme, and PPFC+'s task projection and reference alignment
  ControllerConfig plus;
  plus.projection = Projection::task;
  plus.ocp.alignment = AlignmentNormal::reference;
  for (SolveMode mode : {SolveMode::converged, SolveMode::rti, SolveMode::deadline}) {
    for (ControllerConfig config : {ControllerConfig{}, plus}) {
      config.solver.time_limit_s = kInf;
      config.solver.mode = mode;
      PathFollowingController controller(c.model, c.path, config,
                                         std::make_unique<LayerHeightController>());
      ControlInput in(7);
      ControlOutput out(7);
      in.q = c.q_start;
      for (int step = 0; step < 1000; ++step) {
        in.reading = {1.0e-3, step % 7 != 0};
        long during;
        {
          test::AllocationCounter counter;
          controller.update(in, out);
          during = counter.count();
        }
        ASSERT_EQ(during, 0) << "mode " << static_cast<int>(mode) << " step " << step;
        in.qd = out.qd_command;
        in.q += 0.01 * in.qd;
      }
    }
  }
  // the counter itself works
  test::AllocationCounter counter;
  Eigen::VectorXd* v = new Eigen::VectorXd(100);
  EXPECT_GE(counter.count(), 1);
  delete v;
}

}  // namespace
}  // namespace ppfc
