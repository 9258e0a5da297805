// The CLIK baseline on the kinematic plant and the approach controller:
// each follows its reference to the end without allocating.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "allocation_counter.hpp"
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

// The approach (approach_controller.hpp): from a pose off the line over
// p_d,0 and tilted away from n_d,0, the tool comes to the layer height on that
// line with its axis along n_d,0, never faster than the velocity fraction
// allows, without allocating, and its own correction never moves along n.
// the baseline on the kinematic plant of the curved path: it follows the
// time-parameterised reference to the end, on the plane, along the normals
TEST(Clik, FollowsTheCurvedPathOnTheKinematicPlant) {
  const test::CurvedPathCase c = test::calibrated_curved_path_case();
  ClikController clik(c.model, c.path, ClikGains{}, std::make_unique<LayerHeightController>());
  const double dt = ClikGains{}.dt;
  ControlInput in(7);
  ControlOutput out(7);
  const ControlOutput* r = &out;
  Eigen::VectorXd& q = in.q;
  q = c.q_start;
  Kinematics kin(7);
  Rms plane, angle, gap;
  int steps = 0;
  long allocations = 0;
  for (; steps < 3000; ++steps) {
    forward_kinematics(c.model, q, kin);
    const std::optional<double> range = c.scene.range(kin.p, kin.n);
    in.reading = {range.value_or(0.0), range.has_value()};
    long during;
    {
      test::AllocationCounter counter;
      clik.update(in, out);
      during = counter.count();
    }
    allocations += during;
    if (r->status == StepStatus::path_complete) break;
    const SegmentLocation& loc = r->location;
    if (c.path.arc_length(loc.k) > 1e-3) {  // after the first millimetre
      plane.add(c.path.plane_offset(loc.k, kin.p).norm());
      const Eigen::Vector3d nd = c.path.interpolated_normal(loc.k, loc.lambda);
      angle.add(std::acos(std::clamp(kin.n.dot(nd), -1.0, 1.0)));
      if (range) gap.add(*range - 0.8e-3);
    }
    in.qd = r->qd_command;
    q += dt * in.qd;
  }
  std::printf(
      "clik: %d steps (%.2f s at pd_dot), plane rms %.4f mm, angle rms %.4f deg, gap "
      "rms %.4f mm, max %.4f mm\n",
      steps, c.path.total_length() / ClikGains{}.pd_dot, 1e3 * plane.value(),
      angle.value() * 180 / M_PI, 1e3 * gap.value(), 1e3 * gap.max);
  // measured 2026-12-24: 455 steps, plane 0.0068 mm, angle 0.0158 deg, gap
  // 0.831 mm at most; each bound within 1.5 times its value
  EXPECT_LT(steps, 680) << "the path's end was never reached";
  EXPECT_LT(plane.value(), 0.01e-3);
  EXPECT_LT(angle.value(), 0.023 * M_PI / 180);
  EXPECT_LT(gap.max, 1.24e-3);  // the 2 mm calibration error, settled by (22)
  if (test::kAllocationCounting) {
    EXPECT_EQ(allocations, 0);
  }
}

TEST(Approach, ComesDownTheLineOverTheFirstPointToTheLayerHeight) {
  const test::CurvedPathCase c = test::curved_path_case();
  Kinematics kin(7);
  // start: 6 mm up, 2 mm aside and rotated 5 deg from the layer-height pose
  Eigen::VectorXd q = c.q_start;
  q(0) += 0.004;
  q(3) += 0.02;
  q(5) -= 0.06;
  forward_kinematics(c.model, q, kin);
  const double start_gap = c.scene.range(kin.p, kin.n).value();
  ASSERT_GT(start_gap, 3e-3);

  ApproachGains gains;
  ApproachController approach(c.model, c.path.point(0), c.path.normal(0),
                              std::make_unique<LayerHeightController>(), gains);
  LayerHeightController axial_only;  // to separate qd_ec from the correction
  Eigen::VectorXd qd_ec(7);
  double worst_ratio = 0, worst_axial_leak = 0;
  long allocations = 0;
  const double dt = 0.01;
  for (int step = 0; step < 400; ++step) {
    forward_kinematics(c.model, q, kin);
    const std::optional<double> gap = c.scene.range(kin.p, kin.n);
    const SensorReading reading{gap.value_or(0.0), gap.has_value()};
    long during;
    Eigen::VectorXd qd(7);
    {
      test::AllocationCounter counter;
      const ApproachResult& r = approach.step(q, reading);
      during = counter.count();
      qd = r.qd_command;
      if (!r.command_limited) {
        // the correction alone (command minus (d)) has no velocity along n
        axial_only.joint_velocity(kin, reading, qd_ec);
        worst_axial_leak =
            std::max(worst_axial_leak, std::abs(kin.n.dot(kin.J.topRows<3>() * (qd - qd_ec))));
      }
    }
    allocations += during;
    worst_ratio =
        std::max(worst_ratio, (qd.cwiseAbs().array() / c.model.qd_max().array()).maxCoeff());
    q += dt * qd;
  }
  forward_kinematics(c.model, q, kin);
  const Eigen::Vector3d p0 = c.path.point(0), n0 = c.path.normal(0);
  const Eigen::Vector3d off_line = (kin.p - p0) - n0 * n0.dot(kin.p - p0);
  EXPECT_LT(off_line.norm(), 1e-6);
  EXPECT_LT(std::atan2(kin.n.cross(n0).norm(), kin.n.dot(n0)), 1e-6);
  EXPECT_NEAR(c.scene.range(kin.p, kin.n).value(), 0.8e-3, 1e-6);
  EXPECT_LE(worst_ratio, gains.velocity_fraction + 1e-12);
  EXPECT_LT(worst_axial_leak, 1e-10);
  if (test::kAllocationCounting) {
    EXPECT_EQ(allocations, 0);
  }
}

TEST(Approach, RefusesANonUnitNormal) {
  const test::CurvedPathCase c = test::curved_path_case();
  const auto make = [&] {
    ApproachController a(c.model, c.path.point(0), 2 * c.path.normal(0),
                         std::make_unique<LayerHeightController>());
  };
  EXPECT_THROW(make(), Error);
}

}  // namespace
}  // namespace ppfc
