// The nominal wound filled flush in closed loop (scenarios/wound_fill.yaml,
// PPFC+, the paper's world with its 2 mm calibration error), checked by
// computations of this file's own from the run folder:
// - the volume: what the head delivered is what the surface holds plus what
//   it spilled, and nearly all of it is in the surface;
// - the floor (run/fill_floor.hpp): a perfect print of the plan's whole
//   layers, each where the calibration error moves it across the skin, by
//   quadrature over fill.csv's nodes of the wound's own depth D (1 - r^2 /
//   R^2)^3 shifted by that error's part along the skin, rounded to whole
//   layers, against the run's fill_within_floor and fill_rms_floor_mm;
// - the print against that floor, and no contact with skin or bead;
// - fill.csv and fill_section.csv against the metrics: the rms of the error
//   column over the wound, and the section's last top less the intact skin.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "folder/run_folder.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "surface/skin.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(PPFC_SOURCE_DIR) + "/scenarios/";

struct WoundFillRun {
  Scenario scenario;
  std::unique_ptr<World> world;
  RunResult result;
  fs::path dir;
};

const WoundFillRun& wound_fill_run() {
  static WoundFillRun run = [] {
    WoundFillRun r;
    r.dir = test::fresh_dir("wound_fill", "plus") / "run";
    r.scenario =
        compose_scenario(kScenarios + "wound_fill.yaml", {kScenarios + "tuned/plus.yaml"}, {});
    r.world = std::make_unique<World>(build_world(r.scenario));
    r.result = run_world(*r.world, {r.dir.string(), true, false, {}});
    return r;
  }();
  return run;
}

// the run fills the wound without contact and keeps its volume
void check_fill_and_volume(const WoundFillRun& r) {
  const RunMetrics& m = r.result.metrics;
  ASSERT_EQ(m.outcome, Outcome::completed);
  std::printf(
      "fill rms %.4f mm, max %.4f, volume ratio %.4f, within +-0.15 mm %.4f, contacts %d; "
      "delivered %.4f mm^3 = in the surface %.4f + spilled %.4f\n",
      m.fill_rms_error_mm, m.fill_max_error_mm, m.fill_volume_ratio, m.fill_within_fraction,
      m.nozzle_contacts, m.extruded_volume_mm3, m.deposited_volume_mm3, m.spilled_volume_mm3);
  EXPECT_EQ(m.nozzle_contacts, 0);
  EXPECT_EQ(m.layers_printed, 3);
  EXPECT_LE(m.fill_rms_error_mm, 0.1);
  EXPECT_GE(m.fill_volume_ratio, 0.95);
  EXPECT_LE(m.fill_volume_ratio, 1.05);
  // nothing lost unseen; what spills is the centre's last loop of a layer
  // (measured 2.0 % of it), where no room is left under the nozzle's plane
  EXPECT_NEAR(m.deposited_volume_mm3 + m.spilled_volume_mm3, m.extruded_volume_mm3,
              1e-9 * m.extruded_volume_mm3);
  EXPECT_LT(m.spilled_volume_mm3, 0.03 * m.extruded_volume_mm3);
}

// the part along the skin frame's plane of where the calibration error moves
// the wound's centre (m, skin frame)
Eigen::Vector2d calibration_shift(const World& w) {
  const Eigen::Isometry3d frame = skin_pose(w.scenario.skin);
  const Eigen::Vector3d centre = w.truth->closest(frame * Eigen::Vector3d(0, 0, 0.1)).point;
  return (frame.linear().transpose() * (w.calibration_error * centre - centre)).head<2>();
}

