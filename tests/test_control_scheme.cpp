// The control scheme of Fig. 4: projection (c), external controller (d),
// the layer-height law (22) and a kinematic closed loop (no heap allocation
// in any solve mode: test_solve_modes.cpp; the CLIK baseline and the
// approach: test_clik_approach.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "kinematic_loop.hpp"
#include "ppfc/approach_controller.hpp"
#include "ppfc/clik_controller.hpp"
#include "ppfc/error.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/path_following_controller.hpp"
#include "test_support.hpp"

namespace ppfc {
namespace {

using test::Rms;

// without the solver's wall-clock cap: iterations, not the machine's speed,
// decide what these tests see (under the sanitizers the 5 ms cap cut solves
// short)
std::unique_ptr<PathFollowingController> make_controller(const test::CurvedPathCase& c,
                                                         ControllerConfig config = {}) {
  config.solver.time_limit_s = std::numeric_limits<double>::infinity();
  return std::make_unique<PathFollowingController>(c.model, c.path, config,
                                                   std::make_unique<LayerHeightController>());
}

TEST(LayerHeight, ProportionalLawAndHoldOnInvalidReadings) {
  LayerHeightController lh({0.8e-3, 4.0, 0.02});
  // (22): a gap larger than h_d moves the nozzle towards the skin (+n)
  EXPECT_DOUBLE_EQ(lh.axial_speed({1.3e-3, true}), 4.0 * 0.5e-3);
  EXPECT_DOUBLE_EQ(lh.axial_speed({0.5e-3, true}), -4.0 * 0.3e-3);
  EXPECT_DOUBLE_EQ(lh.axial_speed({1.0, true}), 0.02);  // capped
  // dropouts, out-of-range and non-finite readings hold the height
  EXPECT_EQ(lh.axial_speed({5e-3, false}), 0.0);
  EXPECT_EQ(lh.axial_speed({std::nan(""), true}), 0.0);
  EXPECT_EQ(lh.held_steps(), 2);
}

TEST(ExternalController, JointVelocityIsAPureTranslationAlongTheToolAxis) {
  const RobotModel model = test::panda_model();
  Kinematics kin(model.dof());
  LayerHeightController lh;
  std::mt19937 rng(17);
  Eigen::VectorXd qd(model.dof());
  int exact = 0;
  for (int trial = 0; trial < 300; ++trial) {
    forward_kinematics(model, test::random_configuration(model, rng, 0.2), kin);
    const double gap = test::uniform(rng, 0.0, 3e-3);
    const double v = lh.axial_speed({gap, true});
    EXPECT_NEAR(v, 4.0 * (gap - 0.8e-3), 1e-15);
    // away from singularities the pseudo-inverse is undamped and the properties exact
    if (!axial_joint_velocity(kin.J, kin.n, v, qd)) continue;
    ++exact;
    const Eigen::Vector3d vp = kin.J.topRows<3>() * qd, w = kin.J.bottomRows<3>() * qd;
    // J_r qd_ec = 0 and J_p qd_ec = n v
    EXPECT_LE(w.norm(), 1e-10) << "trial " << trial;
    EXPECT_LE((vp - kin.n * v).norm(), 1e-10) << "trial " << trial;
  }
  EXPECT_GE(exact, 250);
}

TEST(ExternalController, DampedAtASingularity) {
  // a Jacobian of rank 5: the undamped pseudo-inverse does not exist
  std::mt19937 rng(3);
  Eigen::Matrix<double, 6, 5> left;
  Eigen::Matrix<double, 5, 7> right;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 5; ++c) left(r, c) = test::uniform(rng, -1, 1);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 7; ++c) right(r, c) = test::uniform(rng, -1, 1);
  const Eigen::Matrix<double, 6, 7> J = left * right;
  Eigen::VectorXd qd(7);
  EXPECT_FALSE(axial_joint_velocity(J, Eigen::Vector3d::UnitZ(), 1e-3, qd));
  EXPECT_TRUE(qd.allFinite());
  // bounded by |v| / rho = 1e-3 / 1e-2
  EXPECT_LE(qd.norm(), 0.1 + 1e-12);
}

