#include "run/encoders.hpp"

#include <cmath>

namespace ppfc::app {

JointEncoders::JointEncoders(const EncoderConfig& e, Eigen::VectorXd offsets, double physics_step,
                             std::uint64_t seed)
    : resolution_(e.resolution),
      noise_(e.noise_std),
      offsets_(std::move(offsets)),
      dt_(physics_step),
      random_(seed) {
  exact_ = resolution_ == 0.0 && noise_ == 0.0 && offsets_.isZero(0.0);
}

// the angles as read: offset, noise (drawn joint by joint, in order), quantisation
void JointEncoders::measure(const Eigen::VectorXd& angles) {
  q_ = angles - offsets_;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    if (noise_ > 0) q_(j) += noise_ * random_.normal();
    if (resolution_ > 0) q_(j) = resolution_ * std::round(q_(j) / resolution_);
  }
}

void JointEncoders::reset(const Eigen::VectorXd& angles) {
  measure(angles);
  previous_ = q_;
  qd_ = Eigen::VectorXd::Zero(q_.size());
}

void JointEncoders::sample(const Eigen::VectorXd& angles) {
  measure(angles);
  qd_ = (q_ - previous_) / dt_;
  previous_ = q_;
}

}  // namespace ppfc::app
