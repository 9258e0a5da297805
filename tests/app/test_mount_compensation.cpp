// A parallel rangefinder mount 15 mm beside the nozzle on the curved
// forearm, in closed loop on the short raster: without the head's
// compensation it misreads the gap by the skin's height difference and
// drives the nozzle into the skin; with rangefinder.compensate:
// planned_surface it prints, left with the layer error of the calibration
// error (docs/realism.md).

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "metrics/outcome.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {
namespace {

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";
const std::string kPlus = std::string(PPFC_SOURCE_DIR) + "/scenarios/tuned/plus.yaml";

RunMetrics run_mount(const std::string& compensate, bool plus) {
  Scenario s = load_scenario(
      kShort, {"rangefinder.offset_mm=[0, 15, 0]", "rangefinder.compensate=" + compensate});
  if (plus) apply_overlay(s, kPlus);
  return run_world(build_world(s), {"", true, false, {}}).metrics;
}

TEST(MountCompensation, AParallelMountBesideTheNozzlePrintsWithThePlannedSurface) {
  for (const bool plus : {true, false}) {
    const char* name = plus ? "PPFC+" : "paper";
    const RunMetrics off = run_mount("none", plus);
    const RunMetrics on = run_mount("planned_surface", plus);
    std::printf(
        "%s: none: %s, coverage %.3f, true gap rms %.3f mm (max %.3f), contacts %d; "
        "planned_surface: %s, coverage %.3f, true gap rms %.3f mm (max %.3f), contacts %d, "
        "invalid readings %d\n",
        name, outcome_text(off.outcome), off.path_coverage, off.true_gap_rms_error_mm,
        off.true_gap_max_error_mm, off.nozzle_contacts, outcome_text(on.outcome), on.path_coverage,
        on.true_gap_rms_error_mm, on.true_gap_max_error_mm, on.nozzle_contacts,
        on.sensor_invalid_readings);
    // uncompensated: the nozzle driven into the skin, and the run stopped
    // for it (measured 2026-12-25: true gap rms 2.404 / 2.457 mm, coverage 0)
    EXPECT_EQ(off.outcome, Outcome::nozzle_in_skin) << name;
    EXPECT_GT(off.true_gap_rms_error_mm, 1.6) << name;
    EXPECT_LT(off.path_coverage, 0.05) << name;
    // compensated: printed, out of the skin, within the calibration error's residual
    EXPECT_EQ(on.outcome, Outcome::completed) << name;
    EXPECT_GT(on.path_coverage, 0.95) << name;
    EXPECT_EQ(on.nozzle_contacts, 0) << name;
    EXPECT_LT(on.true_gap_max_error_mm, 0.49) << name;  // measured 0.327 / 0.336 mm
  }
}

}  // namespace
}  // namespace ppfc::app
