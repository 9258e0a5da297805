// Metrics: exact point-to-polyline distances, ICP registration, and the
// error metrics of a run against an independent brute-force computation.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <fstream>
#include <random>

#include "folder/run_files.hpp"
#include "metrics/metric_facts.hpp"
#include "metrics/metrics.hpp"
#include "metrics/path_progress.hpp"
#include "metrics/polyline_distance.hpp"
#include "metrics/registration.hpp"
#include "metrics/trace.hpp"
#include "ppfc/error.hpp"
#include "temp_files.hpp"
#include "test_support.hpp"

namespace ppfc::app {
namespace {

Eigen::Matrix3Xd wavy_polyline(int n, double spacing) {
  Eigen::Matrix3Xd v(3, n);
  for (int k = 0; k < n; ++k) {
    const double s = k * spacing;
    v.col(k) = Eigen::Vector3d(s, 0.004 * std::sin(200 * s), 0.002 * std::cos(150 * s));
  }
  return v;
}

double brute_force_distance(const Eigen::Matrix3Xd& v, const Eigen::Vector3d& p) {
  double best = INFINITY;
  for (Eigen::Index k = 0; k + 1 < v.cols(); ++k) {
    best = std::min(best, (closest_on_segment(v.col(k), v.col(k + 1), p) - p).norm());
  }
  return best;
}

TEST(PolylineDistance, MatchesBruteForceOverAllSegments) {
  const Eigen::Matrix3Xd v = wavy_polyline(300, 5e-4);
  const PolylineDistance d(v);
  std::mt19937 rng(4);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p =
        v.col(std::uniform_int_distribution<int>(0, 299)(rng)) + 2e-3 * test::random_unit(rng);
    const PolylinePoint c = d.closest(p);
    ASSERT_NEAR(c.distance, brute_force_distance(v, p), 1e-15) << "query " << i;
    ASSERT_NEAR((c.point - p).norm(), c.distance, 1e-15);
  }
}

TEST(PolylineDistance, SegmentsNotVertices) {
  // halfway between two vertices on the line the distance is 0, not half the spacing
  Eigen::Matrix3Xd v(3, 3);
  v << 0, 1e-3, 2e-3, 0, 0, 0, 0, 0, 0;
  const PolylineDistance d(v);
  EXPECT_NEAR(d.closest(Eigen::Vector3d(0.5e-3, 0, 0)).distance, 0.0, 1e-18);
  EXPECT_NEAR(d.closest(Eigen::Vector3d(1.5e-3, 1e-4, 0)).distance, 1e-4, 1e-18);
}

// an L: 20 mm along x, then 20 mm along y, vertices every 0.5 mm
Eigen::Matrix3Xd l_path() {
  Eigen::Matrix3Xd v(3, 81);
  for (int k = 0; k <= 40; ++k) v.col(k) = Eigen::Vector3d(0.5e-3 * k, 0, 0);
  for (int k = 1; k <= 40; ++k) v.col(40 + k) = Eigen::Vector3d(0.02, 0.5e-3 * k, 0);
  return v;
}

TEST(PathProgress, SpeedBacktrackCoverageAndCompletionOfAKnownPrint) {
  const Eigen::Matrix3Xd path = l_path();
  // a print at 6 mm/s every 10 ms, 0.1 mm beside the path, that goes back
  // 1 mm at s = 10 mm, skips s = 25..30 mm at 60 mm/s and stops at s = 35 mm
  std::vector<double> t, s;
  double at = 0;
  for (; at < 10e-3; at += 0.06e-3) s.push_back(at);
  for (; at > 9e-3; at -= 0.06e-3) s.push_back(at);
  for (; at < 25e-3; at += 0.06e-3) s.push_back(at);
  for (; at < 30e-3; at += 0.6e-3) s.push_back(at);
  for (; at <= 35e-3 + 1e-12; at += 0.06e-3) s.push_back(at);
  Eigen::Matrix3Xd printed(3, static_cast<Eigen::Index>(s.size()));
  for (size_t i = 0; i < s.size(); ++i) {
    t.push_back(0.01 * i);
    const Eigen::Vector3d p = s[i] <= 0.02 ? Eigen::Vector3d(s[i], -1e-4, 0)
                                           : Eigen::Vector3d(0.02 + 1e-4, s[i] - 0.02, 0);
    printed.col(static_cast<Eigen::Index>(i)) = p;
  }
  const PathProgress r = path_progress(t, printed, path);
  ASSERT_EQ(r.arc.size(), s.size());
  // the place along the path: s, but for the corner, where the point beside
  // the path projects onto the corner vertex
  for (size_t i = 0; i < s.size(); ++i) {
    if (std::abs(s[i] - 0.02) > 0.2e-3) {
      ASSERT_NEAR(r.arc[i], s[i], 1e-12) << i;
    }
  }
  const auto [lo, hi] = std::minmax_element(r.speed.begin(), r.speed.end());
  EXPECT_NEAR(*lo, -6e-3, 1e-9);
  EXPECT_NEAR(*hi, 60e-3, 1e-9);
  double back = 0;
  for (size_t i = 1; i < s.size(); ++i) back += std::max(0.0, s[i - 1] - s[i]);
  EXPECT_GT(back, 1e-3);
  EXPECT_NEAR(r.backtrack, back, 1e-12);
  // 25.x to 30 mm has points every 0.6 mm: pieces farther than 0.5 mm from all
  // of them are the middle 0.6 - 2 sqrt(0.5^2 - 0.1^2) < 0 mm: none; so only
  // the last 5 mm (35 to 40) are not printed
  EXPECT_NEAR(r.coverage, 35.5 / 40, 0.01);
  EXPECT_NEAR(r.completion, 35.0 / 40, 0.01);
}

TEST(PathProgress, APartSkippedIsNotClaimed) {
  const Eigen::Matrix3Xd path = l_path();
  // along x to 10 mm, then a jump to the corner and on along y to 10 mm:
  // the tool reached 30 mm of the path's 40 but skipped x = 10..20 mm
  std::vector<double> t;
  Eigen::Matrix3Xd printed(3, 400);
  for (int i = 0; i < 400; ++i) {
    t.push_back(0.01 * i);
    printed.col(i) = i < 200 ? Eigen::Vector3d(0.05e-3 * i, 0, 0)
                             : Eigen::Vector3d(0.02, 0.05e-3 * (i - 200), 0);
  }
  const PathProgress r = path_progress(t, printed, path);
  EXPECT_NEAR(*std::max_element(r.arc.begin(), r.arc.end()), 29.95e-3, 1e-9);
  // printed within 0.5 mm: x 0..10.45, 19.5..20 and y 0..10.45 mm; up to
  // where the tool got, the last 0.5 mm of those do not count
  EXPECT_NEAR(r.coverage, 21.4 / 40, 0.002);
  EXPECT_NEAR(r.completion, 20.9 / 40, 0.002);
  EXPECT_GT(*std::max_element(r.speed.begin(), r.speed.end()), 0.1);  // the jump
}

TEST(Trace, TheStatusColumnReadsBackToTheSameEvents) {
  TraceStatus s;
  s.kind = StepKind::ok;
  s.events = kIterationLimit | kCommandLimited | kSensorNan;
  EXPECT_EQ(status_text(s), "ok|iteration_limit|command_limited|sensor_nan");
  const TraceStatus back = parse_status(status_text(s));
  EXPECT_EQ(back.kind, StepKind::ok);
  EXPECT_EQ(back.events, s.events);
  EXPECT_EQ(status_text(parse_status("approach")), "approach");
  EXPECT_EQ(parse_status("fallback|failed").kind, StepKind::fallback);
  try {
    parse_status("ok|melted");
    ADD_FAILURE() << "an unknown event was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "expected an event (iteration_limit, ...), found 'melted'");
  }
  EXPECT_EQ(solve_event(SolveStatus::converged), 0u);
  EXPECT_EQ(solve_event(SolveStatus::stalled), static_cast<std::uint32_t>(kStalled));
  EXPECT_EQ(step_kind(StepStatus::path_complete), StepKind::path_complete);
}

TEST(Registration, RecoversARigidTransform) {
  const Eigen::Matrix3Xd desired = wavy_polyline(400, 5e-4);
  const PolylineDistance d(desired);
  // the printed path: the desired one, moved by 2 mm and 1 deg, sampled between vertices
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d(0.3, 0.5, 0.8).normalized()));
  T.translation() << 1e-3, -0.5e-3, 1.7e-3;
  Eigen::Matrix3Xd printed(3, 399);
  for (int k = 0; k < 399; ++k) printed.col(k) = T * (0.5 * (desired.col(k) + desired.col(k + 1)));
  const Registration r = register_printed_path(printed, d);
  EXPECT_TRUE(r.converged);
  double worst = 0;
  for (double x : r.distances) worst = std::max(worst, x);
  EXPECT_LT(worst, 1e-7) << "after " << r.iterations << " iterations";
  EXPECT_LT((r.desired_to_printed.matrix() - T.matrix()).norm(), 1e-4);
}

