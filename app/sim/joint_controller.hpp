#pragma once

// The robot's own joint velocity interface, as Franka's: at every physics
// step a joint impedance loop around a reference that integrates the
// commanded velocity, plus MuJoCo's gravity and Coriolis torques, clipped to
// the torque and torque-rate limits.

#include <Eigen/Core>

namespace ppfc::app {

class Plant;

struct JointControllerConfig {
  Eigen::VectorXd stiffness;          // K, Nm/rad
  Eigen::VectorXd damping;            // D, Nm s/rad
  Eigen::VectorXd torque_limit;       // Nm
  double torque_rate_limit = 1000.0;  // Nm/s
  double dt = 1e-3;                   // s, the physics step
};

// gains tuned for velocity tracking on the scene's Panda (see the .cpp)
Eigen::VectorXd tuned_joint_stiffness();
Eigen::VectorXd tuned_joint_damping();

// the plant's limits and time step with the given gains
JointControllerConfig joint_controller_config(const Plant& plant,
                                              const Eigen::Ref<const Eigen::VectorXd>& stiffness,
                                              const Eigen::Ref<const Eigen::VectorXd>& damping);

// joint-steps in which a limit cut the torque
struct ClipCounts {
  long torque = 0;  // |tau| limit
  long rate = 0;    // |dtau/dt| limit
};

class JointController {
 public:
  explicit JointController(JointControllerConfig config);

  int dof() const { return static_cast<int>(q_ref_.size()); }
  const JointControllerConfig& config() const { return config_; }

  // q_ref = q, zero command, previous torque tau (e.g. the bias forces, so
  // that holding still needs no torque jump); clears the clip counts
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& tau);
  // the joint velocity command, held until the next call
  void set_velocity_command(const Eigen::Ref<const Eigen::VectorXd>& qd_cmd);

  // one physics step: tau = K (q_ref - q) + D (qd_cmd - qd) + bias, limited
  // in rate, then in magnitude; afterwards q_ref += dt qd_cmd
  const Eigen::VectorXd& update(const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qd,
                                const Eigen::Ref<const Eigen::VectorXd>& bias);

  const Eigen::VectorXd& torque() const { return tau_; }
  const Eigen::VectorXd& q_ref() const { return q_ref_; }
  const Eigen::VectorXd& velocity_command() const { return qd_cmd_; }
  const ClipCounts& clip_counts() const { return clips_; }

 private:
  JointControllerConfig config_;
  Eigen::VectorXd q_ref_, qd_cmd_, tau_;
  ClipCounts clips_;
};

// one 1 kHz step of the robot: the controller's torque at the plant's state,
// then the plant's physics step
void step_robot(Plant& plant, JointController& controller);

}  // namespace ppfc::app
