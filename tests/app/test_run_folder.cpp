// The run folder (folder/run_folder.hpp): what a run writes reads back as it
// was, and a reader who recomputes a metric from the files gets the metric
// back, with every robot error on and the skin moving (the files then hold
// three frames: the controller's, the plant's and the skin's).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "folder/csv_file.hpp"
#include "folder/run_folder.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kSource = PPFC_SOURCE_DIR;
const std::string kShort = kSource + "/scenarios/short.yaml";

std::vector<Eigen::Vector3d> points(const std::map<std::string, std::vector<double>>& c,
                                    const std::string& x, const std::string& y,
                                    const std::string& z) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < c.at(x).size(); ++i) {
    out.emplace_back(c.at(x)[i], c.at(y)[i], c.at(z)[i]);
  }
  return out;
}

// distance from p to a polyline, every segment tried
double brute_force_distance(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& p) {
  double best = INFINITY;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::Vector3d ab = path[k + 1] - path[k];
    const double f = std::clamp(ab.dot(p - path[k]) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (path[k] + f * ab - p).norm());
  }
  return best;
}

// the polyline's vertex nearest p
std::size_t nearest_vertex(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& p) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    if ((path[k] - p).squaredNorm() < (path[best] - p).squaredNorm()) best = k;
  }
  return best;
}

