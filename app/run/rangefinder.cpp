#include "run/rangefinder.hpp"

#include <cmath>

#include "ppfc/error.hpp"

namespace ppfc::app {

Eigen::Vector3d beam_direction(const RangefinderSection& config) {
  const Vec3& d = config.direction;
  if (d == Vec3{0.0, 0.0, 1.0}) return Eigen::Vector3d::UnitZ();
  return Eigen::Vector3d(d[0], d[1], d[2]).normalized();
}

RangefinderModel::RangefinderModel(const RangefinderSection& config, std::uint64_t seed)
    : config_(config), beam_z_(beam_direction(config).z()), random_(seed) {
  if (!(config_.rate_hz > 0)) throw Error("rangefinder: rate_hz must be positive");
  if (!(beam_z_ > 0)) throw Error("rangefinder: the beam must point towards the skin");
}

double RangefinderModel::gap_of_range(double range) const {
  return range * beam_z_ + config_.offset_mm[2] * 1e-3;
}

void RangefinderModel::observe(double t, double true_range, double tolerance) {
  // take every sample due by t on the sensor's own clock
  while (sample_due(t, tolerance)) {
    const double taken = sample_time(next_sample_);
    ++samples_;
    SensorReading r;
    const double range_mm = true_range * 1e3;
    const bool in_range =
        true_range >= 0 && range_mm >= config_.min_range_mm && range_mm <= config_.max_range_mm;
    if (in_range && !random_.bernoulli(config_.dropout_prob)) {
      double measured =
          range_mm + config_.surface_bias_mm + config_.noise_std_mm * random_.normal();
      if (config_.resolution_mm > 0) {
        measured = config_.resolution_mm * std::round(measured / config_.resolution_mm);
      }
      // the gap at the nozzle, from the mount's geometry
      r.value = (measured * beam_z_ + config_.offset_mm[2]) * 1e-3;
      r.valid = std::isfinite(r.value);
    }
    // a lost sample repeats the last valid one for hold_ms, then reads invalid
    if (r.valid) {
      last_valid_ = r;
      last_valid_time_ = taken;
    } else if (taken - last_valid_time_ <= config_.hold_ms * 1e-3 + 1e-12) {
      r = last_valid_;
    }
    // a faulty driver: NaN, yet flagged valid (drawn only when enabled, so
    // that scenarios without it keep their random sequence)
    if (config_.nan_prob > 0 && random_.bernoulli(config_.nan_prob)) {
      r.value = std::nan("");
      r.valid = true;
      ++nan_samples_;
    }
    if (!r.valid) ++invalid_samples_;
    pending_.push_back({taken + config_.latency_ms * 1e-3, r});
    ++next_sample_;
  }
  // deliver what is due by t (at t or after, to the clock's rounding)
  while (!pending_.empty() && due(pending_.front().time, t, kDueTolerance)) {
    delivered_ = pending_.front().reading;
    pending_.pop_front();
  }
}

}  // namespace ppfc::app
