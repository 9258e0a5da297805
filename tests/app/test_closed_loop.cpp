// The testbed in closed loop: the short CI scenario (scenarios/short.yaml)
// through MuJoCo, the approach, the PPFC and the layer-height controller;
// its metrics against the scenario's promises, against a second run with the
// same seed, and against an independent reading of the CSV files it wrote.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/folder_lock.hpp"
#include "ppfc/error.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";

// one folder per process: ctest runs each test case as its own process, and
// each runs the suite's set-up (removed at the process's end)
fs::path fresh_dir(const std::string& name) { return test::fresh_dir("closed_loop", name); }

// a CSV file as columns by header name, parsed here without the testbed's reader
struct Csv {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> numbers;
  std::vector<std::string> last_column;  // kept as text (trace.csv's status)
};

Csv read_csv(const fs::path& file) {
  std::ifstream in(file);
  Csv csv;
  std::string line;
  EXPECT_TRUE(std::getline(in, line)) << file;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) csv.header.push_back(name);
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (size_t c = 0; c < csv.header.size() && std::getline(cells, cell, ','); ++c) {
      if (c + 1 == csv.header.size()) csv.last_column.push_back(cell);
      csv.numbers[csv.header[c]].push_back(cell == "nan" ? std::nan("") : std::atof(cell.c_str()));
    }
  }
  return csv;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

class ClosedLoop : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fresh_dir("short"));
    const Scenario s = load_scenario(kShort);
    const World w = build_world(s);
    result_ = new RunResult(run_world(w, {dir_->string(), true, false, {}}));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete dir_;
  }
  static fs::path* dir_;
  static RunResult* result_;
};
fs::path* ClosedLoop::dir_ = nullptr;
RunResult* ClosedLoop::result_ = nullptr;

TEST_F(ClosedLoop, ShortScenarioPrintsTheWholePathSafely) {
  const RunMetrics& m = result_->metrics;
  EXPECT_EQ(m.outcome, Outcome::completed);
  EXPECT_GT(m.path_completion, 0.99);
  EXPECT_EQ(m.joint_limit_violations, 0);
  EXPECT_EQ(m.velocity_limit_violations, 0);
  EXPECT_EQ(m.nozzle_contacts, 0);
  EXPECT_EQ(m.solver_failures, 0);
  EXPECT_GT(m.printed_points, 1000);  // measured 1055
  // the print quality the paper's controller reaches here, each bound within
  // 1.5 times the value measured (2026-12-24: layer height 0.00504 mm rms,
  // 0.0201 max; angle 0.295 deg rms; tracking 0.241 mm rms, 0.682 max; speed
  // along the path 5.97 mm/s at most, 0.37 at least, never backwards;
  // coverage 0.9965; position 0.200 mm rms over a floor of 0.113).
  // Tracking rms is the paper's own floor on these turns: a kinematic plant
  // gives as much (docs/closed-loop.md)
  EXPECT_LT(m.layer_height_rms_error_mm, 0.0075);
  EXPECT_LT(m.layer_height_max_error_mm, 0.03);
  EXPECT_LT(m.angle_rms_deg, 0.44);  // Table II: 0.595 deg on the real robot
  EXPECT_LT(m.tracking_rms_mm, 0.3);
  EXPECT_LT(m.tracking_max_mm, 1.0);
  EXPECT_LE(m.speed_along_path_max_mm_s, 1.1 * 6.0);
  EXPECT_GE(m.speed_along_path_min_mm_s, 0.25);
  EXPECT_EQ(m.backtrack_mm, 0.0);
  EXPECT_GE(m.path_coverage, 0.99);
  EXPECT_GE(m.path_completion, 0.99);
  // the calibration floor is a property of the scenario, not of the run
  EXPECT_GT(m.position_floor_rms_mm, 0.08);
  EXPECT_GT(m.position_rms_mm, 0.14);
  EXPECT_LT(m.position_rms_mm, 0.29);
  for (const char* file : {"metrics.json", "trace.csv", "path.csv", "achievable_path.csv",
                           "deposit.csv", "scenario.yaml"}) {
    EXPECT_TRUE(fs::exists(*dir_ / file)) << file;
  }
}