TEST(ControlScheme, ProjectionRemovesMotionAlongTheToolAxis) {
  const test::CurvedPathCase c = test::curved_path_case();
  auto controller = make_controller(c);
  std::mt19937 rng(23);
  Kinematics kin(c.model.dof());
  for (int trial = 0; trial < 50; ++trial) {
    controller->reset();
    // states around the start: the tool within a few mm of the path
    ControlInput in(7);
    ControlOutput r(7);
    in.q = c.q_start;
    for (int j = 0; j < 7; ++j) {
      in.q(j) += test::uniform(rng, -0.02, 0.02);
      in.qd(j) = test::uniform(rng, -0.1, 0.1);
    }
    in.reading = {1.5e-3, true};
    const Eigen::VectorXd& q = in.q;
    controller->update(in, r);
    ASSERT_EQ(r.status, StepStatus::ok) << "trial " << trial;
    forward_kinematics(c.model, q, kin);
    const Eigen::Vector3d along = kin.J.topRows<3>() * r.qd_ppfc;
    // n^T J_p qd_f = 0
    EXPECT_LE(std::abs(kin.n.dot(along)), 1e-10) << "trial " << trial;
    // and the projection kept the rest of the motion: qd_f is not zero
    EXPECT_GT(r.qd_ppfc.norm(), 1e-6);
    // the command is the sum of (c) and (d)
    if (!r.command_limited) {
      EXPECT_TRUE(test::near_relative(r.qd_command, r.qd_ppfc + r.qd_ec, 0, 1e-15));
    }
  }
}

TEST(ControlScheme, TheTaskProjectionRemovesOnlyTheToolsVelocityAlongTheAxis) {
  // PPFC+ (c): the twist of qd_f loses its translation along n and nothing
  // else; the paper's joint-space projection also changes the other five
  const test::CurvedPathCase c = test::curved_path_case();
  ControllerConfig task;
  task.projection = Projection::task;
  auto plus = make_controller(c, task);
  auto paper = make_controller(c);
  std::mt19937 rng(29);
  Kinematics kin(c.model.dof());
  double paper_change = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    ControlInput in(7);
    ControlOutput r(7);
    in.q = c.q_start;
    for (int j = 0; j < 7; ++j) {
      in.q(j) += test::uniform(rng, -0.02, 0.02);
      in.qd(j) = test::uniform(rng, -0.1, 0.1);
    }
    in.reading = {1.5e-3, true};
    const Eigen::VectorXd& qd = in.qd;
    forward_kinematics(c.model, in.q, kin);
    for (PathFollowingController* controller : {plus.get(), paper.get()}) {
      controller->reset();
      controller->update(in, r);
      ASSERT_EQ(r.status, StepStatus::ok) << "trial " << trial;
      // (b): qd_f before (c), from the measured velocity
      const Eigen::VectorXd qd_f = qd + controller->ocp().config().dt * r.u;
      const Eigen::Matrix<double, 6, 1> planned = kin.J * qd_f, kept = kin.J * r.qd_ppfc;
      EXPECT_LE(std::abs(kin.n.dot(kept.head<3>())), 1e-10) << "trial " << trial;
      Eigen::Matrix<double, 6, 1> expected = planned;
      expected.head<3>() -= kin.n * kin.n.dot(planned.head<3>());
      const double change = (kept - expected).norm() / planned.norm();
      if (controller == plus.get()) {
        EXPECT_LE(change, 1e-9) << "trial " << trial;
      } else {
        paper_change = std::max(paper_change, change);
      }
    }
  }
  // the joint-space projection is not a task-space one
  EXPECT_GT(paper_change, 1e-3);
}

TEST(ControlScheme, TheNextU0IsTheInputTheConfigurationNames) {
  // two steps from a moving state; after each, the u_0 the controller keeps
  // for the next OCP against its definition, and the next OCP uses it
  const test::CurvedPathCase c = test::curved_path_case();
  const double dt = ControllerConfig{}.ocp.dt;
  const Eigen::VectorXd qd = Eigen::VectorXd::Constant(7, 0.02);
  for (IntegrationBase base :
       {IntegrationBase::measured_velocity, IntegrationBase::previous_command}) {
    for (PreviousInput input :
         {PreviousInput::applied, PreviousInput::optimizer, PreviousInput::commanded}) {
      ControllerConfig config;
      config.integration = base;
      config.previous_input = input;
      auto controller = make_controller(c, config);
      Eigen::VectorXd u0 = Eigen::VectorXd::Zero(7), previous_f = Eigen::VectorXd::Zero(7);
      ControlInput in(7);
      ControlOutput r(7);
      in.q = c.q_start;
      in.qd = qd;
      in.reading = {1.5e-3, true};
      for (int step = 0; step < 2; ++step) {
        controller->update(in, r);
        ASSERT_EQ(r.status, StepStatus::ok);
        // the OCP compared u_1 with what the last step left (zero on the first)
        EXPECT_EQ(controller->last_input().u0, u0) << "step " << step;
        const Eigen::VectorXd& from = base == IntegrationBase::measured_velocity ? qd : previous_f;
        Eigen::VectorXd expected;
        switch (input) {
          case PreviousInput::applied:
            expected = (r.qd_ppfc - from) / dt;
            break;
          case PreviousInput::optimizer:
            expected = r.u;
            break;
          case PreviousInput::commanded:
            expected = (r.qd_command - qd) / dt;
            break;
        }
        EXPECT_TRUE(test::near_relative(controller->next_u0(), expected, 1e-12, 1e-12))
            << "base " << static_cast<int>(base) << " input " << static_cast<int>(input) << " step "
            << step;
        // (b) integrated u_1 from that base before (c) projected it
        Kinematics kin(7);
        forward_kinematics(c.model, in.q, kin);
        const Eigen::VectorXd a = kin.J.topRows<3>().transpose() * kin.n;
        const Eigen::VectorXd f = from + dt * r.u;
        EXPECT_TRUE(
            test::near_relative(r.qd_ppfc, f - a * (a.dot(f) / a.squaredNorm()), 1e-12, 1e-14))
            << "base " << static_cast<int>(base) << " step " << step;
        u0 = controller->next_u0();
        previous_f = r.qd_ppfc;
        in.q += dt * qd;
      }
    }
  }
}

