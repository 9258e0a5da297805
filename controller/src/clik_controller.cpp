#include "ppfc/clik_controller.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "ppfc/error.hpp"
#include "ppfc/joint_command.hpp"

namespace ppfc {

namespace {

constexpr double kTaskDamping = 1e-6;  // rho^2 of the 5 x 5 task inverse
constexpr double kOvershoot = 1e-3;    // m: the last reference lies this far past the end

// a unit vector perpendicular to n, and a second one completing the basis
void basis_across(const Eigen::Vector3d& n, Eigen::Vector3d& b1, Eigen::Vector3d& b2) {
  Eigen::Index i;
  n.cwiseAbs().minCoeff(&i);
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis(i) = 1.0;
  b1 = n.cross(axis).normalized();
  b2 = n.cross(b1);
}

}  // namespace

ClikController::ClikController(RobotModel model, Path path, ClikGains gains,
                               std::unique_ptr<ExternalController> external)
    : model_(std::move(model)),
      path_(std::move(path)),
      gains_(gains),
      external_(std::move(external)),
      kin_(model_.dof()),
      task_(5, model_.dof()),
      pinv_(model_.dof(), 5),
      null_(model_.dof(), model_.dof()),
      centre_(0.5 * (model_.q_min() + model_.q_max())),
      offset_(model_.dof()) {
  if (!external_) throw Error("clik: an external controller is required");
  if (!(gains_.k_p >= 0 && gains_.k_r >= 0 && gains_.k_c >= 0 && gains_.max_lag > 0 &&
        gains_.pd_dot > 0 && gains_.dt > 0)) {
    throw Error("clik: gains must be >= 0, max_lag, pd_dot and dt positive");
  }
  // a continuous joint has no range to centre in: its zero
  for (Eigen::Index j = 0; j < centre_.size(); ++j) {
    if (!std::isfinite(centre_(j))) centre_(j) = 0.0;
  }
}

void ClikController::reset() noexcept {
  s_ref_ = 0.0;
  k0_ = 0;
  external_->reset();
}

void ClikController::reference(double s, Eigen::Vector3d& p, Eigen::Vector3d& n, int& k) const {
  // the segment holding s (the last one past the end)
  k = 0;
  while (k < path_.last_segment() && path_.arc_length(k + 1) <= s) ++k;
  const double lambda = s - path_.arc_length(k);
  p = path_.point(k) + lambda * path_.direction(k);
  n = path_.interpolated_normal(k, lambda);
}

// the task's Jacobian (its rows b1, b2 of J_p and J_r, and n of J_p) into
// task_, and its damped pseudo-inverse into pinv_
void ClikController::task_inverse(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  const auto Jp = kin_.J.topRows<3>();
  const auto Jr = kin_.J.bottomRows<3>();
  task_.row(0).noalias() = b1.transpose() * Jp;
  task_.row(1).noalias() = b2.transpose() * Jp;
  task_.row(2).noalias() = b1.transpose() * Jr;
  task_.row(3).noalias() = b2.transpose() * Jr;
  task_.row(4).noalias() = kin_.n.transpose() * Jp;
  Eigen::Matrix<double, 5, 5> gram;
  gram.noalias() = task_ * task_.transpose();
  gram.diagonal().array() += kTaskDamping;
  const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(gram);
  pinv_.noalias() = task_.transpose() * ldlt.solve(Eigen::Matrix<double, 5, 5>::Identity());
}

StepStatus ClikController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const Eigen::VectorXd& q = in.q;
  forward_kinematics(model_, q, kin_);
  out.location = path_.closest_segment(kin_.p, k0_);
  k0_ = out.location.k;
  out.command_limited = false;
  out.u.setZero();
  out.solve = SolveStats{};
  const bool complete = k0_ == path_.last_segment() && out.location.lambda >= path_.length(k0_);
  out.status = complete ? StepStatus::path_complete : StepStatus::ok;

  // the reference one period on, unless the tool trails it too far
  const double tool_arc =
      path_.arc_length(k0_) + std::clamp(out.location.lambda, 0.0, path_.length(k0_));
  if (s_ref_ - tool_arc < gains_.max_lag) {
    s_ref_ = std::min(s_ref_ + gains_.pd_dot * gains_.dt, path_.total_length() + kOvershoot);
  }
  Eigen::Vector3d p_r, n_r;
  int k_r = 0;
  reference(s_ref_, p_r, n_r, k_r);

  // the task: translation and rotation across the tool axis, and along it
  // the external controller's speed (so the null space cannot move the tool
  // along n)
  out.axial_speed = external_->axial_speed(in.reading);
  Eigen::Vector3d b1, b2;
  basis_across(kin_.n, b1, b2);
  const Eigen::Vector3d m = path_.plane_normal(k_r);
  const Eigen::Vector3d v = gains_.pd_dot * path_.direction(k_r) +
                            gains_.k_p * ((p_r - kin_.p) - m * m.dot(p_r - kin_.p));
  // the normals turn along the path at c_k about r_k (6)-(7): feed that rate forward
  const double c_k = path_.rotation_angle(k_r) / path_.length(k_r);
  const Eigen::Vector3d w =
      gains_.k_r * kin_.n.cross(n_r) + gains_.pd_dot * c_k * path_.rotation_axis(k_r);
  Eigen::Matrix<double, 5, 1> xd;
  xd << b1.dot(v), b2.dot(v), b1.dot(w), b2.dot(w), out.axial_speed;
  if (complete) xd.head<4>().setZero();
  task_inverse(b1, b2);
  // (d)'s share: the axial column; the rest and the null space's pull
  // towards the middle of every joint's range is the task's
  out.qd_ec.noalias() = pinv_.col(4) * out.axial_speed;
  out.qd_ppfc.noalias() = pinv_.leftCols<4>() * xd.head<4>();
  if (!complete) {
    null_.noalias() = -pinv_ * task_;
    null_.diagonal().array() += 1.0;
    offset_ = q - centre_;
    out.qd_ppfc.noalias() -= gains_.k_c * (null_ * offset_);
  }
  out.qd_command = out.qd_ppfc + out.qd_ec;

  // the same safety layer as the PPFC's
  const bool scaled = scale_to_velocity_limits(model_, 1.0, out.qd_command);
  const bool clipped = clip_to_position_limits(model_, q, gains_.dt, out.qd_command);
  out.command_limited = scaled || clipped;
  return out.status;
}

}  // namespace ppfc
