// The realism models in closed loop, each against an independent account of
// what it should do: a drifting patient against the drift itself, a
// breathing one against the layer-height loop's own lag, a sensor beside the
// nozzle against a flat skin and against the forearm's geometry, the truth
// metrics against a reading of the run's CSV files, the scan against the
// exact skin, and the lab preset on every controller.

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

#include "metrics/polyline_distance.hpp"
#include "ppfc/error.hpp"
#include "ppfc/robot_model.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "skin_test_support.hpp"
#include "surface/mesh_io.hpp"
#include "surface/skin.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kSource = PPFC_SOURCE_DIR;
const std::string kNominal = kSource + "/scenarios/nominal.yaml";
const std::string kShort = kSource + "/scenarios/short.yaml";
const std::string kPlus = kSource + "/scenarios/tuned/plus.yaml";
const std::string kLab = kSource + "/scenarios/realism/lab.yaml";

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("realism", name); }

Scenario scenario(const std::string& file, const std::vector<std::string>& sets,
                  bool plus = false) {
  Scenario s = load_scenario(file);
  if (plus) apply_overlay(s, kPlus);
  for (const std::string& set : sets) apply_override_string(s, set);
  validate_scenario(s, "test");
  return s;
}

RunResult run(const Scenario& s, const fs::path& dir, bool keep_trace = false) {
  RunOptions options;
  options.out_dir = dir.string();
  options.quiet = true;
  options.keep_trace = keep_trace;
  return run_world(build_world(s), options);
}

