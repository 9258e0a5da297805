// Two layers in closed loop on a flat skin (layers.count 2, fill none;
// run/bead_feed.hpp): the bead is part of the world. Checked by
// computations of this file's own: the volume the head delivered from
// deposit.csv's instants and the extruder's flow, against the deposited
// surface's volume; the nozzle's height over the bare plane (z of the true
// tip, the plane at the skin frame's z = 0) in layer 1 and in layer 2,
// against the rangefinder's readings and the true gap in each.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "plant_test_support.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(PPFC_SOURCE_DIR) + "/scenarios/";
constexpr double kSkinZ = 0.150;  // m: the skin frame's origin (skin.position_mm), the plane's top

// a flat plate 80 mm square with its top at the skin frame's z = 0, an
// 8 x 6 mm outline on it, two layers of the outline's plan, PPFC+
Scenario flat_two_layers(const fs::path& dir) {
  {
    std::ofstream stl(dir / "flat.stl", std::ios::binary);
    const std::string bytes = binary_stl(flat_box(0.04f, 0.005f));
    stl.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream csv(dir / "square.csv");
    csv << "x_mm,y_mm\n-4,-3\n4,-3\n4,3\n-4,3\n";
    std::ofstream yaml(dir / "flat.yaml");
    yaml << "name: layers_flat\n"
         << "robot:\n  urdf: " << PPFC_SOURCE_DIR << "/assets/panda/panda_printhead.urdf\n"
         << "  mjcf: " << PPFC_SOURCE_DIR
         << "/scenes/panda_printhead.xml\n"
            "skin:\n  source: mesh\n  mesh: flat.stl\n"
            "calibration:\n  translation_mm: [0, 0, 0]\n  rotation_deg: [0, 0, 0]\n"
            "path:\n  region: outline\n  outline_file: square.csv\n  infill: contour_zigzag\n"
            "  perimeters: 1\n  line_spacing_mm: 0.8\n  point_spacing_mm: 0.2\n"
            "layers:\n  count: 2\n";
  }
  return compose_scenario((dir / "flat.yaml").string(), {kScenarios + "tuned/plus.yaml"}, {});
}

struct FlatRun {
  Scenario scenario;
  std::unique_ptr<World> world;
  RunResult result;
  fs::path dir;
};

const FlatRun& flat_run() {
  static FlatRun run = [] {
    FlatRun r;
    r.dir = test::fresh_dir("layers", "flat");
    r.scenario = flat_two_layers(r.dir);
    r.world = std::make_unique<World>(build_world(r.scenario));
    r.result = run_world(*r.world, {(r.dir / "run").string(), true, true, {}});
    return r;
  }();
  return run;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(LayersLoop, VolumeIsConservedFromDepositCsvAndTheExtrudersFlow) {
  const FlatRun& r = flat_run();
  EXPECT_EQ(r.result.metrics.outcome, Outcome::completed);
  EXPECT_EQ(r.result.metrics.layers_printed, 2);
  // the head's constant flow, mm^3/s: bead width x layer height x speed
  const Scenario& s = r.scenario;
  const double flow = s.extruder.bead_width_mm * s.layer_height.target_mm * s.path.speed_mm_s;
  const double dt = s.controller.dt_ms * 1e-3;
  const auto deposit = test::csv_columns(r.dir / "run" / "deposit.csv");
  const std::vector<double>& t = deposit.at("t");
  ASSERT_GT(t.size(), 500u);
  // each interval between consecutive deposit instants of a stroke delivers flow x dt
  double delivered = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] - t[i - 1] < 1.5 * dt) delivered += flow * (t[i] - t[i - 1]);
  }
  const double in_surface = r.result.metrics.deposited_volume_mm3;
  std::printf("delivered (deposit.csv x flow) %.4f mm^3, in the surface %.4f mm^3, spilled %.4f\n",
              delivered, in_surface, r.result.metrics.spilled_volume_mm3);
  EXPECT_NEAR(in_surface / delivered, 1.0, 0.01);
  EXPECT_NEAR(r.result.metrics.extruded_volume_mm3 / delivered, 1.0, 1e-6);
}

TEST(LayersLoop, TheSensorSeesTheBeadTheNozzleRidesALayerHigher) {
  const FlatRun& r = flat_run();
  EXPECT_EQ(r.result.metrics.outcome, Outcome::completed);
  EXPECT_EQ(r.result.metrics.nozzle_contacts, 0);
  const RegionPlan& plan = *r.world->region;
  ASSERT_EQ(plan.layers, 2);
  // per layer: the true tip's height over the bare plane, the reading, the true gap
  std::vector<double> height[2], measured[2], gap[2];
  for (const TraceRow& row : r.result.trace) {
    if (!row.extruding || !std::isfinite(row.h_measured)) continue;
    const int layer = plan.layer_of_piece(plan.piece_of_segment(row.k_hat));
    height[layer].push_back(row.p_true.z() - kSkinZ);
    measured[layer].push_back(row.h_measured);
    gap[layer].push_back(row.h_true);
  }
  ASSERT_GT(height[0].size(), 300u);
  ASSERT_GT(height[1].size(), 300u);
  const double h = r.scenario.layer_height.target_mm * 1e-3;
  const double noise = r.scenario.rangefinder.noise_std_mm * 1e-3;
  const double rise = median(height[1]) - median(height[0]);
  std::printf(
      "over the bare skin: layer 1 %.4f mm, layer 2 %.4f mm (rise %.4f); reading %.4f / "
      "%.4f mm; true gap %.4f / %.4f mm; h %.3f mm, noise %.4f mm\n",
      median(height[0]) * 1e3, median(height[1]) * 1e3, rise * 1e3, median(measured[0]) * 1e3,
      median(measured[1]) * 1e3, median(gap[0]) * 1e3, median(gap[1]) * 1e3, h * 1e3, noise * 1e3);
  EXPECT_NEAR(rise, h, 3 * noise);
  EXPECT_NEAR(median(measured[0]), h, 3 * noise);
  EXPECT_NEAR(median(measured[1]), h, 3 * noise);
  // layer 2's true gap is to layer 1's top (h), not to the bare skin (2 h)
  EXPECT_NEAR(median(gap[1]), h, 3 * noise);
  EXPECT_NEAR(median(height[1]), 2 * h, 6 * noise);
}

}  // namespace
}  // namespace ppfc::app
