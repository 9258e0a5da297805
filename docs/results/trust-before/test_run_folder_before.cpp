// issue 27's "a run folder disagrees with its own metrics under robot
// errors", run against 587a75f^ (= 2d7e2ff): main's
// RobotErrors.TrackingRecomputedFromTheFilesIsTheMetric (tests/app/test_run_folder.cpp)
// with its scenario and its recomputation, ported to that tree (an inline CSV
// reader, its own temporary folder). The nozzle positions a reader finds in
// the folder are printed.csv's tracked_* where the folder has them (after the
// fix) and otherwise trace.csv's p on the extruding rows, the only tool
// positions 2d7e2ff's folder held.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;
const std::string kSource = PPFC_SOURCE_DIR;

using Columns = std::map<std::string, std::vector<double>>;
Columns csv_columns(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> names;
  Columns out;
  if (!std::getline(in, line)) return out;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t k = 0; k < names.size() && std::getline(row, cell, ','); ++k) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      out[names[k]].push_back(end != cell.c_str() ? v : NAN);
    }
  }
  return out;
}

double brute_force_distance(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& p) {
  double best = INFINITY;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::Vector3d ab = path[k + 1] - path[k];
    const double f = std::clamp(ab.dot(p - path[k]) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (path[k] + f * ab - p).norm());
  }
  return best;
}

// main's errors_scenario(false): every robot error on, not absorbed
Scenario errors_scenario() {
  std::vector<ScenarioLayer> layers;
  layers.push_back({kSource + "/scenarios/realism/lab.yaml",
                    {"robot_error", "encoder", "elasticity"},
                    {},
                    "lab"});
  layers.push_back({"",
                    {},
                    {"calibration.translation_mm=[0,0,0]", "calibration.rotation_deg=[0,0,0]",
                     "patient.drift_mm_per_min=[1.5,-1,0.5]",
                     "calibration.absorbs_robot_errors=false", "robot_error.joint_offset_std_rad=0",
                     "robot_error.joint_offset_rad=[0,0,0,0.002,0,0,0]",
                     "robot_error.link_offset_std_mm=0.1", "robot_error.link_rotation_std_deg=0.02"},
                    "--set"});
  return compose_layers(kSource + "/scenarios/short.yaml", layers);
}

TEST(RobotErrorsBefore, TrackingRecomputedFromTheFilesIsTheMetric) {
  const fs::path dir = fs::temp_directory_path() / "ppfc_run_folder_before";
  fs::remove_all(dir);
  RunOptions options;
  options.out_dir = dir.string();
  options.quiet = true;
  run_world(build_world(errors_scenario()), options);
  std::ifstream in(dir / "metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(in);
  ASSERT_EQ(metrics.at("outcome"), "completed");
  const Columns a = csv_columns(dir / "achievable_path.csv");
  std::vector<Eigen::Vector3d> achievable;
  for (std::size_t i = 0; i < a.at("x").size(); ++i)
    achievable.emplace_back(a.at("x")[i], a.at("y")[i], a.at("z")[i]);
  std::vector<Eigen::Vector3d> tracked;
  const Columns printed = csv_columns(dir / "printed.csv");
  if (printed.count("tracked_x")) {
    for (std::size_t i = 0; i < printed.at("tracked_x").size(); ++i)
      tracked.emplace_back(printed.at("tracked_x")[i], printed.at("tracked_y")[i],
                           printed.at("tracked_z")[i]);
    std::printf("positions from printed.csv's tracked_*\n");
  } else {
    const Columns t = csv_columns(dir / "trace.csv");
    for (std::size_t i = 0; i < t.at("t").size(); ++i)
      if (t.at("extruding")[i] == 1.0)
        tracked.emplace_back(t.at("px")[i], t.at("py")[i], t.at("pz")[i]);
    std::printf("no printed.csv with tracked_*: positions from trace.csv's p (extruding rows)\n");
  }
  EXPECT_EQ(static_cast<int>(tracked.size()), metrics.at("printed_points").get<int>());
  double sum_sq = 0, max = 0;
  for (const Eigen::Vector3d& p : tracked) {
    const double mm = brute_force_distance(achievable, p) * 1e3;
    sum_sq += mm * mm;
    max = std::max(max, mm);
  }
  const double rms = std::sqrt(sum_sq / static_cast<double>(tracked.size()));
  std::printf("tracking from the folder: rms %.9f mm, max %.9f mm; metrics.json %.9f, %.9f\n", rms,
              max, metrics.at("tracking_rms_mm").get<double>(),
              metrics.at("tracking_max_mm").get<double>());
  EXPECT_NEAR(rms, metrics.at("tracking_rms_mm").get<double>(), 1e-9);
  EXPECT_NEAR(max, metrics.at("tracking_max_mm").get<double>(), 1e-9);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ppfc::app