const std::vector<std::string> kNoCalibration = {"calibration.translation_mm=[0,0,0]",
                                                 "calibration.rotation_deg=[0,0,0]"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(Realism, ADriftAcrossTheLinesMovesTheBeadByTheDriftItself) {
  // PPFC+ with no calibration error: the skin drifts 0.4 mm/min across the
  // raster's lines (skin y) under a plan that stays where the skin was; the
  // bead lands off the intended lines by the drift at each deposit time,
  // while the robot's own tracking stays what it was
  const fs::path still_dir = fresh_dir("still"), drift_dir = fresh_dir("drift");
  const RunMetrics still = run(scenario(kNominal, kNoCalibration, true), still_dir).metrics;
  const RunMetrics drift =
      run(scenario(kNominal, with(kNoCalibration, {"patient.drift_mm_per_min=[0,0.4,0]"}), true),
          drift_dir)
          .metrics;
  ASSERT_EQ(still.outcome, Outcome::completed);
  ASSERT_EQ(drift.outcome, Outcome::completed);
  const std::vector<double> t = test::csv_columns(drift_dir / "deposit.csv").at("t");
  double sum = 0;
  for (double time : t) sum += std::pow(0.4 / 60.0 * time, 2);
  const double drift_rms = std::sqrt(sum / t.size());
  RecordProperty("drift_rms_mm", std::to_string(drift_rms));
  RecordProperty("bead_placement_rms_mm", std::to_string(drift.bead_placement_rms_mm));
  // measured 0.248 mm against 0.261 (5 % less: the raster's turns run along
  // the drift); without the drift 0.00149 mm
  EXPECT_NEAR(drift.bead_placement_rms_mm, drift_rms, 0.1 * drift_rms);
  EXPECT_LT(still.bead_placement_rms_mm, 0.0022);
  EXPECT_NEAR(drift.tracking_rms_mm, still.tracking_rms_mm, 0.1 * still.tracking_rms_mm);
  EXPECT_EQ(drift.nozzle_contacts, 0);
}

TEST(Realism, ABreathingSkinIsFollowedWithTheLayerLoopsLag) {
  // the skin rises and falls 0.5 mm every 4 s under PPFC+: the rangefinder
  // sees the moving skin, so the nozzle follows it, behind by the first-order
  // loop's steady-state error A w / sqrt(k^2 + w^2) (k = layer_height.gain);
  // a nozzle that did not follow would be A / sqrt(2) off in rms
  const Scenario s =
      scenario(kShort, with(kNoCalibration, {"patient.breathing_amplitude_mm=[0,0,0.5]"}), true);
  const RunMetrics m = run(s, fresh_dir("breathing")).metrics;
  ASSERT_EQ(m.outcome, Outcome::completed);
  const double w = 2 * M_PI / s.patient.breathing_period_s, k = s.layer_height.gain;
  const double lag_rms = 0.5 * w / std::sqrt(k * k + w * w) / std::sqrt(2.0);
  RecordProperty("predicted_true_gap_rms_mm", std::to_string(lag_rms));
  RecordProperty("true_gap_rms_error_mm", std::to_string(m.true_gap_rms_error_mm));
  // measured 0.0214 against 0.0222 (3.6 % below: the loop's own noise and the
  // sampled, 10 ms loop are not the continuous one)
  EXPECT_NEAR(m.true_gap_rms_error_mm, lag_rms, 0.1 * lag_rms);
  EXPECT_EQ(m.nozzle_contacts, 0);
}

TEST(Realism, AParallelMountBesideTheNozzleHoldsTheGapOnAFlatSkin) {
  // 15 mm beside the tip, looking along the nozzle: on a flat skin square to
  // the nozzle the skin under its spot is the skin under the nozzle
  const fs::path dir = fresh_dir("flat");
  const std::string skin = test_skin::write_flat_skin(dir);
  const std::vector<std::string> flat = with(
      kNoCalibration, {"skin.source=mesh", "skin.mesh=" + skin, "skin.position_mm=[450,0,180]"});
  const RunMetrics tip = run(scenario(kShort, flat, true), dir / "tip").metrics;
  const RunMetrics beside =
      run(scenario(kShort, with(flat, {"rangefinder.offset_mm=[0,15,0]"}), true), dir / "beside")
          .metrics;
  ASSERT_EQ(tip.outcome, Outcome::completed);
  ASSERT_EQ(beside.outcome, Outcome::completed);
  RecordProperty("tip_true_gap_rms_mm", std::to_string(tip.true_gap_rms_error_mm));
  RecordProperty("beside_true_gap_rms_mm", std::to_string(beside.true_gap_rms_error_mm));
  RecordProperty("beside_true_gap_max_mm", std::to_string(beside.true_gap_max_error_mm));
  // measured 0.00210 mm at the tip, 0.00208 beside it (0.0066 at most)
  EXPECT_LT(tip.true_gap_rms_error_mm, 0.0031);
  EXPECT_NEAR(beside.true_gap_rms_error_mm, tip.true_gap_rms_error_mm,
              0.05 * tip.true_gap_rms_error_mm);
  EXPECT_LT(beside.true_gap_max_error_mm, 0.0098);
  EXPECT_EQ(beside.nozzle_contacts, 0);
}

// where the line p + s n meets the elliptic cylinder (y/a)^2 + (z/b)^2 = 1
// (skin frame, metres) from outside, the smaller root; NaN if it misses
double to_cylinder(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double a, double b) {
  const double qa = n.y() * n.y() / (a * a) + n.z() * n.z() / (b * b);
  const double qb = 2 * (p.y() * n.y() / (a * a) + p.z() * n.z() / (b * b));
  const double qc = p.y() * p.y() / (a * a) + p.z() * p.z() / (b * b) - 1;
  const double disc = qb * qb - 4 * qa * qc;
  return disc < 0 ? std::nan("") : (-qb - std::sqrt(disc)) / (2 * qa);
}

TEST(Realism, AParallelMountBesideTheNozzleMisreadsTheForearmByItsDrop) {
  // the same mount over a smooth forearm (no bumps, no wound): the skin under
  // the sensor lies lower than under the nozzle by the drop of the cylinder
  // 15 mm away, so the layer loop holds the nozzle that much too low. The
  // drop at each printed step comes from the ellipse's own equation at the
  // step's pose (forward kinematics of the trace's joints), not from a mesh
  const fs::path dir = fresh_dir("forearm");
  const Scenario s =
      scenario(kShort,
               with(kNoCalibration,
                    {"skin.bumps=0", "skin.wound_depth_mm=0", "rangefinder.offset_mm=[0,15,0]",
                     // the misread itself is measured here, so
                     // the run is not stopped for the gap it
                     // causes (PrintOutcome tests that stop)
                     "sim.max_gap_error_s=1000", "sim.min_path_coverage=0"}),
               true);
  const RunResult r = run(s, dir, true);
  ASSERT_EQ(r.metrics.outcome, Outcome::completed);
  const RobotModel model = RobotModel::from_urdf_file(s.robot.urdf, "panda_link0", "panda_tool");
  Kinematics kin(model.dof());
  const Eigen::Isometry3d skin = skin_pose(s.skin);
  const double a = s.skin.semi_axis_y_mm * 1e-3, b = s.skin.semi_axis_z_mm * 1e-3;
  double predicted = 0, measured = 0;
  int n = 0;
  for (const TraceRow& row : r.trace) {
    if (!row.extruding || !std::isfinite(row.h_true) || !std::isfinite(row.h_measured)) continue;
    forward_kinematics(model, row.q, kin);
    const Eigen::Vector3d tip = skin.inverse() * kin.p;
    const Eigen::Vector3d axis = skin.linear().transpose() * kin.n;
    const Eigen::Vector3d sensor = skin.inverse() * (kin.p + kin.R * Eigen::Vector3d(0, 0.015, 0));
    // the gap the reading says, less the sensor's drop below the nozzle's skin
    const double drop = to_cylinder(sensor, axis, a, b) - to_cylinder(tip, axis, a, b);
    predicted += row.h_measured - drop - s.layer_height.target_mm * 1e-3;
    measured += row.h_true - s.layer_height.target_mm * 1e-3;
    ++n;
  }
  ASSERT_GT(n, 300);
  predicted /= n;
  measured /= n;
  RecordProperty("predicted_mean_layer_error_mm", std::to_string(predicted * 1e3));
  RecordProperty("measured_mean_layer_error_mm", std::to_string(measured * 1e3));
  RecordProperty("nozzle_contacts", static_cast<int>(r.metrics.nozzle_contacts));
  EXPECT_LT(measured, -1.2e-3) << "the nozzle sits well below its target (-1.69 mm)";
  EXPECT_NEAR(measured, predicted, 0.05 * std::abs(predicted));
  EXPECT_GT(r.metrics.nozzle_contacts, 0) << "the drop is more than h_d: the nozzle is in the skin";
}

TEST(Realism, TheTruthMetricsAgreeWithTheRunsFilesReadIndependently) {
  // the nominal run's bead points against its intended path, from the CSV
  // files, by brute force over the segments; its true gaps cast again from
  // trace.csv's nozzle along its axis onto the true skin's triangles
  const fs::path dir = fresh_dir("truth");
  const Scenario short_scenario = scenario(kShort, {});
  const RunMetrics m = run(short_scenario, dir).metrics;
  const auto deposit = test::csv_columns(dir / "deposit.csv");
  const auto intended = test::csv_columns(dir / "intended_path.csv");
  const auto trace = test::csv_columns(dir / "trace.csv");
  const std::size_t points = intended.at("x").size();
  const auto at = [&](const std::map<std::string, std::vector<double>>& c, const char* x,
                      const char* y, const char* z, std::size_t k) {
    return Eigen::Vector3d(c.at(x)[k], c.at(y)[k], c.at(z)[k]);
  };
  double sum = 0, worst = 0, gap_sum = 0, worst_gap = 0;
  const std::size_t samples = deposit.at("t").size();
  const World w = build_world(short_scenario);
  Eigen::AlignedBox3d box;
  for (std::size_t k = 0; k < points; ++k) box.extend(at(intended, "x", "y", "z", k));
  box.min() -= Eigen::Vector3d::Constant(5e-3);
  box.max() += Eigen::Vector3d::Constant(5e-3);
  const std::vector<Eigen::Matrix3d> triangles = test_skin::triangles_in(w.true_skin, box);
  std::size_t row = 0;  // the trace row of deposit sample i: the i-th extruding one
  for (std::size_t i = 0; i < samples; ++i) {
    while (trace.at("extruding")[row] != 1.0) ++row;
    const Eigen::Vector3d tip = at(trace, "px", "py", "pz", row);
    const Eigen::Vector3d axis = at(trace, "nx", "ny", "nz", row).normalized();
    const double gap = test_skin::brute_ray(triangles, tip, axis);
    ++row;
    worst_gap = std::max(worst_gap, std::abs(gap - deposit.at("gap")[i]));
    const Eigen::Vector3d p = at(deposit, "x", "y", "z", i);
    double best = 1e9;
    Eigen::Vector3d off = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();
    for (std::size_t k = 0; k + 1 < points; ++k) {
      const Eigen::Vector3d a = at(intended, "x", "y", "z", k);
      const Eigen::Vector3d b = at(intended, "x", "y", "z", k + 1);
      const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      const Eigen::Vector3d c = a + s * (b - a);
      if ((p - c).norm() < best) {
        best = (p - c).norm();
        off = p - c;
        normal = ((1 - s) * at(intended, "nx", "ny", "nz", k) +
                  s * at(intended, "nx", "ny", "nz", k + 1))
                     .normalized();
      }
    }
    const double along = (off - off.dot(normal) * normal).norm() * 1e3;
    sum += along * along;
    worst = std::max(worst, along);
    gap_sum += std::pow((gap - 0.8e-3) * 1e3, 2);
  }
  EXPECT_NEAR(m.bead_placement_rms_mm, std::sqrt(sum / samples), 1e-6);
  EXPECT_NEAR(m.bead_placement_max_mm, worst, 1e-6);
  // the files' 17 digits and the same triangles: rounding only
  EXPECT_LT(worst_gap, 1e-10);
  EXPECT_NEAR(m.true_gap_rms_error_mm, std::sqrt(gap_sum / samples), 1e-9);
  EXPECT_GT(m.bead_on_target, 0.65);  // measured 0.969
  EXPECT_LT(m.bead_on_target, 1.0);
}

TEST(Realism, ANoiseFreeScanAtTheMeshsResolutionPlansTheExactSkinsPath) {
  // the world's path on the scan (noise 0, 1 mm, the smallest radius)
  // against its path on the exact skin, both through the nominal calibration
  const World exact = build_world(scenario(kNominal, {}));
  const World scanned = build_world(
      scenario(kNominal, {"scan.enabled=true", "scan.spacing_mm=1", "scan.normal_radius_mm=1"}));
  ASSERT_TRUE(scanned.scan.has_value());
  const PolylineDistance path(exact.path.points());
  double worst = 0, worst_deg = 0;
  for (int k = 0; k < scanned.path.size(); ++k) {
    const PolylinePoint c = path.closest(scanned.path.point(k));
    worst = std::max(worst, c.distance);
    const double lambda = (c.point - exact.path.point(c.segment)).norm();
    const Eigen::Vector3d n = exact.path.interpolated_normal(c.segment, lambda);
    const Eigen::Vector3d s = scanned.path.normal(k);
    const double deg = std::atan2(n.cross(s).norm(), n.dot(s)) * 180 / M_PI;
    worst_deg = std::max(worst_deg, deg);
  }
  RecordProperty("largest_point_error_mm", std::to_string(worst * 1e3));
  RecordProperty("largest_normal_error_deg", std::to_string(worst_deg));
  // measured 0.023 mm and 0.17 deg (docs/realism.md)
  EXPECT_LT(worst, 0.034e-3);
  EXPECT_LT(worst_deg, 0.25);
}

TEST(Realism, AMountInsideTheSkinIsRefusedAndAMisreadingOneWarned) {
  try {
    build_world(scenario(kNominal, {"rangefinder.offset_mm=[15,0,20]"}));
    ADD_FAILURE() << "a sensor 20 mm along the nozzle past its tip was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("nominal.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("'rangefinder.offset_mm'"), std::string::npos) << what;
    EXPECT_NE(what.find("inside the skin"), std::string::npos) << what;
    EXPECT_NE(what.find("negative z"), std::string::npos) << what;
  }
  const World parallel = build_world(scenario(kNominal, {"rangefinder.offset_mm=[0,15,-20]"}));
  ASSERT_EQ(parallel.warnings.size(), 1u);
  EXPECT_NE(parallel.warnings[0].find("inside it"), std::string::npos) << parallel.warnings[0];
  const World aimed = build_world(scenario(
      kNominal, {"rangefinder.offset_mm=[0,15,-20]", "rangefinder.direction=[0,-15,20.8]"}));
  EXPECT_TRUE(aimed.warnings.empty());
  EXPECT_TRUE(build_world(scenario(kNominal, {})).warnings.empty());
}

