#pragma once

#include <Eigen/Core>

#include "ppfc/robot_model.hpp"

namespace ppfc {

// One reading of the feedback signal s of Fig. 4 (d): for the layer-height
// controller, the distance from the nozzle to the surface along n.
struct SensorReading {
  double value = 0.0;  // m
  bool valid = false;  // false on a dropout, an out-of-range or a non-finite reading
};

// Joint velocities whose tool twist J qd is the given one (linear; angular),
// by the pseudo-inverse J^T (J J^T + rho^2 I)^-1 with a damping rho that is
// zero unless J is close to singular (then the twist holds only
// approximately). Returns false when damping was needed.
bool twist_joint_velocity(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J,
                          const Eigen::Matrix<double, 6, 1>& twist, Eigen::Ref<Eigen::VectorXd> qd,
                          double singular_threshold = 1e-3, double max_damping = 1e-2);

// Joint velocities whose tool twist is a pure translation v along n:
// J qd = [n v; 0], by the pseudo-inverse J^T (J J^T + rho^2 I)^-1, with a
// damping rho that is zero unless J is close to singular (then J_r qd = 0 and
// J_p qd || n hold only approximately). Returns false when damping was needed.
bool axial_joint_velocity(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J,
                          const Eigen::Vector3d& n, double v, Eigen::Ref<Eigen::VectorXd> qd,
                          double singular_threshold = 1e-3, double max_damping = 1e-2);

// Fig. 4 (d): the controller that owns the translation along the tool axis.
// Implementations choose the axial speed; the base class resolves it into
// joint velocities with J_p qd_ec || n and J_r qd_ec = 0.
class ExternalController {
 public:
  virtual ~ExternalController() = default;

  // tool speed along n (m/s; positive moves the nozzle towards the surface)
  virtual double axial_speed(const SensorReading& reading) noexcept = 0;
  virtual void reset() noexcept {}

  // qd_ec for the current kinematics; returns the axial speed used
  double joint_velocity(const Kinematics& kin, const SensorReading& reading,
                        Eigen::Ref<Eigen::VectorXd> qd_ec) noexcept;
};

struct LayerHeightGains {
  double target = 0.8e-3;   // h_d, m
  double gain = 4.0;        // k_lh, 1/s
  double max_speed = 0.02;  // |pdot_ec| cap, m/s
};

// (22): pdot_ec = n k_lh (h_m - h_d). On an invalid reading it holds: the
// axial speed is zero until a valid reading arrives, so a dropout or an
// out-of-range value never makes the nozzle jump.
class LayerHeightController final : public ExternalController {
 public:
  explicit LayerHeightController(LayerHeightGains gains = {});
  double axial_speed(const SensorReading& reading) noexcept override;
  const LayerHeightGains& gains() const { return gains_; }
  // readings refused since construction or reset()
  int held_steps() const { return held_steps_; }
  void reset() noexcept override { held_steps_ = 0; }

 private:
  LayerHeightGains gains_;
  int held_steps_ = 0;
};

}  // namespace ppfc
