#include "sim/joint_controller.hpp"

#include <algorithm>
#include <string>

#include "ppfc/error.hpp"
#include "sim/plant.hpp"

namespace ppfc::app {

// libfranka's joint impedance example gains (600 ... 50 Nm/rad, 50 ... 15
// Nm s/rad, the scenario defaults) track a 0.1 rad/s sinusoid sent every
// 10 ms with 4.1e-3 rad/s RMS error on this model; four times the stiffness
// and twice the damping bring it to 1.6e-3 rad/s without torque clipping.
// With the armature of 0.1 kg m^2, D dt / M stays below 0.5 on every joint
// (0.29 on joint 7), far inside the explicit-damping stability bound of 2.
Eigen::VectorXd tuned_joint_stiffness() {
  Eigen::VectorXd k(7);
  k << 2400, 2400, 2400, 2400, 1000, 600, 200;
  return k;
}

Eigen::VectorXd tuned_joint_damping() {
  Eigen::VectorXd d(7);
  d << 100, 100, 100, 100, 60, 50, 30;
  return d;
}

JointControllerConfig joint_controller_config(const Plant& plant,
                                              const Eigen::Ref<const Eigen::VectorXd>& stiffness,
                                              const Eigen::Ref<const Eigen::VectorXd>& damping) {
  JointControllerConfig c;
  c.stiffness = stiffness;
  c.damping = damping;
  c.torque_limit = plant.torque_limits();
  if (plant.torque_rate_limit() > 0) c.torque_rate_limit = plant.torque_rate_limit();
  c.dt = plant.timestep();
  return c;
}

JointController::JointController(JointControllerConfig config) : config_(std::move(config)) {
  const Eigen::Index n = config_.stiffness.size();
  if (config_.damping.size() != n || config_.torque_limit.size() != n) {
    throw Error("joint controller: stiffness, damping and torque limits for " + std::to_string(n) +
                ", " + std::to_string(config_.damping.size()) + " and " +
                std::to_string(config_.torque_limit.size()) + " joints");
  }
  if (!(config_.dt > 0) || !(config_.torque_rate_limit > 0)) {
    throw Error("joint controller: dt and the torque rate limit must be positive");
  }
  q_ref_ = Eigen::VectorXd::Zero(n);
  qd_cmd_ = Eigen::VectorXd::Zero(n);
  tau_ = Eigen::VectorXd::Zero(n);
}

void JointController::reset(const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& tau) {
  q_ref_ = q;
  qd_cmd_.setZero();
  tau_ = tau;
  clips_ = {};
}

void JointController::set_velocity_command(const Eigen::Ref<const Eigen::VectorXd>& qd_cmd) {
  qd_cmd_ = qd_cmd;
}

const Eigen::VectorXd& JointController::update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                                               const Eigen::Ref<const Eigen::VectorXd>& bias) {
  const double max_change = config_.torque_rate_limit * config_.dt;
  for (Eigen::Index j = 0; j < q_ref_.size(); ++j) {
    // joint impedance around the integrated reference, plus bias compensation
    const double wanted = config_.stiffness(j) * (q_ref_(j) - q(j)) +
                          config_.damping(j) * (qd_cmd_(j) - qd(j)) + bias(j);
    // torque rate, then torque magnitude
    double tau = std::clamp(wanted, tau_(j) - max_change, tau_(j) + max_change);
    if (tau != wanted) ++clips_.rate;
    const double limited = std::clamp(tau, -config_.torque_limit(j), config_.torque_limit(j));
    if (limited != tau) ++clips_.torque;
    tau_(j) = limited;
  }
  q_ref_ += config_.dt * qd_cmd_;
  return tau_;
}

void step_robot(Plant& plant, JointController& controller) {
  plant.step(controller.update(plant.q(), plant.qd(), plant.bias_forces()));
}

}  // namespace ppfc::app
