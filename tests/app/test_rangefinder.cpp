// The rangefinder's clock and its mount's compensation, against the run's own
// clock and against the geometry of the skin it reads.

#include <gtest/gtest.h>

#include <cmath>

#include "run/rangefinder.hpp"

namespace ppfc::app {
namespace {

// a sensor without noise or quantisation, sampling at rate_hz
RangefinderSection exact_sensor(double rate_hz, double latency_ms = 0.0) {
  RangefinderSection cfg;
  cfg.noise_std_mm = 0;
  cfg.resolution_mm = 0;
  cfg.rate_hz = rate_hz;
  cfg.latency_ms = latency_ms;
  return cfg;
}

// the range the skin shows at step k: a different one each step, so that a
// reading names the step whose sample it is (through the model's mm and
// back, to rounding)
double range_at(int k) { return 1e-3 + 1e-9 * k; }
long step_of(const SensorReading& r) { return std::lround((r.value - 1e-3) / 1e-9); }

// The run's clock as the plant keeps it: MuJoCo adds its step to its time
// (mj_step), so the instant of control step k is a sum of 10 k steps of 1 ms,
// off k * 10 ms by rounding (7e-9 s after 600 s). The sensor at 100 Hz is
// read at each control instant as the run loop reads it (every sample falls
// on one); each instant's reading must be that instant's sample, or, with a
// latency of two periods, the one taken two instants before, for the whole of
// a 600 s run (the time limit's default).
void expect_every_sample_on_time(double latency_ms, int late_by) {
  RangefinderModel sensor(exact_sensor(100.0, latency_ms), 1);
  double t = 0.0;
  for (int k = 0; k < 60000; ++k) {
    sensor.observe(t, range_at(k));
    ASSERT_TRUE(sensor.reading().valid || k < late_by) << "control step " << k << ", t " << t;
    if (k >= late_by) {
      ASSERT_EQ(step_of(sensor.reading()), k - late_by)
          << "control step " << k << " (t = " << t << " s)";
    }
    ASSERT_EQ(sensor.samples(), k + 1) << "control step " << k;
    for (int i = 0; i < 10; ++i) t += 1e-3;
  }
}

TEST(RangefinderClock, EverySampleIsTakenAtItsInstantOverTenMinutesOfThePlantsClock) {
  expect_every_sample_on_time(0.0, 0);
}

TEST(RangefinderClock, EveryReadingArrivesAfterItsLatencyOverTenMinutesOfThePlantsClock) {
  expect_every_sample_on_time(20.0, 2);
}

// 200 Hz read after every 1 ms physics step (off the 10 ms control grid, as
// the run loop reads it with half a step's tolerance): two samples per
// control period, each of the step its time falls on, for 600 s
TEST(RangefinderClock, TwoHundredHertzOffTheControlGridKeepsItsClockForTenMinutes) {
  RangefinderModel sensor(exact_sensor(200.0), 1);
  double t = 0.0;
  for (int step = 0; step < 600000; ++step) {
    sensor.observe(t, range_at(step), 0.5e-3);
    if (step % 5 == 0) {
      ASSERT_EQ(step_of(sensor.reading()), step) << "physics step " << step;
      ASSERT_EQ(sensor.samples(), step / 5 + 1) << "physics step " << step;
    }
    t += 1e-3;
  }
}

}  // namespace
}  // namespace ppfc::app