TEST_F(ClosedLoop, MetricsAgreeWithTheCsvFilesReadIndependently) {
  const nlohmann::json metrics = read_json(*dir_ / "metrics.json");
  const Csv trace = read_csv(*dir_ / "trace.csv");
  const Csv path = read_csv(*dir_ / "path.csv");
  // t, 7 q, 7 qd, p, n, k_hat to feedback_us (7), true_p, belief, skin_d, progress, status
  ASSERT_EQ(trace.header.size(), 39u);
  EXPECT_EQ(trace.header.front(), "t");
  EXPECT_EQ(trace.header.back(), "status");
  // in the converged mode the part of a solve after the measurement is all of it
  EXPECT_EQ(trace.numbers.at("feedback_us"), trace.numbers.at("solve_us"));

  // the interpolated desired normal (7) by Rodrigues' formula, from path.csv
  const auto& px = path.numbers.at("x");
  const int points = static_cast<int>(px.size());
  auto point = [&](int k) {
    return Eigen::Vector3d(px[k], path.numbers.at("y")[k], path.numbers.at("z")[k]);
  };
  auto normal = [&](int k) {
    return Eigen::Vector3d(path.numbers.at("nx")[k], path.numbers.at("ny")[k],
                           path.numbers.at("nz")[k]);
  };
  auto desired_normal = [&](int k, double lambda) {
    const Eigen::Vector3d a = normal(k), b = normal(k + 1);
    const double length = (point(k + 1) - point(k)).norm();
    const Eigen::Vector3d axis = a.cross(b);
    if (axis.norm() < 1e-12) return a;
    const double theta = std::atan2(axis.norm(), a.dot(b));
    const double phi = theta * std::clamp(lambda, 0.0, length) / length;
    const Eigen::Vector3d r = axis.normalized();
    return Eigen::Vector3d(a * std::cos(phi) + r.cross(a) * std::sin(phi) +
                           r * r.dot(a) * (1 - std::cos(phi)));
  };

  double angle_sq = 0, gap_sq = 0, gap_max = 0;
  std::vector<double> gap_sizes;  // |true gap - h_d|, mm
  int printed = 0, last_k = 0;
  const auto& t = trace.numbers.at("t");
  for (size_t i = 0; i < t.size(); ++i) {
    if (trace.numbers.at("extruding")[i] != 1.0) continue;
    ++printed;
    const int k = static_cast<int>(trace.numbers.at("k_hat")[i]);
    ASSERT_GE(k, last_k) << "Algorithm 1 never goes back";
    last_k = k;
    ASSERT_LT(k + 1, points);
    const Eigen::Vector3d n(trace.numbers.at("nx")[i], trace.numbers.at("ny")[i],
                            trace.numbers.at("nz")[i]);
    const Eigen::Vector3d nd = desired_normal(k, trace.numbers.at("lambda")[i]);
    const double a = std::atan2(n.cross(nd).norm(), n.dot(nd)) * 180 / M_PI;
    angle_sq += a * a;
    const double gap_error = (trace.numbers.at("h_true")[i] - 0.8e-3) * 1e3;
    gap_sq += gap_error * gap_error;
    gap_max = std::max(gap_max, std::abs(gap_error));
    gap_sizes.push_back(std::abs(gap_error));
  }
  ASSERT_GT(printed, 0);
  EXPECT_EQ(metrics.at("printed_points").get<int>(), printed);
  // the CSV's 17 significant digits against the in-memory computation
  EXPECT_NEAR(metrics.at("angle_rms_deg").get<double>(), std::sqrt(angle_sq / printed), 1e-6);
  EXPECT_NEAR(metrics.at("layer_height_rms_error_mm").get<double>(), std::sqrt(gap_sq / printed),
              1e-9);
  EXPECT_NEAR(metrics.at("layer_height_max_error_mm").get<double>(), gap_max, 1e-9);
  // its 95th percentile as numpy's default (linear) takes it: the rank 0.95 (n - 1) of the
  // sorted sizes, between its two neighbours
  std::sort(gap_sizes.begin(), gap_sizes.end());
  const double rank = 0.95 * (gap_sizes.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  const double p95 = gap_sizes[below] + (rank - below) * (gap_sizes[below + 1] - gap_sizes[below]);
  EXPECT_NEAR(metrics.at("layer_height_p95_error_mm").get<double>(), p95, 1e-9);
  EXPECT_GT(p95, 0.2 * gap_max);  // a percentile of a real spread, neither 0 nor the max
  EXPECT_LT(p95, gap_max);
  EXPECT_EQ(last_k, points - 2);  // the path was completed
  EXPECT_EQ(metrics.at("scenario").get<std::string>(), "short");
  EXPECT_EQ(metrics.at("seed").get<std::uint64_t>(), 1u);

  // along the achievable path: each printed point's place is its nearest
  // point on the whole polyline (no window: the short raster's lines are
  // 2 mm apart and the tool stays within 1 mm), coverage by brute force
  const Csv ach = read_csv(*dir_ / "achievable_path.csv");
  std::vector<Eigen::Vector3d> a;
  for (size_t k = 0; k < ach.numbers.at("x").size(); ++k) {
    a.emplace_back(ach.numbers.at("x")[k], ach.numbers.at("y")[k], ach.numbers.at("z")[k]);
  }
  double length = 0;
  for (size_t k = 1; k < a.size(); ++k) length += (a[k] - a[k - 1]).norm();
  std::vector<Eigen::Vector3d> printed_p;
  std::vector<double> printed_t;
  for (size_t i = 0; i < t.size(); ++i) {
    if (trace.numbers.at("extruding")[i] != 1.0) continue;
    printed_p.emplace_back(trace.numbers.at("px")[i], trace.numbers.at("py")[i],
                           trace.numbers.at("pz")[i]);
    printed_t.push_back(t[i]);
  }
  // the path's direction at a point's closest place (the mean of both
  // segments' at a vertex)
  const auto direction_at = [&](const Eigen::Vector3d& p) {
    double best = INFINITY;
    Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
    for (size_t k = 0; k + 1 < a.size(); ++k) {
      const Eigen::Vector3d ab = a[k + 1] - a[k];
      const double f = std::clamp(ab.dot(p - a[k]) / ab.squaredNorm(), 0.0, 1.0);
      const double d = (a[k] + f * ab - p).norm();
      if (d >= best) continue;
      best = d;
      tangent = ab.normalized();
      if (f == 0.0 && k > 0) tangent = (tangent + (a[k] - a[k - 1]).normalized()).normalized();
      if (f == 1.0 && k + 2 < a.size()) {
        tangent = (tangent + (a[k + 2] - a[k + 1]).normalized()).normalized();
      }
    }
    return tangent;
  };
  double back = 0, fastest = -INFINITY;
  Eigen::Vector3d before = direction_at(printed_p[0]);
  for (size_t i = 1; i < printed_p.size(); ++i) {
    const Eigen::Vector3d now = direction_at(printed_p[i]);
    const double along = (printed_p[i] - printed_p[i - 1]).dot(0.5 * (before + now));
    fastest = std::max(fastest, along / (printed_t[i] - printed_t[i - 1]));
    before = now;
  }
  double covered = 0;
  for (size_t k = 0; k + 1 < a.size(); ++k) {
    const int pieces = 100;
    for (int j = 0; j < pieces; ++j) {
      const Eigen::Vector3d c = a[k] + (j + 0.5) / pieces * (a[k + 1] - a[k]);
      double nearest = INFINITY;
      for (const Eigen::Vector3d& p : printed_p) nearest = std::min(nearest, (p - c).norm());
      if (nearest <= 0.5e-3) covered += (a[k + 1] - a[k]).norm() / pieces;
    }
  }
  // backtrack: the place along the path going back, by the global nearest point
  const auto place = [&](const Eigen::Vector3d& p) {
    double best = INFINITY, arc = 0, at = 0;
    for (size_t k = 0; k + 1 < a.size(); ++k) {
      const Eigen::Vector3d ab = a[k + 1] - a[k];
      const double f = std::clamp(ab.dot(p - a[k]) / ab.squaredNorm(), 0.0, 1.0);
      const double d = (a[k] + f * ab - p).norm();
      if (d < best) best = d, arc = at + f * ab.norm();
      at += ab.norm();
    }
    return arc;
  };
  for (size_t i = 1; i < printed_p.size(); ++i) {
    back += std::max(0.0, place(printed_p[i - 1]) - place(printed_p[i]));
  }
  EXPECT_NEAR(metrics.at("backtrack_mm").get<double>(), back * 1e3, 1e-6);
  EXPECT_NEAR(metrics.at("speed_along_path_max_mm_s").get<double>(), fastest * 1e3, 1e-3);
  EXPECT_NEAR(metrics.at("path_coverage").get<double>(), covered / length, 2e-3);

  // deposit.csv: bead points on the true skin, the gap as traced
  const Csv deposit = read_csv(*dir_ / "deposit.csv");
  EXPECT_EQ(static_cast<int>(deposit.numbers.at("t").size()), printed);
}

TEST_F(ClosedLoop, TheSameScenarioAndSeedGiveTheSameMetrics) {
  const Scenario s = load_scenario(kShort);
  const RunResult again = run_world(build_world(s), {"", true, false, {}});
  const RunMetrics &a = result_->metrics, &b = again.metrics;
  // everything but the clock
  EXPECT_EQ(a.position_rms_mm, b.position_rms_mm);
  EXPECT_EQ(a.tracking_rms_mm, b.tracking_rms_mm);
  EXPECT_EQ(a.angle_rms_deg, b.angle_rms_deg);
  EXPECT_EQ(a.layer_height_rms_error_mm, b.layer_height_rms_error_mm);
  EXPECT_EQ(a.printed_points, b.printed_points);
  EXPECT_EQ(a.sim_duration_s, b.sim_duration_s);
  EXPECT_EQ(a.scenario_hash, b.scenario_hash);
  ASSERT_EQ(result_->deposit.size(), again.deposit.size());
  for (size_t i = 0; i < again.deposit.size(); ++i) {
    ASSERT_EQ(result_->deposit[i].point, again.deposit[i].point) << "deposit " << i;
  }

  // another seed is another skin (and sensor noise): other numbers
  const Scenario other = load_scenario(kShort, {"seed=2"});
  const RunResult c = run_world(build_world(other), {"", true, false, {}});
  EXPECT_EQ(c.metrics.outcome, Outcome::completed);
  EXPECT_NE(c.metrics.position_floor_rms_mm, a.position_floor_rms_mm);
  EXPECT_NE(c.metrics.layer_height_rms_error_mm, a.layer_height_rms_error_mm);
}

TEST(Baseline, ClikPrintsTheShortScenarioWithTheSameOutputs) {
  // controller.kind: clik through the same loop, metrics and files
  const fs::path dir = fresh_dir("clik");
  const Scenario s = load_scenario(kShort, {"controller.kind=clik"});
  const RunResult r = run_world(build_world(s), {dir.string(), true, false, {}});
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.outcome, Outcome::completed);
  EXPECT_EQ(m.joint_limit_violations, 0);
  EXPECT_EQ(m.velocity_limit_violations, 0);
  EXPECT_EQ(m.nozzle_contacts, 0);
  // measured: tracking 0.0347 / 0.0774 mm, angle 0.120 deg, layer 0.0178 mm,
  // coverage 1.0; no OCP is solved. Each bound within 1.5 times its value
  EXPECT_LT(m.tracking_rms_mm, 0.05);
  EXPECT_LT(m.tracking_max_mm, 0.11);
  EXPECT_LT(m.angle_rms_deg, 0.17);
  EXPECT_LT(m.layer_height_rms_error_mm, 0.026);
  EXPECT_GE(m.path_coverage, 0.999);
  EXPECT_EQ(m.solve_time_max_ms, 0.0);
  for (const char* file : {"metrics.json", "trace.csv", "deposit.csv", "scenario.yaml"}) {
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
  EXPECT_NE(read_json(dir / "metrics.json").dump().find("\"outcome\":\"completed\""),
            std::string::npos);
}

TEST(Baseline, PlusMeetsItsLimitsOnTheShortScenario) {
  // PPFC+ with the shipped gains (scenarios/tuned/plus.yaml), docs/controllers.md
  Scenario s = load_scenario(kShort);
  apply_overlay(s, std::string(PPFC_SOURCE_DIR) + "/scenarios/tuned/plus.yaml");
  ASSERT_EQ(s.controller.projection, Projection::task);
  const RunMetrics m = run_world(build_world(s), {"", true, false, {}}).metrics;
  EXPECT_EQ(m.outcome, Outcome::completed);
  EXPECT_EQ(m.joint_limit_violations + m.velocity_limit_violations + m.nozzle_contacts, 0);
  // measured: tracking 0.00526 / 0.0151 mm, angle 0.0865 deg, layer 0.00467
  // mm, speed p5 / p95 5.92 / 6.25 mm/s (the paper's Table I: 0.241 / 0.682,
  // 0.296, 0.0050, 1.76 / 5.21). Each bound within 1.5 times its value
  EXPECT_LE(m.tracking_rms_mm, 0.0078);
  EXPECT_LE(m.tracking_max_mm, 0.022);
  EXPECT_LE(m.angle_rms_deg, 0.125);
  EXPECT_LE(m.layer_height_rms_error_mm, 0.0069);
  const double pd = s.path.speed_mm_s;
  EXPECT_GE(m.speed_along_path_p5_mm_s, 0.9 * pd);
  EXPECT_LE(m.speed_along_path_p95_mm_s, 1.1 * pd);
  EXPECT_EQ(m.backtrack_mm, 0.0);
  EXPECT_GE(m.path_coverage, 0.999);
}

TEST(RunFolder, ASecondWriterIsRefused) {
  const fs::path dir = fresh_dir("locked");
  const FolderLock first(dir.string());  // another ppfc-sim holds the folder
  const Scenario s = load_scenario(kShort);
  try {
    run_world(build_world(s), {dir.string(), true, false, {}});
    ADD_FAILURE() << "a second writer was let in";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is in use by another ppfc-sim"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "trace.csv"));
}

}  // namespace
}  // namespace ppfc::app
