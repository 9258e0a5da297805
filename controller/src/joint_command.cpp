#include "ppfc/joint_command.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc {

Eigen::LDLT<Eigen::Matrix<double, 6, 6>> damped_gram(
    const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J, double rho2) {
  Eigen::Matrix<double, 6, 6> JJt;
  JJt.noalias() = J * J.transpose();
  JJt.diagonal().array() += rho2;
  return Eigen::LDLT<Eigen::Matrix<double, 6, 6>>(JJt);
}

bool scale_to_velocity_limits(const RobotModel& model, double fraction,
                              Eigen::Ref<Eigen::VectorXd> cmd) {
  double ratio = 0.0;
  for (Eigen::Index j = 0; j < cmd.size(); ++j) {
    ratio = std::max(ratio, std::abs(cmd(j)) / (fraction * model.qd_max()(j)));
  }
  if (!(ratio > 1.0)) return false;
  cmd /= ratio;
  return true;
}

bool clip_to_position_limits(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                             double dt, Eigen::Ref<Eigen::VectorXd> cmd) {
  bool clipped_any = false;
  for (Eigen::Index j = 0; j < cmd.size(); ++j) {
    const double hi = (model.q_max()(j) - q(j)) / dt, lo = (model.q_min()(j) - q(j)) / dt;
    const double clipped = std::clamp(cmd(j), std::min(lo, 0.0), std::max(hi, 0.0));
    if (clipped != cmd(j)) {
      cmd(j) = clipped;
      clipped_any = true;
    }
  }
  return clipped_any;
}

}  // namespace ppfc
