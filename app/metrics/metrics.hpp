#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

// The metrics of one run (metrics.json). Errors in mm and deg, times in ms and s.
// Its base, SkinMetrics, is what the skin got, in the skin's own frame
// (metrics/skin_metrics.hpp), from the true nozzle on the skin as it is at
// each instant: where the bead landed against where the planner meant it
// (along the skin), the part of the intended bead it covers, the true gap
// against h_d and the nozzle axis against the true normal there. The runner
// fills it in.
struct RunMetrics : SkinMetrics {
  // Table II: printed tool positions (while extruding) registered by ICP onto
  // the desired tool path, P_d offset by h_d along -N_d (where the nozzle
  // should be); distances to the polyline's segments
  double position_rms_mm = 0, position_std_mm = 0, position_max_mm = 0;
  // The part of that error no controller can remove: the perceived path
  // carried along N_d onto the true skin and lifted by h_d (what a perfect
  // PPFC with a perfect layer-height controller prints), registered the same
  // way. A calibration error along the normal of a curved skin bends the
  // printed path non-rigidly, so this is not zero.
  double position_floor_rms_mm = 0, position_floor_max_mm = 0;
  // the controller's own tracking error: printed tool positions to that
  // achievable path, without registration
  double tracking_rms_mm = 0, tracking_std_mm = 0, tracking_max_mm = 0;
  // along that path while extruding (metrics/path_progress.hpp): speed
  // percentiles, the distance travelled backwards, and the fraction of the
  // path with a printed tool position within 0.5 mm
  double speed_along_path_p5_mm_s = 0, speed_along_path_p50_mm_s = 0, speed_along_path_p95_mm_s = 0,
         speed_along_path_max_mm_s = 0, speed_along_path_min_mm_s = 0;
  double backtrack_mm = 0;
  double path_coverage = 0;
  // tool axis vs the interpolated desired normal (7), while extruding
  double angle_rms_deg = 0, angle_std_deg = 0, angle_max_deg = 0;
  // true gap minus h_d, while extruding
  double layer_height_rms_error_mm = 0, layer_height_max_error_mm = 0;
  // the bead's volume per mm over 1 mm bins of the printed path, std / mean
  // (metrics/bead.hpp, extruder.*): the runner fills it in
  double bead_volume_cv = 0;
  double solve_time_mean_ms = 0, solve_time_std_ms = 0, solve_time_p99_ms = 0,
         solve_time_max_ms = 0;
  // the part of each solve after the measurement (in rti its feedback
  // phase; in the other modes all of it)
  double feedback_time_mean_ms = 0, feedback_time_p99_ms = 0, feedback_time_max_ms = 0;
  int solver_failures = 0;       // steps that fell back or stopped
  int solve_overruns = 0;        // solves slower than controller.time_limit_ms
  int solves_not_converged = 0;  // cut by an iteration or time cap, stalled or failed
  int qp_limit_steps = 0;        // steps whose QP hit controller.realtime_qp_iterations
  int printed_points = 0;        // trace rows while extruding
  int icp_iterations = 0;
  // 0 to 1: the printed part of the path (as path_coverage) from its start
  // up to the farthest point the tool reached; a skipped part never counts
  double path_completion = 0;
  double sim_duration_s = 0, wall_time_s = 0, realtime_factor = 0;
  // wall time per control step, us, by part (the runner's clock): the OCP
  // solves, the controllers' other work, the plant (physics, joint loop and
  // command stream), the rangefinder and the true gap, the recorder (trace
  // row and its online checks), and, spread over the steps, what follows the
  // loop (metrics, bead, output files); timing_step_us is their sum
  double timing_solver_us = 0, timing_controller_us = 0, timing_physics_us = 0,
         timing_sensor_us = 0, timing_record_us = 0, timing_post_us = 0, timing_step_us = 0;
  int joint_limit_violations = 0, velocity_limit_violations = 0;
  int acceleration_limit_exceedances = 0;
  long command_rate_limited_samples = 0;  // joint-samples the interface's limiter changed
  int nozzle_contacts = 0;
  int torque_clipping_steps = 0;
  int sensor_invalid_readings = 0;    // samples dropped, out of range or without a hit
  int sensor_nan_readings = 0;        // samples that arrived as NaN flagged valid
  std::string outcome = "completed";  // or why the run stopped
  // the ICP transform of the position metrics: desired tool path -> printed
  // (not in metrics.json; the runner writes it to registration.json)
  Eigen::Matrix4d registration = Eigen::Matrix4d::Identity();
  std::uint64_t seed = 0;
  std::string scenario, scenario_hash;
};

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
void compute_error_metrics(const std::vector<TraceRow>& trace, const Path& path,
                           double target_height, RunMetrics& out,
                           const Eigen::Matrix3Xd* achievable = nullptr,
                           const std::vector<Eigen::Vector3d>* printed_at_rest = nullptr);

nlohmann::json to_json(const RunMetrics& m);

// one metrics.json value as a CSV cell: strings as they are, doubles with
// 17 digits (they read back equal), null (a NaN) empty, the rest as JSON
std::string metric_text(const nlohmann::json& value);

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