TEST(Metrics, AgreeWithABruteForceComputationFromTheCsvFiles) {
  // a synthetic trace over a curved path: noisy positions and axes
  std::mt19937 rng(8);
  const Path path = test::random_curved_path(rng, Eigen::Vector3d(0.4, 0, 0.2), 120, 5e-4, 0.05);
  std::vector<TraceRow> trace;
  for (int k = 0; k < path.segment_count(); ++k) {
    for (int s = 0; s < 3; ++s) {
      TraceRow r;
      r.t = 0.01 * trace.size();
      r.k_hat = k;
      r.lambda = path.length(k) * s / 3.0;
      // the nozzle h_d above the path, scattered, and shifted 1 mm (what ICP removes)
      r.p = path.point(k) + r.lambda * path.direction(k) -
            0.8e-3 * path.interpolated_normal(k, r.lambda) + 5e-5 * test::random_unit(rng) +
            Eigen::Vector3d(1e-3, 0, 0);
      r.n = (path.interpolated_normal(k, r.lambda) + 5e-3 * test::random_unit(rng)).normalized();
      r.h_true = 0.8e-3 + 2e-5 * test::uniform(rng, -1, 1);
      r.h_measured = r.h_true;
      r.extruding = k > 2;
      r.solve_us = 100 + 50 * test::uniform(rng, 0, 1);
      r.q = Eigen::VectorXd::Zero(7);
      r.qd = Eigen::VectorXd::Zero(7);
      r.status.kind = StepKind::ok;
      if (s == 1) r.status.events = kIterationLimit | kSensorInvalid;
      trace.push_back(r);
    }
  }
  RunMetrics m;
  compute_error_metrics(trace, path, 0.8e-3, m);

  // write and read back the CSV files, then recompute without the library's helpers
  const std::string dir = test::fresh_dir("metrics", "csv_files").string();
  {
    RunFolderWriter folder(dir, 7);
    for (const TraceRow& r : trace) folder.append(r);
    RunSetup setup;
    setup.path_points = path.points();
    setup.path_normals = path.normals();
    setup.desired_tool_path = desired_tool_path(path, 0.8e-3);
    std::ofstream(dir + "/path.csv") << path_csv(setup);
  }
  const std::vector<TraceRow> rows = read_trace(CsvFile(dir + "/trace.csv"), 7);
  RunSetup reread_setup;
  read_path_csv(CsvFile(dir + "/path.csv"), reread_setup);
  const Eigen::Matrix3Xd points = reread_setup.path_points, normals = reread_setup.path_normals;
  ASSERT_EQ(rows.size(), trace.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].status.kind, trace[k].status.kind) << k;
    ASSERT_EQ(rows[k].status.events, trace[k].status.events) << k;
  }
  const Path reread(points, normals);

  // positions: apply the registration found above, then brute-force segment distances
  Eigen::Matrix3Xd printed(3, m.printed_points);
  int i = 0;
  for (const TraceRow& r : rows)
    if (r.extruding) printed.col(i++) = r.p;
  // onto the desired tool path, h_d above P_d along -N_d
  const Eigen::Matrix3Xd tool_path = points - 0.8e-3 * normals;
  const Registration reg = register_printed_path(printed, PolylineDistance(tool_path));
  const Eigen::Isometry3d to_desired = reg.desired_to_printed.inverse();
  double sum_sq = 0, sum_angle_sq = 0, sum_gap_sq = 0;
  int count = 0;
  for (const TraceRow& r : rows) {
    if (!r.extruding) continue;
    const double d = brute_force_distance(tool_path, to_desired * r.p);
    sum_sq += d * d;
    const Eigen::Vector3d nd = reread.interpolated_normal(r.k_hat, r.lambda);
    const double a = std::atan2(r.n.cross(nd).norm(), r.n.dot(nd)) * 180 / M_PI;
    sum_angle_sq += a * a;
    sum_gap_sq += std::pow((r.h_true - 0.8e-3) * 1e3, 2);
    ++count;
  }
  EXPECT_EQ(count, m.printed_points);
  EXPECT_NEAR(m.position_rms_mm, 1e3 * std::sqrt(sum_sq / count), 1e-9);
  EXPECT_NEAR(m.angle_rms_deg, std::sqrt(sum_angle_sq / count), 1e-6);
  EXPECT_NEAR(m.layer_height_rms_error_mm, std::sqrt(sum_gap_sq / count), 1e-12);
  // the noise put in: about 0.05 mm lateral scatter
  EXPECT_GT(m.position_rms_mm, 0.01);
  EXPECT_LT(m.position_rms_mm, 0.06);
}

