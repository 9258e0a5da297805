#pragma once

// What every joint velocity command of this library goes through before it
// leaves: the damped least-squares inverse that turns a tool twist into joint
// velocities, and the safety limits (velocity and position) applied to the
// result. Allocation-free; the control steps call them every period.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "ppfc/robot_model.hpp"

namespace ppfc {

// J J^T + rho2 I of a 6 x n Jacobian, factored: J^T times its solve is the
// damped least-squares inverse J^T (J J^T + rho2 I)^-1 applied to a twist
// (or, solving the identity, the inverse itself)
Eigen::LDLT<Eigen::Matrix<double, 6, 6>> damped_gram(
    const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J, double rho2);

// scales cmd as a whole so that no joint exceeds fraction * qd_max (the
// tool keeps its direction of motion); returns true when it scaled
bool scale_to_velocity_limits(const RobotModel& model, double fraction,
                              Eigen::Ref<Eigen::VectorXd> cmd);

// clips cmd per joint so that no joint passes its position limit within dt
// from q (a joint beyond a limit may only come back); returns true when it clipped
bool clip_to_position_limits(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                             double dt, Eigen::Ref<Eigen::VectorXd> cmd);

}  // namespace ppfc
