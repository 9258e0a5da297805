#pragma once

#include <Eigen/Core>

#include "ppfc/robot_model.hpp"

namespace ppfc::app {

struct IkResult {
  Eigen::VectorXd q;
  double position_error = 0.0;  // m
  double axis_error = 0.0;      // rad
  int iterations = 0;
  bool converged = false;
};

// A joint configuration that puts the tool at p with its axis along n (5 DoF;
// the rotation about n and the arm's redundancy stay near q_seed), inside the
// model's limits: damped least squares with a null-space pull towards q_seed.
IkResult solve_tool_ik(const RobotModel& model, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                       const Eigen::VectorXd& q_seed, int max_iterations = 500);

}  // namespace ppfc::app