struct LoopErrors {
  Rms plane, angle, gap;
  int steps = 0, solver_failures = 0;
  double expected_duration = 0;
};

// the kinematic loop over the cylinder through the calibration error; errors
// after the first second
LoopErrors run_curved_path(const ControllerConfig& config) {
  const test::CurvedPathCase c = test::calibrated_curved_path_case();
  auto controller = make_controller(c, config);
  LoopErrors out;
  const double speed = config.ocp.gains.pd_dot;
  out.expected_duration = c.path.total_length() / speed;
  out.steps = test::run_kinematic_loop(*controller, c, 2000, [&](const test::LoopSample& s) {
    if (!usable(s.step.solve.status) && s.step.status != StepStatus::path_complete) {
      ++out.solver_failures;
    }
    const Kinematics& kin = s.controller.kinematics();
    const SegmentLocation& loc = s.step.location;
    const Path& path = s.controller.ocp().path();
    if (path.arc_length(loc.k) < 1.0 * speed) return;
    out.plane.add(path.plane_offset(loc.k, kin.p).norm());
    const Eigen::Vector3d nd = path.interpolated_normal(loc.k, loc.lambda);
    out.angle.add(std::acos(std::clamp(kin.n.dot(nd), -1.0, 1.0)));
    out.gap.add(s.gap_true - 0.8e-3);
  });
  std::printf(
      "k_qd %.2f: %d steps (%.2f s at pd_dot), plane rms %.4f mm, angle rms %.4f deg, "
      "gap rms %.4f mm max %.4f mm\n",
      config.ocp.gains.k_qd, out.steps, out.expected_duration, 1e3 * out.plane.value(),
      out.angle.value() * 180 / M_PI, 1e3 * out.gap.value(), 1e3 * out.gap.max);
  return out;
}

TEST(ControlScheme, KinematicLoopWithTableOneGains) {
  // Table I's k_qd = 6 penalises the joint velocity that turning the tool over a
  // 40 mm radius needs, so the tool lags in orientation and slows down: the
  // errors land at the level of the paper's Table II (0.266 mm, 0.595 deg)
  // (measured 2026-12-24: 562 steps, plane 0.240 mm, angle 0.351 deg, gap
  // 0.0198 mm rms; each bound within 1.5 times its value)
  const LoopErrors e = run_curved_path({});
  EXPECT_EQ(e.solver_failures, 0);
  EXPECT_LT(e.steps, 843) << "the path was not completed";
  EXPECT_LT(e.steps * 0.01, 1.5 * e.expected_duration);
  EXPECT_LT(e.plane.value(), 0.266e-3);
  EXPECT_LT(e.angle.value(), 0.52 * M_PI / 180);
  // the layer height converged from the 2 mm calibration error
  EXPECT_LT(e.gap.value(), 0.029e-3);
}

TEST(ControlScheme, KinematicLoopTracksTightlyWithLessVelocityPenalty) {
  // with k_qd ten times smaller the same loop follows the path closely and at speed
  ControllerConfig config;
  config.ocp.gains.k_qd = 0.6;
  // (measured: 464 steps, plane 0.0367 mm, angle 0.0378 deg, gap 0.0285 mm rms)
  const LoopErrors e = run_curved_path(config);
  EXPECT_EQ(e.solver_failures, 0);
  EXPECT_NEAR(e.steps * 0.01, e.expected_duration, 0.15 * e.expected_duration);
  EXPECT_LT(e.plane.value(), 0.055e-3);
  EXPECT_LT(e.angle.value(), 0.056 * M_PI / 180);
  EXPECT_LT(e.gap.value(), 0.042e-3);
}

