#pragma once

#include <cstdint>
#include <deque>

#include "common/random.hpp"
#include "ppfc/external_controller.hpp"
#include "scenario/scenario.hpp"

namespace ppfc::app {

// The distance sensor beside the nozzle (an Acuity AR-100 in the paper) as
// the controller sees it: sampled at rate_hz, delivered latency_ms late, with
// Gaussian noise, a resolution, a range window and random dropouts. Out of
// range, dropped and no-hit samples arrive as invalid readings.
class RangefinderModel {
 public:
  RangefinderModel(const RangefinderSection& config, std::uint64_t seed);

  // feed the true range (m) at time t (s); negative means no surface hit.
  // Call at least at the sensor rate; samples are taken on the sensor's clock.
  void observe(double t, double true_range);

  // the latest reading delivered (gap estimate at the nozzle: the range
  // corrected by the sensor's axial offset from the nozzle tip)
  const SensorReading& reading() const { return delivered_; }

  int invalid_samples() const { return invalid_samples_; }
  int nan_samples() const { return nan_samples_; }
  int samples() const { return samples_; }

 private:
  struct Sample {
    double time;
    SensorReading reading;
  };
  RangefinderSection config_;
  Random random_;
  double next_sample_time_ = 0.0;
  std::deque<Sample> pending_;  // taken, not delivered yet
  SensorReading delivered_;
  int invalid_samples_ = 0, nan_samples_ = 0, samples_ = 0;
};

}  // namespace ppfc::app
