// The rangefinder's edge cases, each against what it must give by its own
// account:
//   - min_range_mm: a range below the window reads invalid, the last valid
//     reading held for hold_ms first; at the window's edge it reads;
//   - the AR100's 200 Hz off the 100 Hz control grid, 5 ms late, on a skin
//     breathing under it: every reading the controller got is the gap of
//     5 ms before, the nozzle there (the trace's, interpolated) against the
//     skin there (its sine, written here), not the gap of the control instant
//     or of the sample before;
//   - surface_bias_mm on the lab's aimed mount: the bias is read along the
//     beam, so the layer loop holds the true gap low by bias times the beam's
//     cosine to the nozzle axis, not by the bias itself.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "run/rangefinder.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "skin_test_support.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

const std::string kSource = PPFC_SOURCE_DIR;

RangefinderSection exact_sensor() {
  RangefinderSection r;
  r.noise_std_mm = 0;
  r.resolution_mm = 0;
  r.min_range_mm = 40;
  r.max_range_mm = 90;
  return r;
}

TEST(RangefinderCases, BelowTheMinimumRangeTheReadingIsHeldThenInvalid) {
  RangefinderSection r = exact_sensor();
  r.rate_hz = 1000;
  r.hold_ms = 3;
  RangefinderModel sensor(rangefinder_config(r), 1);
  // in the window: the gap the mount gives (a tip sensor: the range itself)
  sensor.observe(0.0, 45e-3);
  ASSERT_TRUE(sensor.reading().valid);
  EXPECT_NEAR(sensor.reading().value, 45e-3, 1e-15);
  // 39.9 mm, under the 40 mm window: the 45 mm held for 3 ms, then invalid
  for (int k = 1; k <= 5; ++k) {
    sensor.observe(k * 1e-3, 39.9e-3);
    EXPECT_EQ(sensor.reading().valid, k <= 3) << k << " ms";
    if (k <= 3) {
      EXPECT_NEAR(sensor.reading().value, 45e-3, 1e-15) << k << " ms";
    }
  }
  EXPECT_EQ(sensor.invalid_samples(), 2);
  // at the window's edge it reads again
  sensor.observe(6e-3, 40e-3);
  ASSERT_TRUE(sensor.reading().valid);
  EXPECT_NEAR(sensor.reading().value, 40e-3, 1e-15);
  // without a hold, the first sample under the window is invalid
  RangefinderModel no_hold(rangefinder_config(exact_sensor()), 1);
  no_hold.observe(0.0, 45e-3);
  no_hold.observe(0.01, 39.9e-3);
  EXPECT_FALSE(no_hold.reading().valid);
}

Scenario short_run(const std::vector<std::string>& sets, bool plus = true) {
  Scenario s = load_scenario(kSource + "/scenarios/short.yaml");
  if (plus) apply_overlay(s, kSource + "/scenarios/tuned/plus.yaml");
  for (const char* set : {"calibration.translation_mm=[0,0,0]", "calibration.rotation_deg=[0,0,0]"})
    apply_override_string(s, set);
  for (const std::string& set : sets) apply_override_string(s, set);
  validate_scenario(s, "test");
  return s;
}

RunResult run_kept(const Scenario& s) {
  RunOptions options;
  options.quiet = true;
  options.keep_trace = true;
  return run_world(build_world(s), options);
}

