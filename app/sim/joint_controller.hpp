#pragma once

// The robot's own joint velocity interface. Franka's tracks a commanded joint
// velocity with an internal torque loop at 1 kHz; here that loop is a
// computed-torque controller on the plant's own dynamics (M(q) and the bias
// forces from MuJoCo), which makes every joint's error dynamics the same
// second-order system whatever the arm's pose:
//
//   tau = M(q) (qdd_ref + 2 zeta w (qd_ref - qd) + w^2 (q_ref - q)) + c(q, qd) + g(q),
//
// clipped in rate and magnitude to the Panda's torque limits. The velocity
// command of each control period is reached by a ramp over that period
// (qdd_ref constant), which is what the PPFC's model (1) assumes: a constant
// joint acceleration u from the state it measured. q_ref integrates qd_ref.
// The plant's joint friction is not compensated; the feedback rejects it.

#include <Eigen/Core>

namespace ppfc::app {

class Plant;

struct JointControllerConfig {
  double bandwidth = 2 * 3.141592653589793 * 10.0;  // w, rad/s
  double damping_ratio = 1.0;                       // zeta
  Eigen::VectorXd torque_limit;                     // Nm
  double torque_rate_limit = 1000.0;                // Nm/s
  double dt = 1e-3;                                 // s, the physics step
  double command_period = 1e-2;                     // s, over which a new command ramps in
};

// the plant's limits and time step with the given loop
JointControllerConfig joint_controller_config(const Plant& plant, double bandwidth_hz,
                                              double damping_ratio, double command_period);

// joint-steps in which a limit cut the torque
struct ClipCounts {
  long torque = 0;  // |tau| limit
  long rate = 0;    // |dtau/dt| limit
};

class JointController {
 public:
  explicit JointController(JointControllerConfig config);

  int dof() const { return static_cast<int>(torque_limit_size()); }
  const JointControllerConfig& config() const { return config_; }

  // q_ref = q, zero velocity, previous torque tau (e.g. the bias forces, so
  // that holding still needs no torque jump); clears the clip counts
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& tau);
  // the next joint velocity command: qd_ref ramps from where it is to it
  // over one command period, then holds it
  void set_velocity_command(const Eigen::Ref<const Eigen::VectorXd>& qd_cmd);

  // one physics step at the measured state, with the plant's mass matrix and
  // bias forces there; afterwards the reference moves on by dt
  const Eigen::VectorXd& update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qd,
                                const Eigen::Ref<const Eigen::VectorXd>& bias,
                                const Eigen::Ref<const Eigen::MatrixXd>& mass);

  const Eigen::VectorXd& torque() const { return tau_; }
  const Eigen::VectorXd& q_ref() const { return q_ref_; }
  const Eigen::VectorXd& qd_ref() const { return qd_ref_; }
  const Eigen::VectorXd& velocity_command() const { return qd_cmd_; }
  const ClipCounts& clip_counts() const { return clips_; }

 private:
  Eigen::Index torque_limit_size() const { return config_.torque_limit.size(); }

  JointControllerConfig config_;
  Eigen::VectorXd q_ref_, qd_ref_, qd_cmd_, qdd_ref_, tau_, accel_, wanted_;
  int ramp_steps_left_ = 0;
  ClipCounts clips_;
};

// one 1 kHz step of the robot: the controller's torque at the plant's state,
// then the plant's physics step
void step_robot(Plant& plant, JointController& controller);

}  // namespace ppfc::app
