#pragma once

// Joint friction identified by Gaz et al. (2019) for the Panda.

#include <Eigen/Core>

namespace ppfc::app {

// tau_f(qd) = -A / (1 + exp(-alpha phi)) + A / (1 + exp(-alpha (qd + phi))) per joint
struct GazFriction {
  Eigen::VectorXd a;      // Nm
  Eigen::VectorXd alpha;  // s/rad
  Eigen::VectorXd phi;    // rad/s
};

// the identified values (docs/panda.md)
GazFriction panda_friction();

// tau_f(qd): the torque the motors spend on friction; it is zero at rest and
// has the sign of qd, so the joints feel -tau_f
void friction_torque(const GazFriction& f, const Eigen::Ref<const Eigen::VectorXd>& qd,
                     Eigen::Ref<Eigen::VectorXd> tau_f);

}  // namespace ppfc::app