struct Rms {
  double rms = 0, max = 0;
};
Rms rms_of(const std::vector<double>& v) {
  Rms r;
  double sum_sq = 0;
  for (double x : v) {
    sum_sq += x * x;
    r.max = std::max(r.max, std::abs(x));
  }
  r.rms = std::sqrt(sum_sq / static_cast<double>(v.size()));
  return r;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// short.yaml with every robot error on (the lab's drawn kinematic errors,
// its payload, encoders and series-elastic joints), no calibration error, and
// the skin drifting under the print; with the registration absorbing the
// robot's errors where the approach starts (the default; a measured Panda's
// explicit errors on top), or not: then the robot's view of its nozzle is
// off by its whole kinematic error, kept within what the print survives (a
// joint offset of 2 mrad and smaller drawn errors)
Scenario errors_scenario(bool absorbed) {
  std::vector<ScenarioLayer> layers;
  if (absorbed)
    layers.push_back({kSource + "/scenarios/realism/robots/panda_2.yaml", {}, {}, "p2"});
  layers.push_back({kSource + "/scenarios/realism/lab.yaml",
                    {"robot_error", "encoder", "elasticity"},
                    {},
                    "lab"});
  std::vector<std::string> sets = {"calibration.translation_mm=[0,0,0]",
                                   "calibration.rotation_deg=[0,0,0]",
                                   "patient.drift_mm_per_min=[1.5,-1,0.5]"};
  if (!absorbed) {
    sets.insert(sets.end(),
                {"calibration.absorbs_robot_errors=false", "robot_error.joint_offset_std_rad=0",
                 "robot_error.joint_offset_rad=[0,0,0,0.002,0,0,0]",
                 "robot_error.link_offset_std_mm=0.1", "robot_error.link_rotation_std_deg=0.02"});
  }
  layers.push_back({"", {}, sets, "--set"});
  return compose_layers(kShort, layers);
}

// one run of each case, its folder kept for the process (removed at its end)
struct ErrorsRun {
  explicit ErrorsRun(bool absorbed)
      : dir(test::fresh_dir("run_folder", absorbed ? "absorbed" : "not_absorbed")) {
    RunOptions options;
    options.out_dir = dir.string();
    options.quiet = true;
    options.keep_trace = true;
    result = run_world(build_world(errors_scenario(absorbed)), options);
  }
  ~ErrorsRun() { fs::remove_all(dir); }
  fs::path dir;
  RunResult result;
};

const ErrorsRun& errors_run(bool absorbed) {
  static ErrorsRun absorbed_run(true), not_absorbed_run(false);
  return absorbed ? absorbed_run : not_absorbed_run;
}

class RobotErrors : public ::testing::TestWithParam<bool> {
 protected:
  static const fs::path& dir() { return errors_run(GetParam()).dir; }
  static const RunResult& result() { return errors_run(GetParam()).result; }
};

TEST_P(RobotErrors, TrackingRecomputedFromTheFilesIsTheMetric) {
  const nlohmann::json metrics = read_json(dir() / "metrics.json");
  ASSERT_EQ(metrics.at("outcome"), "completed");
  const auto printed = test::csv_columns(dir() / "printed.csv");
  const auto achievable = points(test::csv_columns(dir() / "achievable_path.csv"), "x", "y", "z");
  const auto tracked = points(printed, "tracked_x", "tracked_y", "tracked_z");
  ASSERT_EQ(static_cast<int>(tracked.size()), metrics.at("printed_points").get<int>());
  std::vector<double> mm;
  for (const Eigen::Vector3d& p : tracked) mm.push_back(brute_force_distance(achievable, p) * 1e3);
  const Rms tracking = rms_of(mm);
  std::printf("tracking from printed.csv: rms %.9f mm, max %.9f mm; metrics.json %.9f, %.9f\n",
              tracking.rms, tracking.max, metrics.at("tracking_rms_mm").get<double>(),
              metrics.at("tracking_max_mm").get<double>());
  // the files hold each double exactly (shortest round trip): the brute-force
  // segment search and the kd-tree's differ by rounding only (1e-16 m)
  EXPECT_NEAR(tracking.rms, metrics.at("tracking_rms_mm").get<double>(), 1e-9);
  EXPECT_NEAR(tracking.max, metrics.at("tracking_max_mm").get<double>(), 1e-9);
  // the controller's own positions (trace.csv's p) are in another frame: p
  // less the part along the path's normal of the skin's displacement and the
  // robot's own error at the nozzle (trace.csv's skin_d and belief), which
  // move the skin the robot follows along its normal. On the forearm (radius
  // 30 mm) with offsets under 1 mm the tangent-plane reading is good to
  // |o|^2 / 2R < 0.02 mm, and a normal that turns 1 deg per path point to
  // another 0.02 mm
  const auto trace = test::csv_columns(dir() / "trace.csv");
  const auto path = test::csv_columns(dir() / "path.csv");
  const auto normals = points(path, "nx", "ny", "nz");
  std::vector<double> naive;
  double apart = 0, off_reference = 0;
  for (std::size_t i = 0, j = 0; i < trace.at("t").size(); ++i) {
    if (trace.at("extruding")[i] != 1.0) continue;
    const auto at = [&](const char* x, const char* y, const char* z) {
      return Eigen::Vector3d(trace.at(x)[i], trace.at(y)[i], trace.at(z)[i]);
    };
    const Eigen::Vector3d p = at("px", "py", "pz");
    const Eigen::Vector3d o =
        at("skin_dx", "skin_dy", "skin_dz") + at("belief_x", "belief_y", "belief_z");
    const Eigen::Vector3d n = normals[nearest_vertex(achievable, p)];
    off_reference = std::max(off_reference, (tracked[j] - (p - o.dot(n) * n)).norm() * 1e3);
    naive.push_back(brute_force_distance(achievable, p) * 1e3);
    apart = std::max(apart, (p - tracked[j++]).norm() * 1e3);
  }
  std::printf(
      "trace.csv's p against achievable_path.csv: rms %.4f mm; p and tracked up to %.6f "
      "mm apart, tracked and p - (o.n) n up to %.6f mm\n",
      rms_of(naive).rms, apart, off_reference);
  // measured 2026-12-25: apart 0.2738 mm (seed 1, either case; seeds 2 and
  // 3: 0.230 to 1.110 mm), so more than 0.19. The reference's residual at
  // this seed: 0.0033 mm absorbed, 0.0149 mm not, each bounded at 1.5 times.
  // It depends on the drawn errors (seeds 2 and 3: 0.0101 / 0.0482 and
  // 0.0162 / 0.0213 mm), so the tangent-plane estimate of 0.04 mm above is
  // not a bound for every draw (docs/results/test-bounds.md)
  EXPECT_GT(apart, 0.19);
  EXPECT_LT(off_reference, GetParam() ? 0.0049 : 0.0224);
}

TEST(RobotErrorsNotAbsorbed, TheBeliefIsTheControllersPositionLessThePlantsNozzle) {
  // not absorbed by the registration: the robot's view is its own forward
  // kinematics against the plant's nozzle, to rounding
  const auto trace = test::csv_columns(errors_run(false).dir / "trace.csv");
  double largest = 0;
  for (std::size_t i = 0; i < trace.at("t").size(); ++i) {
    for (const char* a : {"x", "y", "z"}) {
      const std::string axis(a);
      const double belief = trace.at("belief_" + axis)[i];
      const double p = trace.at("p" + axis)[i], true_p = trace.at("true_p" + axis)[i];
      ASSERT_NEAR(belief, p - true_p, 1e-15) << "row " << i;
      largest = std::max(largest, std::abs(belief));
    }
  }
  std::printf("largest belief component: %.4f mm\n", largest * 1e3);
  // the errors are on: the robot is not its own model (measured 0.72 mm at
  // seed 1; 1.41 and 1.14 mm at seeds 2 and 3)
  EXPECT_GT(largest, 0.5e-3);
}

TEST_P(RobotErrors, TheFolderReadsBackAsTheRunWroteIt) {
  const RunFolder f = load_run(dir());
  const std::vector<TraceRow>& trace = result().trace;
  ASSERT_EQ(f.record.trace.size(), trace.size());
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const TraceRow &a = trace[i], &b = f.record.trace[i];
    ASSERT_EQ(a.t, b.t);
    ASSERT_EQ(a.q, b.q);
    ASSERT_EQ(a.qd, b.qd);
    ASSERT_EQ(a.p, b.p);
    ASSERT_EQ(a.p_true, b.p_true);
    ASSERT_EQ(a.belief, b.belief);
    ASSERT_EQ(a.skin_offset, b.skin_offset);
    ASSERT_EQ(a.progress, b.progress);
    ASSERT_EQ(a.k_hat, b.k_hat);
    ASSERT_EQ(a.status.events, b.status.events);
    ASSERT_TRUE(a.h_true == b.h_true || (std::isnan(a.h_true) && std::isnan(b.h_true)));
  }
  ASSERT_EQ(f.record.deposit.size(), result().deposit.size());
  for (std::size_t i = 0; i < result().deposit.size(); ++i) {
    ASSERT_EQ(f.record.deposit[i].point, result().deposit[i].point);
    ASSERT_EQ(f.record.deposit[i].placement_mm, result().deposit[i].placement_mm);
  }
  EXPECT_EQ(f.setup.dof, 7);
  EXPECT_EQ(f.setup.scenario, "short");
  EXPECT_TRUE(f.setup.scene.movable_skin);
  EXPECT_EQ(f.metrics.printed_points, static_cast<int>(f.record.printed.size()));
}

