#include "sim/joint_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ppfc/error.hpp"
#include "sim/plant.hpp"

namespace ppfc::app {

JointControllerConfig joint_controller_config(const Plant& plant, double bandwidth_hz,
                                              double damping_ratio, double command_period) {
  JointControllerConfig c;
  c.bandwidth = 2 * M_PI * bandwidth_hz;
  c.damping_ratio = damping_ratio;
  c.torque_limit = plant.torque_limits();
  if (plant.torque_rate_limit() > 0) c.torque_rate_limit = plant.torque_rate_limit();
  c.dt = plant.timestep();
  c.command_period = command_period;
  return c;
}

JointController::JointController(JointControllerConfig config) : config_(std::move(config)) {
  const Eigen::Index n = config_.torque_limit.size();
  if (n == 0) throw Error("joint controller: no torque limits");
  if (!(config_.dt > 0) || !(config_.torque_rate_limit > 0) || !(config_.command_period > 0)) {
    throw Error("joint controller: dt, the command period and the torque rate limit must be "
                "positive");
  }
  // the discrete loop: explicit feedback at dt is stable for w dt well below 1
  if (!(config_.bandwidth > 0) || !(config_.damping_ratio > 0) ||
      config_.bandwidth * config_.dt * (config_.damping_ratio + 1) > 0.8) {
    throw Error("joint controller: bandwidth " + std::to_string(config_.bandwidth / (2 * M_PI)) +
                " Hz and damping ratio " + std::to_string(config_.damping_ratio) +
                " are not a stable loop at dt " + std::to_string(config_.dt) + " s");
  }
  q_ref_ = qd_ref_ = qd_cmd_ = qdd_ref_ = tau_ = accel_ = wanted_ = Eigen::VectorXd::Zero(n);
}

void JointController::reset(const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& tau) {
  q_ref_ = q;
  qd_ref_.setZero();
  qd_cmd_.setZero();
  qdd_ref_.setZero();
  ramp_steps_left_ = 0;
  tau_ = tau;
  clips_ = {};
}

void JointController::set_velocity_command(const Eigen::Ref<const Eigen::VectorXd>& qd_cmd) {
  qd_cmd_ = qd_cmd;
  ramp_steps_left_ = std::max(1, static_cast<int>(std::lround(config_.command_period / config_.dt)));
  qdd_ref_ = (qd_cmd_ - qd_ref_) / (ramp_steps_left_ * config_.dt);
}

const Eigen::VectorXd& JointController::update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                                               const Eigen::Ref<const Eigen::VectorXd>& bias,
                                               const Eigen::Ref<const Eigen::MatrixXd>& mass) {
  const double w = config_.bandwidth, kv = 2 * config_.damping_ratio * w, kp = w * w;
  accel_ = kv * (qd_ref_ - qd) + kp * (q_ref_ - q);
  if (ramp_steps_left_ > 0) accel_ += qdd_ref_;
  wanted_.noalias() = mass * accel_;
  wanted_ += bias;

  const double max_change = config_.torque_rate_limit * config_.dt;
  for (Eigen::Index j = 0; j < tau_.size(); ++j) {
    // torque rate, then torque magnitude
    double tau = std::clamp(wanted_(j), tau_(j) - max_change, tau_(j) + max_change);
    if (tau != wanted_(j)) ++clips_.rate;
    const double limited = std::clamp(tau, -config_.torque_limit(j), config_.torque_limit(j));
    if (limited != tau) ++clips_.torque;
    tau_(j) = limited;
  }

  // the reference: a ramp with constant acceleration, integrated exactly
  if (ramp_steps_left_ > 0) {
    q_ref_ += config_.dt * qd_ref_ + 0.5 * config_.dt * config_.dt * qdd_ref_;
    qd_ref_ += config_.dt * qdd_ref_;
    if (--ramp_steps_left_ == 0) qd_ref_ = qd_cmd_;
  } else {
    q_ref_ += config_.dt * qd_ref_;
  }
  return tau_;
}

void step_robot(Plant& plant, JointController& controller) {
  plant.step(controller.update(plant.q(), plant.qd(), plant.bias_forces(), plant.mass_matrix()));
}

}  // namespace ppfc::app