TEST(ControlScheme, KinematicLoopWithThePlusSwitches) {
  // PPFC+: the task-space projection and the alignment at the reference
  // progress, with the stiffer weights they allow (docs/controllers.md)
  ControllerConfig config;
  config.projection = Projection::task;
  config.ocp.alignment = AlignmentNormal::reference;
  config.ocp.gains.k_d = 8e7;
  config.ocp.gains.k_a = 6e5;
  config.ocp.gains.k_qd = 0.6;
  const LoopErrors e = run_curved_path(config);
  std::printf("plus: %d steps (%.2f s expected), plane rms %.4f mm, angle rms %.4f deg\n", e.steps,
              e.expected_duration, 1e3 * e.plane.value(), e.angle.value() * 180 / M_PI);
  EXPECT_EQ(e.solver_failures, 0);
  // (measured: 450 steps, plane 0.0015 mm, angle 0.0088 deg, gap 0.0287 mm rms)
  EXPECT_NEAR(e.steps * 0.01, e.expected_duration, 0.05 * e.expected_duration);
  EXPECT_LT(e.plane.value(), 0.0022e-3);
  EXPECT_LT(e.angle.value(), 0.013 * M_PI / 180);
  EXPECT_LT(e.gap.value(), 0.043e-3);
}

// what Algorithm 2 did over the Table I kinematic loop
struct OuterLoopRecord {
  long sqp_iterations = 0;
  int most_sqp_iterations = 0;  // in one solve, over all its outer iterations
  int solves = 0, inconsistent = 0, unusable = 0;
};

OuterLoopRecord run_outer_loop(const SolverOptions& solver) {
  const test::CurvedPathCase c = test::calibrated_curved_path_case();
  ControllerConfig config;
  config.solver = solver;
  auto controller = make_controller(c, config);
  OuterLoopRecord out;
  OcpWorkspace ws(controller->ocp().dof(), controller->ocp().horizon());
  test::run_kinematic_loop(*controller, c, 2000, [&](const test::LoopSample& s) {
    if (s.step.status == StepStatus::path_complete) return;
    ++out.solves;
    out.sqp_iterations += s.step.solve.sqp_iterations;
    out.most_sqp_iterations = std::max(out.most_sqp_iterations, s.step.solve.sqp_iterations);
    if (!usable(s.step.solve.status)) {
      ++out.unusable;
      return;
    }
    // a converged solve ends on the segment sequence its solution has
    OcpInput again = s.controller.last_input();
    s.controller.ocp().update_segments(again, s.controller.solution(), ws);
    if (s.step.solve.status == SolveStatus::converged &&
        again.k_hat != s.controller.last_input().k_hat) {
      ++out.inconsistent;
    }
  });
  return out;
}

TEST(ControlScheme, AStallAtAKinkOfTheInterpolationEndsTheSqp) {
  // where a stage's lambda sits at a clamp of (7), the line search used to
  // halve its step for 30 iterations; the stall test ends the inner SQP and
  // Algorithm 2 moves on (49 -> 13 SQP iterations in the slowest solve here,
  // with the segments re-evaluated after each step; 30 -> 16 as listed,
  // with the Hessian kept over full steps; 38 -> 18 before)
  const int with_stall = run_outer_loop({}).most_sqp_iterations;
  SolverOptions no_stall;
  no_stall.stall_tolerance = 0.0;
  const int without = run_outer_loop(no_stall).most_sqp_iterations;
  std::printf("most SQP iterations in one solve: %d with the stall test, %d without\n", with_stall,
              without);
  EXPECT_LE(with_stall, 25);
  EXPECT_GE(without - with_stall, 10);
}

TEST(ControlScheme, SegmentsEachStepEndsOnItsOwnSegmentsInFewerIterations) {
  // Algorithm 2 taking up a new segment sequence as soon as an SQP step
  // changes it (the default) against the listing's loop, which first
  // solves each inner problem to the end
  SolverOptions as_listed;
  as_listed.segments_each_step = false;
  const OuterLoopRecord each = run_outer_loop({}), listed = run_outer_loop(as_listed);
  std::printf(
      "SQP iterations over %d solves: %ld with the segments after each step, %ld as "
      "listed; converged on other segments than their own: %d, %d\n",
      each.solves, each.sqp_iterations, listed.sqp_iterations, each.inconsistent,
      listed.inconsistent);
  EXPECT_EQ(each.unusable, 0);
  EXPECT_EQ(listed.unusable, 0);
  EXPECT_EQ(each.inconsistent, 0);
  EXPECT_EQ(listed.inconsistent, 0);
  EXPECT_LT(each.sqp_iterations, listed.sqp_iterations);
}

}  // namespace
}  // namespace ppfc
