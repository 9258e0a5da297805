#include "ppfc/external_controller.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "ppfc/error.hpp"
#include "ppfc/joint_command.hpp"

namespace ppfc {

bool twist_joint_velocity(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J,
                          const Eigen::Matrix<double, 6, 1>& twist, Eigen::Ref<Eigen::VectorXd> qd,
                          double singular_threshold, double max_damping) {
  // damped least squares with damping only near a singularity (Nakamura & Hanafusa)
  Eigen::Matrix<double, 6, 6> JJt;
  JJt.noalias() = J * J.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(JJt, Eigen::EigenvaluesOnly);
  const double sigma_min = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  double rho2 = 0.0;
  if (sigma_min < singular_threshold) {
    const double ratio = sigma_min / singular_threshold;
    rho2 = (1.0 - ratio * ratio) * max_damping * max_damping;
  }
  const Eigen::Matrix<double, 6, 1> w = damped_gram(J, rho2).solve(twist);
  qd.noalias() = J.transpose() * w;
  return rho2 == 0.0;
}

bool axial_joint_velocity(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J,
                          const Eigen::Vector3d& n, double v, Eigen::Ref<Eigen::VectorXd> qd,
                          double singular_threshold, double max_damping) {
  Eigen::Matrix<double, 6, 1> twist;
  twist << n * v, Eigen::Vector3d::Zero();
  return twist_joint_velocity(J, twist, qd, singular_threshold, max_damping);
}

double ExternalController::joint_velocity(const Kinematics& kin, const SensorReading& reading,
                                          Eigen::Ref<Eigen::VectorXd> qd_ec) noexcept {
  const double v = axial_speed(reading);
  axial_joint_velocity(kin.J, kin.n, v, qd_ec);
  return v;
}

LayerHeightController::LayerHeightController(LayerHeightGains gains) : gains_(gains) {
  if (!(gains_.gain >= 0.0) || !std::isfinite(gains_.gain)) {
    throw Error("layer height: gain must be finite and >= 0, found " + std::to_string(gains_.gain));
  }
  if (!(gains_.target > 0.0) || !std::isfinite(gains_.target)) {
    throw Error("layer height: target must be positive, found " + std::to_string(gains_.target));
  }
  if (!(gains_.max_speed > 0.0)) {
    throw Error("layer height: max_speed must be positive, found " +
                std::to_string(gains_.max_speed));
  }
}

// (22)
double LayerHeightController::axial_speed(const SensorReading& reading) noexcept {
  if (!reading.valid || !std::isfinite(reading.value)) {
    ++held_steps_;
    return 0.0;
  }
  const double v = gains_.gain * (reading.value - gains_.target);
  return std::clamp(v, -gains_.max_speed, gains_.max_speed);
}

}  // namespace ppfc
