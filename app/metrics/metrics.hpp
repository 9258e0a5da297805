#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/trace.hpp"
#include "ppfc/path.hpp"

namespace ppfc::app {

// mean, standard deviation, RMS, percentiles of a sample
struct SampleStats {
  int count = 0;
  double mean = 0.0, std = 0.0, rms = 0.0, p99 = 0.0, max = 0.0;
};
SampleStats sample_stats(std::vector<double> values);

// The metrics of one run (metrics.json). Errors in mm and deg, times in ms and s.
struct RunMetrics {
  // Table II: printed tool positions (while extruding) registered by ICP onto P_d
  double position_rms_mm = 0, position_std_mm = 0, position_max_mm = 0;
  // tool axis vs the interpolated desired normal (7), while extruding
  double angle_rms_deg = 0, angle_std_deg = 0, angle_max_deg = 0;
  // true gap minus h_d, while extruding
  double layer_height_rms_error_mm = 0, layer_height_max_error_mm = 0;
  double solve_time_mean_ms = 0, solve_time_std_ms = 0, solve_time_p99_ms = 0,
         solve_time_max_ms = 0;
  int solver_failures = 0;       // steps that fell back or stopped
  int printed_points = 0;        // trace rows while extruding
  int icp_iterations = 0;
  double path_completion = 0;    // 0 to 1, arc length reached over the path's
  double sim_duration_s = 0, wall_time_s = 0, realtime_factor = 0;
  int joint_limit_violations = 0, velocity_limit_violations = 0;
  int acceleration_limit_exceedances = 0;
  int nozzle_contacts = 0;
  int torque_clipping_steps = 0;
  int sensor_invalid_readings = 0;
  std::string outcome = "completed";  // or why the run stopped
  std::uint64_t seed = 0;
  std::string scenario, scenario_hash;
};

// The error metrics from a trace and the desired path: everything in
// RunMetrics that the trace determines (the runner fills in the rest).
void compute_error_metrics(const std::vector<TraceRow>& trace, const Path& path,
                           double target_height, RunMetrics& out);

nlohmann::json to_json(const RunMetrics& m);

}  // namespace ppfc::app