TEST(Realism, TheLabPresetPrintsSafelyWithEveryController) {
  // what the skin got, each bound within 1.5 times the value measured
  // (2026-12-25, main 481f2a3: bead_on_target per stretch): bead placement
  // rms 0.503 / 0.332 / 0.310 mm, on target 0.976 / 0.679 / 0.921, true gap
  // rms 0.0699 / 0.0422 / 0.0666 mm
  struct Bounds {
    const char* controller;
    double placement_mm, on_target, gap_mm;
  };
  for (const Bounds& b : {Bounds{"paper", 0.75, 0.66, 0.10}, Bounds{"plus", 0.49, 0.46, 0.063},
                          Bounds{"clik", 0.46, 0.62, 0.099}}) {
    const char* controller = b.controller;
    Scenario s = load_scenario(kShort);
    if (std::string(controller) == "plus") apply_overlay(s, kPlus);
    if (std::string(controller) == "clik") apply_override_string(s, "controller.kind=clik");
    apply_overlay(s, kLab);
    validate_scenario(s, "test");
    const RunMetrics m = run(s, fresh_dir(std::string("lab_") + controller)).metrics;
    EXPECT_EQ(m.outcome, Outcome::completed) << controller;
    EXPECT_EQ(m.nozzle_contacts, 0) << controller;
    EXPECT_EQ(m.joint_limit_violations, 0) << controller;
    EXPECT_EQ(m.velocity_limit_violations, 0) << controller;
    EXPECT_LT(m.bead_placement_rms_mm, b.placement_mm) << controller;
    EXPECT_GT(m.bead_on_target, b.on_target) << controller;
    EXPECT_LT(m.true_gap_rms_error_mm, b.gap_mm) << controller;
  }
}

}  // namespace
}  // namespace ppfc::app
