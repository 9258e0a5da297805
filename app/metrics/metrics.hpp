#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/metric_list.hpp"
#include "metrics/outcome.hpp"
#include "metrics/skin_metrics.hpp"
#include "metrics/trace.hpp"
#include "ppfc/path.hpp"

namespace ppfc::app {

// mean, standard deviation, RMS, percentiles of a sample
struct SampleStats {
  int count = 0;
  double mean = 0.0, std = 0.0, rms = 0.0, min = 0.0, p5 = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0,
         max = 0.0;
};
SampleStats sample_stats(std::vector<double> values);

// The metrics of one run (metrics.json). Errors in mm and deg, times in ms
// and s. Each metric is a member generated from metrics/metric_list.hpp,
// which says its unit, its direction and what it measures; the comments here
// say how the runner measures the families.
//
// Its base, SkinMetrics, is what the skin got, in the skin's own frame
// (metrics/skin_metrics.hpp), from the true nozzle on the skin as it is at
// each instant: where the bead landed against where the planner meant it
// (along the skin), the part of the intended bead it covers, the true gap
// against h_d and the nozzle axis against the true normal there. The runner
// fills it in.
//
// - position_*: Table II: printed tool positions (while extruding)
//   registered by ICP onto the desired tool path, P_d offset by h_d along
//   -N_d (where the nozzle should be); distances to the polyline's segments.
// - position_floor_*: the part of that error no controller can remove: the
//   perceived path carried along N_d onto the true skin and lifted by h_d
//   (what a perfect PPFC with a perfect layer-height controller prints),
//   registered the same way. A calibration error along the normal of a
//   curved skin bends the printed path non-rigidly, so this is not zero.
// - tracking_*: the controller's own tracking error: printed tool positions
//   to that achievable path, without registration.
// - speed_along_path_*, backtrack_mm, path_coverage, path_completion: along
//   that path while extruding (metrics/path_progress.hpp).
// - angle_*: tool axis vs the interpolated desired normal (7), while extruding.
// - layer_height_*: true gap minus h_d, while extruding (p95: the 95th
//   percentile of its size, linear between the closest ranks).
// - bead_volume_cv (metrics/bead.hpp, extruder.*): the runner fills it in.
// - timing_*_us: wall time per control step, us, by part (the runner's
//   clock): the OCP solves, the controllers' other work, the plant (physics,
//   joint loop and command stream), the rangefinder and the true gap, the
//   recorder (trace row and its online checks), and, spread over the steps,
//   what follows the loop (metrics, bead, output files); timing_step_us is
//   their sum.
// the fields of metrics.json that are not metrics, X(member, type, initial
// value): how the run ended, its scenario's seed, name and hash
#define PPFC_RUN_RECORD(X)                \
  X(outcome, Outcome, Outcome::completed) \
  X(seed, std::uint64_t, 0)               \
  X(scenario, std::string, )              \
  X(scenario_hash, std::string, )

struct RunMetrics : SkinMetrics {
  PPFC_METRIC_MEMBERS(run)
#define PPFC_RUN_RECORD_MEMBER(member, type, initial) type member{initial};
  PPFC_RUN_RECORD(PPFC_RUN_RECORD_MEMBER)
#undef PPFC_RUN_RECORD_MEMBER
  // the ICP transform of the position metrics: desired tool path -> printed
  // (not in metrics.json; the runner writes it to registration.json)
  Eigen::Matrix4d registration = Eigen::Matrix4d::Identity();
};

// a metric's value as a number (the metric list's type converted)
double metric_value(const RunMetrics& m, MetricId id);

// P_d - h N_d: where the nozzle tip should be along the path
Eigen::Matrix3Xd desired_tool_path(const Path& path, double target_height);

// The error metrics from a trace and the desired path: everything in
// RunMetrics that the trace determines (the runner fills in the rest).
// achievable (the tool path a perfect controller prints, one point per path
// point, see RunMetrics) gives the floor and tracking metrics; without it
// they stay 0.
// printed_at_rest (optional, one per printing row in trace order) are the
// printed tool positions taken back to where the achievable path lies at
// rest, when it moves with the skin or with the robot's own view of it
// (run/truth.hpp): the tracking, speed and coverage then come from them,
// the Table II measure still from the trace's.
// printed_samples (optional) receives each printing row's samples, the
// values these metrics are statistics of (with fewer than 3 printing rows,
// or without achievable, those of the skipped measures stay 0).
void compute_error_metrics(const std::vector<TraceRow>& trace, const Path& path,
                           double target_height, RunMetrics& out,
                           const Eigen::Matrix3Xd* achievable = nullptr,
                           const std::vector<Eigen::Vector3d>* printed_at_rest = nullptr,
                           std::vector<PrintedSample>* printed_samples = nullptr);

// metrics.json's object: every metric and every field of PPFC_RUN_RECORD
// (the outcome as its text)
nlohmann::json to_json(const RunMetrics& m);

// the inverse of to_json: every key of the list, and only those, of the type
// the list gives (null for a double is NaN, as JSON writes it). Throws
// ppfc::Error naming `where` (a file), the key, what was expected and what
// was found: a missing key, an unknown one or a value of another type.
RunMetrics metrics_from_json(const nlohmann::json& j, const std::string& where);

// what the skin got, as one line without a newline, to read beside the
// robot's view: "what the skin got: bead placement rms 0.478 mm (max 1.648),
// on target 60.5 %, true gap error rms 0.016 mm (max 0.062), true angle rms
// 0.725 deg (max 2.403)"
std::string truth_text(const RunMetrics& m);

// the timing_*_us parts as one line, without a newline: "per control step:
// 113.3 us = solver 43.0, controllers 2.3, physics 34.6, sensor 8.7,
// recorder 2.6, after the loop 22.0" (ppfc-sim run, ppfc-bench)
std::string step_timing_text(const RunMetrics& m);

}  // namespace ppfc::app
