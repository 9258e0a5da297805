#include "ppfc/approach_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ppfc/error.hpp"
#include "ppfc/joint_command.hpp"

namespace ppfc {

ApproachResult::ApproachResult(int dof) : qd_command(Eigen::VectorXd::Zero(dof)) {}

ApproachController::ApproachController(RobotModel model, const Eigen::Vector3d& point,
                                       const Eigen::Vector3d& normal,
                                       std::unique_ptr<ExternalController> external,
                                       ApproachGains gains)
    : model_(std::move(model)),
      point_(point),
      normal_(normal),
      gains_(gains),
      external_(std::move(external)),
      kin_(model_.dof()),
      qd_ec_(Eigen::VectorXd::Zero(model_.dof())),
      result_(model_.dof()) {
  if (!point.allFinite() || !normal.allFinite() || std::abs(normal.norm() - 1.0) > 1e-9) {
    throw Error("approach: the target point must be finite and the normal a unit vector");
  }
  if (!external_) throw Error("approach: an external controller is required");
  if (!(gains.k_p >= 0 && gains.k_r >= 0 && gains.max_linear_speed > 0 &&
        gains.velocity_fraction > 0 && gains.velocity_fraction <= 1 && gains.dt > 0)) {
    throw Error(
        "approach: gains must be >= 0, max_linear_speed > 0 and velocity_fraction in "
        "(0, 1], found velocity_fraction " +
        std::to_string(gains.velocity_fraction));
  }
}

const ApproachResult& ApproachController::step(const Eigen::Ref<const Eigen::VectorXd>& q,
                                               const SensorReading& reading) noexcept {
  forward_kinematics(model_, q, kin_);
  const Eigen::Vector3d& n = kin_.n;

  // lateral: towards the approach line, orthogonal to the current axis
  const Eigen::Vector3d off_line = (point_ - kin_.p) - normal_ * normal_.dot(point_ - kin_.p);
  result_.lateral_error = off_line.norm();
  Eigen::Vector3d v = gains_.k_p * ((point_ - kin_.p) - n * n.dot(point_ - kin_.p));
  if (v.norm() > gains_.max_linear_speed) v *= gains_.max_linear_speed / v.norm();
  // the axis turns with omega x n; omega = k_r n x n_d closes the angle
  const Eigen::Vector3d axis_cross = n.cross(normal_);
  result_.axis_error = std::atan2(axis_cross.norm(), n.dot(normal_));
  Eigen::Matrix<double, 6, 1> twist;
  twist << v, gains_.k_r * axis_cross;
  twist_joint_velocity(kin_.J, twist, result_.qd_command);

  result_.axial_speed = external_->joint_velocity(kin_, reading, qd_ec_);
  result_.qd_command += qd_ec_;

  // one scale for every joint keeps the direction of the tool's motion
  if (!result_.qd_command.allFinite()) {
    result_.qd_command.setZero();
    result_.command_limited = true;
  } else {
    result_.command_limited =
        scale_to_velocity_limits(model_, gains_.velocity_fraction, result_.qd_command);
  }
  if (clip_to_position_limits(model_, q, gains_.dt, result_.qd_command)) {
    result_.command_limited = true;
  }
  return result_;
}

}  // namespace ppfc
