#include "sim/friction.hpp"

#include <cmath>

namespace ppfc::app {

GazFriction panda_friction() {
  GazFriction f;
  f.a.resize(7);
  f.alpha.resize(7);
  f.phi.resize(7);
  f.a << 0.54615, 0.87224, 0.64068, 1.2794, 0.83904, 0.30301, 0.56489;
  f.alpha << 5.1181, 9.0657, 10.136, 5.5903, 8.3469, 17.133, 10.336;
  f.phi << 0.039533, 0.025882, -0.04607, 0.036194, 0.026226, -0.021047, 0.0035526;
  return f;
}

void friction_torque(const GazFriction& f, const Eigen::Ref<const Eigen::VectorXd>& qd,
                     Eigen::Ref<Eigen::VectorXd> tau_f) {
  for (Eigen::Index j = 0; j < qd.size(); ++j) {
    const double offset = f.a(j) / (1.0 + std::exp(-f.alpha(j) * f.phi(j)));
    tau_f(j) = -offset + f.a(j) / (1.0 + std::exp(-f.alpha(j) * (qd(j) + f.phi(j))));
  }
}

}  // namespace ppfc::app
