#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <deque>

#include "common/random.hpp"
#include "ppfc/external_controller.hpp"
#include "scenario/scenario.hpp"

namespace ppfc::app {

// rangefinder.direction as a unit vector (tool frame); exactly z by default
Eigen::Vector3d beam_direction(const RangefinderSection& config);

// The distance sensor beside the nozzle (an Acuity AR-100 in the paper) as
// the controller sees it: sampled at rate_hz, delivered latency_ms late, with
// a bias on skin, Gaussian noise, a resolution, a range window and random
// dropouts. Out of range, dropped and no-hit samples arrive as invalid
// readings, or, within hold_ms of the last valid one, as that one again (the
// AR100's "results lock").
//
// The reading is the nozzle's gap as the head's integrator would compute it
// from the mount: with the sensor at offset o from the tip and its beam along
// d (tool frame, z along the nozzle), a range r puts the spot at o + r d, and
// on a skin that is flat and square to the nozzle there the gap is
// o_z + r d_z. Where the skin under the spot is curved or tilted, that is
// the systematic error of the mount.
class RangefinderModel {
 public:
  RangefinderModel(const RangefinderSection& config, std::uint64_t seed);

  // feed the true range along the beam (m) at time t (s); negative means no
  // surface hit. Call at least at the sensor rate; samples are taken on the
  // sensor's clock (sample n at n / rate_hz, counted, never summed), those
  // due by t + tolerance, and delivered latency_ms after their time, at the
  // first call at or after it. The caller's clock may be a sum of steps (the
  // plant's is: MuJoCo adds its step to its time, 7e-9 s off after 600 s of
  // 1 ms steps), so every due time also allows kClockRounding * t.
  void observe(double t, double true_range, double tolerance = kDueTolerance);

  // whether a sample falls due by t + tolerance (observe would take it)
  bool sample_due(double t, double tolerance = kDueTolerance) const {
    return due(sample_time(next_sample_), t, tolerance);
  }
  static constexpr double kDueTolerance = 1e-12;  // s
  // s per s of the caller's clock: above a summed clock's rounding for a run
  // of hours (at most steps * ulp(t) / 2: 4e-8 s after 600 s of 1 ms steps,
  // 6e-7 allowed), far below any physics step
  static constexpr double kClockRounding = 1e-9;

  // the latest reading delivered (the gap at the nozzle, from the mount)
  const SensorReading& reading() const { return delivered_; }

  // the gap (m) that a range (m) along the beam gives, before noise and bias
  double gap_of_range(double range) const;

  int invalid_samples() const { return invalid_samples_; }
  int nan_samples() const { return nan_samples_; }
  int samples() const { return samples_; }

 private:
  struct Sample {
    double time;
    SensorReading reading;
  };
  RangefinderSection config_;
  // the time of sample n on the sensor's clock
  double sample_time(std::int64_t n) const { return static_cast<double>(n) / config_.rate_hz; }
  // whether time `at` has come by t + tolerance on the caller's clock
  static bool due(double at, double t, double tolerance) {
    return at <= t + tolerance + kClockRounding * std::abs(t);
  }
  double beam_z_ = 1.0;  // d_z of the unit beam direction
  Random random_;
  std::int64_t next_sample_ = 0;
  SensorReading last_valid_;
  double last_valid_time_ = -1e300;
  std::deque<Sample> pending_;  // taken, not delivered yet
  SensorReading delivered_;
  int invalid_samples_ = 0, nan_samples_ = 0, samples_ = 0;
};

}  // namespace ppfc::app
