#include "surface/skin_motion.hpp"

#include <cmath>

#include "common/random.hpp"

namespace ppfc::app {

namespace {

constexpr double kMm = 1e-3;

Eigen::Vector3d vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

SkinMotion::SkinMotion(const PatientMotionParams& p, const Eigen::Matrix3d& skin_rotation,
                       std::uint64_t seed)
    : rotation_(skin_rotation),
      drift_(vec(p.drift_mm_per_min) * kMm / 60.0),
      breathing_(vec(p.breathing_amplitude_mm) * kMm),
      breathing_omega_(2.0 * M_PI / p.breathing_period_s),
      tremor_amplitude_(vec(p.tremor_rms_mm) * kMm * std::sqrt(2.0 / kTremorLines)) {
  // each axis draws its lines from its own stream, so that one axis's
  // tremor does not change when another's is switched on
  for (int axis = 0; axis < 3; ++axis) {
    if (tremor_amplitude_(axis) == 0.0) continue;
    Random random(derive_seed(seed, static_cast<std::uint64_t>(axis)));
    for (int i = 0; i < kTremorLines; ++i) {
      const double f = random.uniform(p.tremor_band_hz[0], p.tremor_band_hz[1]);
      tremor_[axis].push_back({2.0 * M_PI * f, random.uniform(0.0, 2.0 * M_PI)});
    }
  }
  moving_ = !drift_.isZero(0.0) || !breathing_.isZero(0.0) || !tremor_amplitude_.isZero(0.0);
  speed_bound_ = drift_.norm() + breathing_.norm() * breathing_omega_;
  for (int axis = 0; axis < 3; ++axis) {
    for (const Line& line : tremor_[axis]) speed_bound_ += tremor_amplitude_(axis) * line.omega;
  }
}

Eigen::Vector3d SkinMotion::displacement_in_skin_frame(double t) const {
  Eigen::Vector3d d = drift_ * t + breathing_ * std::sin(breathing_omega_ * t);
  for (int axis = 0; axis < 3; ++axis) {
    double tremor = 0.0;
    for (const Line& line : tremor_[axis]) tremor += std::sin(line.omega * t + line.phase);
    d(axis) += tremor_amplitude_(axis) * tremor;
  }
  return d;
}

Eigen::Vector3d SkinMotion::displacement(double t) const {
  if (!moving_) return Eigen::Vector3d::Zero();
  return rotation_ * displacement_in_skin_frame(t);
}

}  // namespace ppfc::app