// the one registry of facts about metrics covers metrics.json exactly, and
// the gate's rule for a small PPFC+ error is relative
TEST(MetricFacts, OneEntryPerNumericMetricOfMetricsJson) {
  std::vector<std::string> json_names, facts_names;
  const nlohmann::json metrics = to_json(RunMetrics{});
  for (const auto& [name, value] : metrics.items()) {
    if (value.is_number() && name != "seed") json_names.push_back(name);
  }
  for (const MetricFacts& m : metric_facts()) facts_names.push_back(m.name);
  std::sort(json_names.begin(), json_names.end());  // nlohmann::json orders its keys
  std::sort(facts_names.begin(), facts_names.end());
  EXPECT_EQ(facts_names, json_names);

  EXPECT_TRUE(depends_on_machine("solve_time_p99_ms"));
  EXPECT_TRUE(depends_on_machine("timing_step_us"));
  EXPECT_FALSE(depends_on_machine("tracking_rms_mm"));
  EXPECT_FALSE(depends_on_machine("calibration.translation_mm[0]"));  // no metric
  EXPECT_EQ(find_metric("path_completion")->better, Better::higher);
  EXPECT_EQ(find_metric("bead_on_target")->better, Better::higher);
  // PPFC+'s tracking rms (5.3 um) and layer height rms (3.2 um): 5 %, not a floor
  EXPECT_DOUBLE_EQ(gate_tolerance(*find_metric("tracking_rms_mm"), 0.0053), 0.000265);
  EXPECT_DOUBLE_EQ(gate_tolerance(*find_metric("layer_height_rms_error_mm"), 0.0032), 0.00016);
  EXPECT_DOUBLE_EQ(gate_tolerance(*find_metric("angle_rms_deg"), 0.0), 0.001);
  EXPECT_EQ(gate_tolerance(*find_metric("nozzle_contacts"), 0.0), 0.0);
  EXPECT_EQ(gate_tolerance(*find_metric("path_completion"), 1.0), 0.005);
}

}  // namespace
}  // namespace ppfc::app
