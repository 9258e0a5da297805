// `completed` is a printed path: a run whose true gap leaves its
// band around h_d, or whose nozzle stays inside the skin, for longer than
// sim.max_gap_error_s ends with an outcome that says so, and a run that
// reaches the path's end with less than sim.min_path_coverage of it printed
// is not_printed; each exits 1. The short raster, in closed loop; the
// reference is the run's own deposit (the plant's nozzle against the true
// skin, recorded apart from the rule's counters).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "metrics/outcome.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {
namespace {

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";
const std::string kPlus = std::string(PPFC_SOURCE_DIR) + "/scenarios/tuned/plus.yaml";

RunResult run_short(const std::vector<std::string>& sets) {
  Scenario s = load_scenario(kShort, sets);
  apply_overlay(s, kPlus);
  return run_world(build_world(s), {"", true, false, {}});
}

// the deposit's last stretch out of the band: its length (s) and whether
// every point of it had the nozzle inside the skin
struct Stretch {
  double length_s = 0.0;
  bool in_skin = true;
  int points = 0;
};

Stretch last_stretch_off_band(const std::vector<DepositPoint>& deposit, double target,
                              double band) {
  Stretch out;
  double first = NAN;
  for (auto it = deposit.rbegin(); it != deposit.rend(); ++it) {
    const bool off = !(std::abs(it->gap - target) <= band) || !(it->gap >= 0);
    if (!off) break;
    first = it->t;
    out.in_skin = out.in_skin && it->gap < 0;
    ++out.points;
  }
  if (out.points > 0) out.length_s = deposit.back().t - first;
  return out;
}

void expect_ended_by_the_band(const RunResult& r, double band_mm, const char* name) {
  const Stretch s = last_stretch_off_band(r.deposit, 0.8e-3, band_mm * 1e-3);
  std::printf("%s: %s, coverage %.3f, the last %d deposit points over %.3f s off the band%s\n",
              name, outcome_text(r.metrics.outcome), r.metrics.path_coverage, s.points, s.length_s,
              s.in_skin ? ", all in the skin" : "");
  // more than 0.2 s (21 control steps, the 21st ends it), at most a step more
  EXPECT_GE(s.length_s, 0.2 - 1e-9) << name;
  EXPECT_LE(s.length_s, 0.2 + 0.01 + 1e-9) << name;
  EXPECT_EQ(exit_code(r.metrics), 1) << name;
}

// a sensor that reads 1 mm short (surface_bias_mm) has the layer loop hold
// the nozzle 1.8 mm off the skin, 1 mm off h_d; the tool stays on its line
// over the skin (no lost_path). Before: "completed" with 0 % printed
TEST(PrintOutcome, AGapHeldOffItsBandEndsTheRunAsGapLost) {
  const RunResult r = run_short({"rangefinder.surface_bias_mm=-1.0"});
  EXPECT_EQ(r.metrics.outcome, Outcome::gap_lost);
  expect_ended_by_the_band(r, 0.8, "bias -1.0 mm");
  // a band wide enough for it: the path's end is reached, none of it printed
  // within 0.5 mm of the achievable path (1 mm above it)
  const RunResult wide =
      run_short({"rangefinder.surface_bias_mm=-1.0", "sim.max_gap_error_mm=1.2"});
  std::printf("band 1.2 mm: %s, coverage %.3f, true gap rms error %.3f mm\n",
              outcome_text(wide.metrics.outcome), wide.metrics.path_coverage,
              wide.metrics.true_gap_rms_error_mm);
  EXPECT_EQ(wide.metrics.outcome, Outcome::not_printed);
  EXPECT_LT(wide.metrics.path_coverage, 0.05);
  EXPECT_NEAR(wide.metrics.true_gap_rms_error_mm, 1.0, 0.05);
  EXPECT_EQ(exit_code(wide.metrics), 1);
}

// the run, on the short raster: a parallel mount 15 mm beside the
// nozzle, uncompensated, drives the nozzle into the curved skin. Before:
// "completed", coverage 0.269, 2 contacts, true gap rms error 1.28 mm
TEST(PrintOutcome, AMountBesideTheNozzleDoesNotComplete) {
  const RunResult r = run_short({"rangefinder.offset_mm=[0, 15, 0]"});
  EXPECT_TRUE(r.metrics.outcome == Outcome::nozzle_in_skin ||
              r.metrics.outcome == Outcome::gap_lost)
      << r.metrics.outcome;
  expect_ended_by_the_band(r, 0.8, "offset 15 mm");
  // nozzle_in_skin exactly when its last stretch was all in the skin
  EXPECT_EQ(r.metrics.outcome == Outcome::nozzle_in_skin,
            last_stretch_off_band(r.deposit, 0.8e-3, 0.8e-3).in_skin);
}

// with the band's rule out of the way (a band and a time no run reaches) the
// same run reaches the path's end with a little of it printed: not_printed
TEST(PrintOutcome, APathEndReachedWithLittlePrintedIsNotPrinted) {
  const RunResult r = run_short(
      {"rangefinder.offset_mm=[0, 15, 0]", "sim.max_gap_error_mm=100", "sim.max_gap_error_s=100"});
  std::printf("offset 15 mm, no band: %s, completion %.3f, coverage %.3f\n",
              outcome_text(r.metrics.outcome), r.metrics.path_completion, r.metrics.path_coverage);
  // within 1.5 times the coverage measured (2026-12-25, seed 1: 0.269; seeds
  // 2, 3 and 4 give 0.176, 0.289 and 0.249); the outcome below checks the
  // threshold itself (sim.min_path_coverage, 0.7)
  EXPECT_LT(r.metrics.path_coverage, 0.40);
  EXPECT_EQ(r.metrics.outcome, Outcome::not_printed);
  EXPECT_EQ(exit_code(r.metrics), 1);
  // the threshold is the key's: below the coverage the run completes
  const double below = std::floor(r.metrics.path_coverage * 100) / 100;
  const RunResult ok =
      run_short({"rangefinder.offset_mm=[0, 15, 0]", "sim.max_gap_error_mm=100",
                 "sim.max_gap_error_s=100", "sim.min_path_coverage=" + std::to_string(below)});
  EXPECT_EQ(ok.metrics.outcome, Outcome::completed);
  EXPECT_EQ(ok.metrics.path_coverage, r.metrics.path_coverage);
}

}  // namespace
}  // namespace ppfc::app
