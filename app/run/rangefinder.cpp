#include "run/rangefinder.hpp"

#include <cmath>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// the readout's unit, mm, in m and back
constexpr double kReadoutPerMetre = 1e3, kMetresPerReadout = 1e-3;

}  // namespace

RangefinderModel::RangefinderModel(const RangefinderConfig& config, std::uint64_t seed)
    : config_(config), beam_z_(config.direction.z()), random_(seed) {
  if (!(config_.rate > 0)) throw Error("rangefinder: rate_hz must be positive");
  if (!(beam_z_ > 0)) throw Error("rangefinder: the beam must point towards the skin");
}

double RangefinderModel::gap_of_range(double range) const {
  return range * beam_z_ + config_.offset.z();
}

void RangefinderModel::observe(double t, double true_range, double tolerance) {
  // take every sample due by t on the sensor's own clock
  const double period = 1.0 / config_.rate;
  const RangefinderConfig::Readout& device = config_.readout;
  while (sample_due(t, tolerance)) {
    ++samples_;
    SensorReading r;
    const double range_mm = true_range * kReadoutPerMetre;
    const bool in_range =
        true_range >= 0 && range_mm >= device.min_range_mm && range_mm <= device.max_range_mm;
    if (in_range && !random_.bernoulli(config_.dropout_prob)) {
      double measured = range_mm + device.surface_bias_mm + device.noise_std_mm * random_.normal();
      if (device.resolution_mm > 0) {
        measured = device.resolution_mm * std::round(measured / device.resolution_mm);
      }
      // the gap at the nozzle, from the mount's geometry
      r.value = (measured * beam_z_ + device.mount_z_mm) * kMetresPerReadout;
      r.valid = std::isfinite(r.value);
    }
    // a lost sample repeats the last valid one for hold_ms, then reads invalid
    if (r.valid) {
      last_valid_ = r;
      last_valid_time_ = next_sample_time_;
    } else if (next_sample_time_ - last_valid_time_ <= config_.hold + 1e-12) {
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
    pending_.push_back({next_sample_time_ + config_.latency, r});
    next_sample_time_ += period;
  }
  // deliver what is due
  while (!pending_.empty() && pending_.front().time <= t + 1e-12) {
    delivered_ = pending_.front().reading;
    pending_.pop_front();
  }
}

}  // namespace ppfc::app