TEST(RangefinderCases, At200HzFiveMillisecondsLateEachReadingIsTheSkinOfItsSampleTime) {
  // a flat skin, its top at z = 180 mm, breathing 10 um along z twice a
  // second, faster than the paper's layer loop (4 1/s) follows: the gap
  // changes by up to 0.3 um in 5 ms; a tip sensor without noise
  const std::filesystem::path dir = test::fresh_dir("rangefinder_cases", "rate");
  const double amplitude = 0.01e-3, period = 0.5, top = 0.180, late = 5e-3;
  const Scenario s = short_run(
      {"skin.source=mesh", "skin.mesh=" + test_skin::write_flat_skin(dir),
       "skin.position_mm=[450,0,180]", "patient.breathing_amplitude_mm=[0,0,0.01]",
       "patient.breathing_period_s=0.5", "rangefinder.rate_hz=200", "rangefinder.latency_ms=5",
       "rangefinder.noise_std_mm=0", "rangefinder.resolution_mm=0"},
      false);
  const RunResult r = run_kept(s);
  ASSERT_EQ(r.metrics.outcome, Outcome::completed);
  const auto skin_top = [&](double t) { return top + amplitude * std::sin(2 * M_PI * t / period); };
  // the gap at time t from the nozzle's height, linear between control instants
  // (the nozzle's acceleration, k A w^2 / w = 1 mm/s^2, bends it by 0.01 um in 10 ms)
  const auto gap_at = [&](std::size_t i, double t) {
    const TraceRow &a = r.trace[i - 1], &b = r.trace[i];
    const double f = (t - a.t) / (b.t - a.t);
    return (1 - f) * a.p.z() + f * b.p.z() - skin_top(t);
  };
  double sampled = 0, at_instant = 0, sample_before = 0;
  int n = 0;
  for (std::size_t i = 2; i < r.trace.size(); ++i) {
    const TraceRow& row = r.trace[i];
    if (!row.extruding || !std::isfinite(row.h_measured)) continue;
    sampled += std::pow(row.h_measured - gap_at(i, row.t - late), 2);
    at_instant += std::pow(row.h_measured - gap_at(i, row.t), 2);
    sample_before += std::pow(row.h_measured - gap_at(i - 1, row.t - 2 * late), 2);
    ++n;
  }
  ASSERT_GT(n, 400);  // 491
  const double rms = std::sqrt(sampled / n), instant = std::sqrt(at_instant / n),
               before = std::sqrt(sample_before / n);
  RecordProperty("reading_against_its_sample_time_um", std::to_string(rms * 1e6));
  RecordProperty("reading_against_the_control_instant_um", std::to_string(instant * 1e6));
  RecordProperty("reading_against_10_ms_before_um", std::to_string(before * 1e6));
  // measured 0.0083 um against its sample time (under the interpolation's
  // 0.01 um bound), 0.44 um against the control instant and the sample
  // before; each bound within 1.5 times its value
  EXPECT_LT(rms, 0.0124e-6);
  EXPECT_GT(instant, 0.3e-6);
  EXPECT_GT(before, 0.3e-6);
}

// the mean true gap error (mm) over the printed steps
double mean_gap_error_mm(const RunResult& r, double target_mm) {
  double sum = 0;
  int n = 0;
  for (const TraceRow& row : r.trace) {
    if (!row.extruding || !std::isfinite(row.h_true)) continue;
    sum += row.h_true * 1e3 - target_mm;
    ++n;
  }
  return sum / n;
}

TEST(RangefinderCases, ABiasOnAnAimedMountIsReadAlongTheBeam) {
  // the lab's mount: 20 mm beside the nozzle, 50 mm above its tip, aimed at
  // its point; d_z = 50.8 / |(0, -20, 50.8)| = 0.930. A bias b along the beam
  // reads b d_z of gap too much: the loop holds the true gap b d_z low
  const std::vector<std::string> mount = {"rangefinder.offset_mm=[0,20,-50]",
                                          "rangefinder.direction=[0,-20,50.8]",
                                          "rangefinder.max_range_mm=90"};
  std::vector<std::string> biased = mount;
  biased.push_back("rangefinder.surface_bias_mm=0.2");
  const Scenario with = short_run(biased), without = short_run(mount);
  const RunResult a = run_kept(with), b = run_kept(without);
  ASSERT_EQ(a.metrics.outcome, Outcome::completed);
  ASSERT_EQ(b.metrics.outcome, Outcome::completed);
  const double d_z = 50.8 / std::sqrt(20.0 * 20.0 + 50.8 * 50.8);
  const double shift = mean_gap_error_mm(a, with.layer_height.target_mm) -
                       mean_gap_error_mm(b, without.layer_height.target_mm);
  RecordProperty("mean_true_gap_shift_mm", std::to_string(shift));
  RecordProperty("predicted_mm", std::to_string(-0.2 * d_z));
  // measured to 1e-4 of it; the bias itself (d_z 1) would be 7 % off
  EXPECT_NEAR(shift, -0.2 * d_z, 0.01 * 0.2 * d_z);
  EXPECT_EQ(a.metrics.nozzle_contacts, 0);
}

}  // namespace
}  // namespace ppfc::app
