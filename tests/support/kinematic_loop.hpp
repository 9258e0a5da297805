#pragma once

// A kinematic closed loop for the controller before the MuJoCo testbed:
// the joints follow the commanded velocity exactly, the surface is a
// cylinder (a forearm seen from above) and a rangefinder along the tool axis
// measures the gap to the true surface, which the camera saw shifted by a
// calibration error.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include "ppfc/path_following_controller.hpp"
#include "test_support.hpp"

namespace ppfc::test {

// RMS of a recorded signal
struct Rms {
  double sum = 0;
  int count = 0;
  double max = 0;
  void add(double x) {
    sum += x * x;
    ++count;
    max = std::max(max, std::abs(x));
  }
  double value() const { return std::sqrt(sum / std::max(count, 1)); }
};

struct CylinderScene {
  Eigen::Vector3d centre;                                       // a point on the axis
  Eigen::Vector3d axis;                                         // unit
  double radius = 0.04;                                         // m
  Eigen::Vector3d calibration_error = Eigen::Vector3d::Zero();  // true = perceived + this

  // distance along the unit ray (origin o, direction d) to the true surface
  std::optional<double> range(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    const Eigen::Vector3d c = centre + calibration_error;
    // |(o + t d - c) x axis| = radius
    const Eigen::Vector3d w = (o - c) - axis * axis.dot(o - c);
    const Eigen::Vector3d v = d - axis * axis.dot(d);
    const double a = v.squaredNorm(), b = 2 * w.dot(v), cc = w.squaredNorm() - radius * radius;
    const double disc = b * b - 4 * a * cc;
    if (a < 1e-15 || disc < 0) return std::nullopt;
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    if (t < 0) return std::nullopt;
    return t;
  }
};

struct CurvedPathCase {
  RobotModel model;
  Path path;
  CylinderScene scene;
  Eigen::VectorXd q_start;
};

// A path over the top of a cylinder under the Panda's ready pose: the tool
// starts above its first point at the layer height, and the normals turn by
// arc / radius along it (34 deg for the defaults), with a sideways wave.
inline CurvedPathCase curved_path_case(
    double arc = 0.024, double spacing = 5e-4, double height = 0.8e-3,
    const Eigen::Vector3d& calibration_error = Eigen::Vector3d(0, 0, 0), double wave = 3e-3) {
  RobotModel model = panda_model();
  const Eigen::VectorXd q = panda_ready_pose();
  Kinematics kin(model.dof());
  forward_kinematics(model, q, kin);
  CylinderScene scene;
  scene.axis = Eigen::Vector3d::UnitY();
  // the surface's top under the tool, height below it along n = -z
  const Eigen::Vector3d top = kin.p + height * kin.n;
  scene.centre = top - scene.radius * Eigen::Vector3d::UnitZ();
  scene.calibration_error = calibration_error;
  const int points = static_cast<int>(arc / spacing) + 1;
  Eigen::Matrix3Xd p(3, points), n(3, points);
  for (int k = 0; k < points; ++k) {
    const double s = k * spacing;
    const double phi = s / scene.radius;
    const Eigen::Vector3d outward(std::sin(phi), 0, std::cos(phi));
    p.col(k) = scene.centre + scene.radius * outward +
               Eigen::Vector3d(0, wave * std::sin(2 * M_PI * s / arc), 0);
    n.col(k) = -outward;
  }
  return {std::move(model), Path(p, n), scene, q};
}

// curved_path_case's path seen through a 2 mm calibration error, mostly along
// the surface normal: the loop of the control-scheme tests and ppfc-bench --kinematic
inline CurvedPathCase calibrated_curved_path_case() {
  return curved_path_case(0.024, 5e-4, 0.8e-3, Eigen::Vector3d(0.3e-3, 0.2e-3, -1.97e-3));
}

struct LoopSample {
  const ControlOutput& step;
  const PathFollowingController& controller;
  const Eigen::VectorXd& q;
  const Eigen::VectorXd& qd;
  double gap_true;  // m, along n to the true surface, NaN without a hit
};

// Runs the controller on the kinematic plant until the path is done or
// max_steps; calls observe after every step.
inline int run_kinematic_loop(PathFollowingController& controller, const CurvedPathCase& c,
                              int max_steps,
                              const std::function<void(const LoopSample&)>& observe = {}) {
  const double dt = controller.ocp().config().dt;
  ControlInput in(controller.dof());
  ControlOutput out(controller.dof());
  in.q = c.q_start;
  Kinematics kin(controller.dof());
  int steps = 0;
  for (; steps < max_steps; ++steps) {
    forward_kinematics(controller.ocp().model(), in.q, kin);
    const std::optional<double> gap = c.scene.range(kin.p, kin.n);
    in.reading.valid = gap.has_value();
    in.reading.value = gap.value_or(0.0);
    controller.update(in, out);
    if (observe) observe({out, controller, in.q, in.qd, gap.value_or(std::nan(""))});
    if (out.status == StepStatus::path_complete) break;
    in.qd = out.qd_command;
    in.q += dt * in.qd;
  }
  return steps;
}

}  // namespace ppfc::test
