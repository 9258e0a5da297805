#pragma once

// How fast the robot's joint loop can be at a given physics step. The loop
// (sim/joint_controller.hpp) cancels the arm's dynamics, so each joint's
// tracking error e obeys e'' + 2 zeta w e' + w^2 e = 0, with the torque held
// over each step and MuJoCo's semi-implicit integration (velocity first,
// then position from the new velocity):
//
//   z^2 + (2 zeta w dt + w^2 dt^2 - 2) z + (1 - 2 zeta w dt) = 0,
//
// stable (Jury) when 2 zeta w dt < 2 and 4 - 4 zeta w dt - w^2 dt^2 > 0,
// that is w dt < min(1 / zeta, 2 (sqrt(zeta^2 + 1) - zeta)).
// Header-only: the scenario checks refuse what the joint controller would.

#include <algorithm>
#include <cmath>

namespace ppfc::app {

// the accepted fraction of the stability limit: a margin for what the error
// model leaves out (friction, torque limits)
inline constexpr double kJointLoopMargin = 0.8;

// the largest bandwidth (Hz) the loop accepts at this damping ratio and step
inline double max_joint_bandwidth_hz(double damping_ratio, double dt) {
  const double limit = std::min(
      1.0 / damping_ratio, 2.0 * (std::sqrt(damping_ratio * damping_ratio + 1.0) - damping_ratio));
  return kJointLoopMargin * limit / (2.0 * 3.14159265358979323846 * dt);
}

}  // namespace ppfc::app
