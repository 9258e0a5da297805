// The solve modes (SolveMode): the real-time iteration's two phases against
// the SQP's own first step, its gradient moved to the measured state, and
// (14b,c) for that state; the deadline against Algorithm 2 when it never
// bites and when it bites at once; each mode in the kinematic closed loop
// against the converged solve, and without allocating.

#include <gtest/gtest.h>

#include <limits>

#include "allocation_counter.hpp"
#include "kinematic_loop.hpp"
#include "ppfc/iteration_budget.hpp"
#include "ppfc/path_following_controller.hpp"
#include "ppfc/qp_solver.hpp"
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

// whether an SQP iteration's line search from `from` took the full step to
// `to`: from an infeasible point always, else by Armijo's rule there
bool full_step(const Ocp& ocp, SqpSolver& sqp, const OcpInput& in, const Eigen::VectorXd& from,
               const Eigen::VectorXd& to) {
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  Eigen::VectorXd g(from.size());
  const double f0 = ocp.cost_gradient(in, from, ws, g);
  const double f1 = ocp.cost(in, to, ws);
  return sqp.constraint_violation(in, from) > 1e-12 ||
         f1 <= f0 + sqp.options().armijo * g.dot(to - from);
}

// the rti tests' instances: position limits on every third, normals tilted by up to 0.3
test::RandomInstance rti_instance(unsigned seed) {
  test::InstanceOptions io;
  io.limits = seed % 3 == 0 ? test::LimitScenario::position : test::LimitScenario::none;
  io.max_normal_tilt = 0.3;
  return test::random_instance(seed, io);
}

TEST(SolveModes, RtiIsTheSqpsFirstFullStepWhenTheStateWasPredictedExactly) {
  // the feedback's QP is the first SQP iteration's (same segments, gradient,
  // Hessian, bounds): where that iteration's line search takes the full
  // step, both land on the same mu
  int compared = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const test::RandomInstance t = rti_instance(seed);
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
    // a step onto other segments is prepared again (the next test)
    if (st.sqp_iterations != 1) continue;
    if (st.status == SolveStatus::qp_limit || status != SolveStatus::iteration_limit) continue;
    ASSERT_EQ(st.status, SolveStatus::real_time) << "seed " << seed;
    EXPECT_EQ(rti.problem().k_hat, in.k_hat) << "seed " << seed;
    if (!full_step(t.ocp, sqp, in, t.mu, mu_rti)) continue;
    ++compared;
    // to rounding: the feedback's QP starts from the active set of the same
    // QP the preparation solved for the predicted x0
    EXPECT_TRUE(test::near_relative(mu_rti, mu_sqp, 1e-10, 1e-12)) << "seed " << seed;
  }
  EXPECT_GE(compared, 5);
}

TEST(SolveModes, RtiPosesTheSegmentsItsFirstStepReachedAgain) {
  // a preparation whose step d_1 moves a stage onto another segment takes
  // it, and its feedback solves the second QP there: J's gradient and
  // Gauss-Newton Hessian at mu + d_1 for the segment sequence along it,
  // (14b,c) at mu + d_1
  int compared = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const test::RandomInstance t = rti_instance(seed);
    const Ocp& ocp = t.ocp;
    const int nv = ocp.num_variables(), nc = ocp.num_constraints();
    OcpWorkspace ws(ocp.dof(), ocp.horizon());
    // the first QP, at mu for the segments along it
    OcpInput first = t.input;
    ocp.update_segments(first, t.mu, ws);
    Eigen::VectorXd g(nv), lower(nc), upper(nc);
    Eigen::MatrixXd H(nv, nv);
    ocp.cost_gradient(first, t.mu, ws, g, &H);
    ocp.constraint_bounds(t.input, lower, upper);
    const Eigen::MatrixXd& A = ocp.constraint_matrix();
    QpSolver qp(nv, nc);
    if (qp.solve(H, g, A, lower - A * t.mu, upper - A * t.mu) != QpStatus::optimal) continue;
    const Eigen::VectorXd mu_1 = t.mu + qp.x();
    OcpInput second = first;
    ocp.update_segments(second, mu_1, ws);
    // the second, at mu_1 for the segments along it
    ocp.cost_gradient(second, mu_1, ws, g, &H);
    qp.clear_warm_start();
    if (qp.solve(H, g, A, lower - A * mu_1, upper - A * mu_1) != QpStatus::optimal) continue;
    const Eigen::VectorXd mu_2 = mu_1 + qp.x();

    SqpSolver rti(ocp, options(SolveMode::rti));
    Eigen::VectorXd mu_rti = t.mu;
    ASSERT_TRUE(rti.prepare(t.input, mu_rti)) << "seed " << seed;
    const bool changed = second.k_hat != first.k_hat;
    EXPECT_TRUE(test::near_relative(mu_rti, changed ? mu_1 : t.mu, 1e-10, 1e-12))
        << "seed " << seed;
    const SolveStats& st = rti.feedback(t.input, mu_rti);
    if (!changed || st.status != SolveStatus::real_time) continue;
    ++compared;
    EXPECT_EQ(st.sqp_iterations, 2) << "seed " << seed;
    EXPECT_EQ(rti.problem().k_hat, second.k_hat) << "seed " << seed;
    EXPECT_TRUE(test::near_relative(mu_rti, mu_2, 1e-9, 1e-11)) << "seed " << seed;
  }
  EXPECT_GE(compared, 10);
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