TEST_P(RobotErrors, EverySampledMetricIsTheStatisticOfItsColumn) {
  const nlohmann::json m = read_json(dir() / "metrics.json");
  const auto printed = test::csv_columns(dir() / "printed.csv");
  const auto deposit = test::csv_columns(dir() / "deposit.csv");
  const auto finite = [](std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    return v;
  };
  // the same values summed in the same order: equal to the last bits
  const auto expect = [&](const std::vector<double>& v, const char* rms, const char* max) {
    const Rms r = rms_of(finite(v));
    EXPECT_NEAR(r.rms, m.at(rms).get<double>(), 1e-12 * std::max(1.0, r.rms)) << rms;
    if (max) EXPECT_NEAR(r.max, m.at(max).get<double>(), 1e-12 * std::max(1.0, r.max)) << max;
  };
  expect(printed.at("tracking_mm"), "tracking_rms_mm", "tracking_max_mm");
  expect(printed.at("angle_deg"), "angle_rms_deg", "angle_max_deg");
  expect(printed.at("layer_error_mm"), "layer_height_rms_error_mm", "layer_height_max_error_mm");
  expect(printed.at("position_mm"), "position_rms_mm", "position_max_mm");
  expect(deposit.at("placement_mm"), "bead_placement_rms_mm", "bead_placement_max_mm");
  expect(deposit.at("true_angle_deg"), "true_angle_rms_deg", "true_angle_max_deg");
  const std::vector<double> speed = finite(printed.at("speed_mm_s"));
  EXPECT_NEAR(*std::max_element(speed.begin(), speed.end()),
              m.at("speed_along_path_max_mm_s").get<double>(), 1e-12);
  EXPECT_NEAR(*std::min_element(speed.begin(), speed.end()),
              m.at("speed_along_path_min_mm_s").get<double>(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Registration, RobotErrors, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& i) {
                           return i.param ? "Absorbed" : "NotAbsorbed";
                         });

// ---- the dialect ----

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

TEST(RunFolderCsv, ReadsQuotedCellsAndLeavesOutARowCutShort) {
  const fs::path dir = test::fresh_dir("run_folder", "csv");
  CsvLine line;
  std::string text;
  line.text("a").text("b,c").append_to(text);
  line.number(0.1).number(std::nan("")).append_to(text);
  write(dir / "ok.csv", text + "0.5,\"x\"\n1,2");  // the last row has no newline
  const CsvFile f(dir / "ok.csv");
  ASSERT_EQ(f.header(), (std::vector<std::string>{"a", "b,c"}));
  ASSERT_EQ(f.rows(), 2u);
  EXPECT_EQ(f.number(0, 0), 0.1);
  EXPECT_TRUE(std::isnan(f.number(0, 1)));
  EXPECT_EQ(f.text(1, 1), "x");
  // a bad cell names the file, the line and the column
  write(dir / "bad.csv", "a,b\n1,2\n3,oops\n");
  const CsvFile bad(dir / "bad.csv");
  EXPECT_EQ(test::error_of([&] { bad.number(1, 1); }),
            (dir / "bad.csv").string() + ":3: column 'b': expected a number, found 'oops'");
  write(dir / "short.csv", "a,b\n1\n");
  EXPECT_EQ(test::error_of([&] { CsvFile{dir / "short.csv"}; }),
            (dir / "short.csv").string() + ":2: expected 2 cells, found 1");
  EXPECT_NE(test::error_of([&] { load_run(dir); }).find("is not a finished ppfc-sim run"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ppfc::app