// the print reaches the floor the calibration error's shift sets
void check_floor(const WoundFillRun& r) {
  const RunMetrics& m = r.result.metrics;
  const SkinParams& skin = r.scenario.skin;
  const double h = r.scenario.layers.height_mm, band = 0.15;
  const Eigen::Vector2d shift = calibration_shift(*r.world) * 1e3;  // mm
  const auto depth = [&](double x, double y) {
    const double q = (x * x + y * y) / (skin.wound_radius_mm * skin.wound_radius_mm);
    return q < 1.0 ? skin.wound_depth_mm * std::pow(1.0 - q, 3) : 0.0;
  };
  const std::optional<FillMap> fill = load_fill(r.dir);
  ASSERT_TRUE(fill);
  double squares = 0.0, within = 0.0, printed = 0.0;
  int nodes = 0;
  for (const FillNode& n : fill->nodes) {
    if (!std::isfinite(n.error)) continue;
    const double x = n.x * 1e3, y = n.y * 1e3;
    // the layers a perfect print lays here: those planned where the plan sees this point
    const double layers = std::max(0.0, std::ceil(depth(x - shift.x(), y - shift.y()) / h - 0.5));
    const double e = layers * h - depth(x, y);
    squares += e * e;
    within += std::abs(e) <= band ? 1 : 0;
    printed += n.error * 1e3 * n.error * 1e3;
    ++nodes;
  }
  ASSERT_GT(nodes, 20000);
  const double rms = std::sqrt(squares / nodes), share = within / nodes;
  std::printf(
      "calibration shift (%.3f, %.3f) mm; the shifted staircase: rms %.4f mm, within %.4f; "
      "the run's floor: rms %.4f, within %.4f; the print: rms %.4f, within %.4f\n",
      shift.x(), shift.y(), rms, share, m.fill_rms_floor_mm, m.fill_within_floor,
      m.fill_rms_error_mm, m.fill_within_fraction);
  // the paper's 2 mm error moves the print about 0.3 mm across the skin
  EXPECT_GT(shift.norm(), 0.2);
  EXPECT_NEAR(m.fill_rms_floor_mm, rms, 0.01);
  EXPECT_NEAR(m.fill_within_floor, share, 0.02);
  // below the 95 % a flush fill asks for: 0.3 mm layers leave no margin for that shift
  EXPECT_LT(share, 0.95);
  EXPECT_NEAR(m.fill_within_fraction, m.fill_within_floor, 0.02);
  EXPECT_NEAR(m.fill_rms_error_mm, m.fill_rms_floor_mm, 0.01);
  // fill.csv's error column is the metric's error (node by node, unweighted)
  EXPECT_NEAR(std::sqrt(printed / nodes), m.fill_rms_error_mm, 0.02 * m.fill_rms_error_mm);
}

// the section holds every layer's top and ends at the fill's top
void check_section(const WoundFillRun& r) {
  const std::optional<FillMap> fill = load_fill(r.dir);
  ASSERT_TRUE(fill);
  const FillSection& s = fill->section;
  ASSERT_EQ(s.tops.size(), 3u);
  ASSERT_GT(s.x.size(), 150u);
  EXPECT_NEAR(s.y, 0.0, 0.5e-3);  // through the wound's centre
  // the layers stack: each top at or above the one before, the first above the skin
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    EXPECT_GE(s.tops[0][i], s.skin[i] - 1e-12);
    for (std::size_t l = 1; l < s.tops.size(); ++l)
      EXPECT_GE(s.tops[l][i], s.tops[l - 1][i] - 1e-12);
  }
  // at the centre three layers of about 0.3 mm
  std::size_t centre = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (std::abs(s.x[i]) < std::abs(s.x[centre])) centre = i;
  }
  EXPECT_NEAR((s.tops[2][centre] - s.skin[centre]) * 1e3, 0.9, 0.05);
}

// one closed-loop run (49 s under ASan), three checks of it
TEST(WoundFillLoop, FillsTheWoundAtTheFloorTheCalibrationErrorsShiftSets) {
  const WoundFillRun& r = wound_fill_run();
  {
    SCOPED_TRACE("the fill and its volume");
    check_fill_and_volume(r);
  }
  {
    SCOPED_TRACE("the floor");
    check_floor(r);
  }
  {
    SCOPED_TRACE("the section");
    check_section(r);
  }
}

}  // namespace
}  // namespace ppfc::app
