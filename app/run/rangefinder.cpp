#include "run/rangefinder.hpp"

#include <cmath>

#include "ppfc/error.hpp"

namespace ppfc::app {

RangefinderModel::RangefinderModel(const RangefinderSection& config, std::uint64_t seed)
    : config_(config), random_(seed) {
  if (!(config_.rate_hz > 0)) throw Error("rangefinder: rate_hz must be positive");
}

void RangefinderModel::observe(double t, double true_range) {
  // take every sample due by t on the sensor's own clock
  const double period = 1.0 / config_.rate_hz;
  while (next_sample_time_ <= t + 1e-12) {
    ++samples_;
    SensorReading r;
    const double range_mm = true_range * 1e3;
    const bool in_range =
        true_range >= 0 && range_mm >= config_.min_range_mm && range_mm <= config_.max_range_mm;
    if (in_range && !random_.bernoulli(config_.dropout_prob)) {
      double measured = range_mm + config_.noise_std_mm * random_.normal();
      if (config_.resolution_mm > 0) {
        measured = config_.resolution_mm * std::round(measured / config_.resolution_mm);
      }
      // the gap at the nozzle: the sensor sits offset_mm.z along the tool axis from the tip
      r.value = (measured + config_.offset_mm[2]) * 1e-3;
      r.valid = std::isfinite(r.value);
    }
    // a faulty driver: NaN, yet flagged valid (drawn only when enabled, so
    // that scenarios without it keep their random sequence)
    if (config_.nan_prob > 0 && random_.bernoulli(config_.nan_prob)) {
      r.value = std::nan("");
      r.valid = true;
      ++nan_samples_;
    }
    if (!r.valid) ++invalid_samples_;
    pending_.push_back({next_sample_time_ + config_.latency_ms * 1e-3, r});
    next_sample_time_ += period;
  }
  // deliver what is due
  while (!pending_.empty() && pending_.front().time <= t + 1e-12) {
    delivered_ = pending_.front().reading;
    pending_.pop_front();
  }
}

}  // namespace ppfc::app