TEST(SolveModes, TheIterationBudgetIsTheSlowestRecentIntervalWithinTheDeadline) {
  IterationBudget budget;
  budget.start(0.0, 10.0);
  EXPECT_TRUE(budget.allows_another(2.0));  // 2 s taken, 2 s more ends at 4 <= 10
  EXPECT_TRUE(budget.allows_another(3.0));  // 1 s taken: the estimate stays 2
  EXPECT_DOUBLE_EQ(budget.estimate_s(), 2.0);
  EXPECT_FALSE(budget.allows_another(9.0));  // 6 s taken: 6 more would end at 15
  EXPECT_DOUBLE_EQ(budget.estimate_s(), 6.0);
  // an interval longer than the deadline (a preemption) is not an estimate
  budget.start(100.0, 10.0);
  EXPECT_FALSE(budget.allows_another(125.0));
  EXPECT_DOUBLE_EQ(budget.estimate_s(), 6.0);
  EXPECT_EQ(budget.samples(), 3);
  // the 6 s interval leaves the window after kWindow shorter ones
  for (int i = 0; i < IterationBudget::kWindow; ++i) {
    budget.start(0.0, 10.0);
    budget.allows_another(1.0);
  }
  EXPECT_DOUBLE_EQ(budget.estimate_s(), 1.0);
}

// a clock that advances 1 us at every read, plus a jump of jump_s at read
// number jump_at: the solver's work in units of its own clock reads
struct FakeClock {
  static inline double now_s = 0.0, jump_s = 0.0;
  static inline long reads = 0, jump_at = -1;
  static double read() {
    now_s += 1e-6 + (reads++ == jump_at ? jump_s : 0.0);
    return now_s;
  }
};

// the deadline solve of t from its guess, the QP without a warm start, so
// that every repetition does the same work on the fake clock
SolveStats deadline_solve(SqpSolver& solver, const test::RandomInstance& t, Eigen::VectorXd& mu) {
  solver.clear_warm_start();
  mu = t.mu;
  return solver.solve(t.input, mu);
}

TEST(SolveModes, TheDeadlineStopsBeforeAnIterationItCannotFinish) {
  int cut = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const test::RandomInstance t = test::random_instance(seed);
    Eigen::VectorXd mu;
    SolverOptions free_running = options(SolveMode::deadline);
    free_running.deadline_s = 1.0;
    SqpSolver full(t.ocp, free_running);
    full.set_clock(&FakeClock::read);
    const SolveStats whole = deadline_solve(full, t, mu);
    if (whole.sqp_iterations < 3) continue;
    // half the time the whole solve took: after a first solve has learned
    // the iterations' lengths, a solve ends by its deadline, having
    // stopped where one more iteration would not have
    SolverOptions half = free_running;
    half.deadline_s = 0.5 * whole.solve_time_s;
    SqpSolver solver(t.ocp, half);
    solver.set_clock(&FakeClock::read);
    deadline_solve(solver, t, mu);
    const SolveStats st = deadline_solve(solver, t, mu);
    ASSERT_EQ(st.status, SolveStatus::time_limit) << "seed " << seed;
    // past the deadline by at most the reads that follow the last
    // checkpoint (the loop's own checks and the solve's end: 3 reads)
    EXPECT_LE(st.solve_time_s, half.deadline_s + 3e-6) << "seed " << seed;
    EXPECT_LT(st.sqp_iterations, whole.sqp_iterations) << "seed " << seed;
    EXPECT_GE(st.sqp_iterations, 1) << "seed " << seed;
    EXPECT_LE(solver.constraint_violation(t.input, mu), 1e-9) << "seed " << seed;
    // a preemption of one second during a solve is not learned: the next
    // solve does the same iterations
    FakeClock::jump_s = 1.0;
    FakeClock::jump_at = FakeClock::reads + 5;
    deadline_solve(solver, t, mu);
    FakeClock::jump_at = -1;
    EXPECT_EQ(deadline_solve(solver, t, mu).sqp_iterations, st.sqp_iterations) << "seed " << seed;
    ++cut;
  }
  EXPECT_GE(cut, 5);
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
          "mode %d, k_d %.0e: plane rms %.7f mm (converged %.7f), angle rms %.6f deg "
          "(converged %.6f), %d steps (%d)\n",
          static_cast<int>(mode), config.ocp.gains.k_d, 1e3 * r.plane.value(),
          1e3 * converged.plane.value(), r.angle.value() * 180 / M_PI,
          converged.angle.value() * 180 / M_PI, r.steps, converged.steps);
      EXPECT_EQ(r.unusable, 0);
      // the path's end in as many steps (to 2 %), the same errors: rti, which
      // the clock does not cut, to 0.66 %, 1.5 times its largest difference
      // measured (2026-12-25, rti re-posing the segments its first step
      // reached: plane rms 0.2390446 mm against 0.2401115 at k_d 8e4, 0.44 %;
      // angle 0.25 % there, 0.27 % and plane 0.03 % at 8e7);
      // deadline to 2 %: how many iterations fit its 1 ms depends on the
      // machine's load (four runs of one build: 0.0 % to 0.33 % at 8e4)
      const double tolerance = mode == SolveMode::rti ? 0.0066 : 0.02;
      EXPECT_NEAR(r.steps, converged.steps, 0.02 * converged.steps);
      EXPECT_NEAR(r.plane.value(), converged.plane.value(), tolerance * converged.plane.value());
      EXPECT_NEAR(r.angle.value(), converged.angle.value(), tolerance * converged.angle.value());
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
