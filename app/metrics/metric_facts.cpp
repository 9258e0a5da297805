#include "metrics/metric_facts.hpp"

#include <algorithm>
#include <cmath>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// what a family of metrics measures (its rms, std and max alike), as the
// metric tables of README.md and docs/usage.md say it
const char* const kRegistered =
    "Table II's measure: printed tool positions registered (ICP) onto `P_d - h_d N_d`";
const char* const kFloor =
    "the same for a perfect controller's tool path: the calibration error's floor";
const char* const kTracking = "printed tool positions against the achievable path, no registration";
const char* const kSpeed = "tool displacement along the achievable path per control period";
const char* const kAngle = "tool axis against the interpolated desired normal (7)";
const char* const kLayer = "true gap minus `h_d`, in the robot's view";
const char* const kPlacement = "deposit points against the intended path, along the skin";
const char* const kTrueGap = "the true gap under the nozzle against `h_d`, on the moving skin";
const char* const kTrueAngle = "nozzle axis against the true skin's normal at the intended point";
const char* const kSolve = "OCP solve times (wall clock)";
const char* const kFeedback =
    "the part of each OCP solve after the measurement (wall clock): rti's feedback phase, all of "
    "the solve in the other modes";
const char* const kStepParts =
    "wall time of a control step by part (solver, controllers, physics, sensor, recorder, after "
    "the loop); `timing_step_us` is their sum";

// a length or distance error, mm: 5 %, with a floor (0.1 um) far below 20 %
// of the smallest such error a baseline holds (PPFC+'s 3 um layer height)
MetricFacts length(const char* name, const char* label, const char* what) {
  return {name, "mm", Better::lower, false, {0.05, 1e-4}, label, what};
}
// an angle error, deg: 5 %, floor 0.001 deg (PPFC+'s smallest is 0.05 deg)
MetricFacts angle(const char* name, const char* label, const char* what) {
  return {name, "deg", Better::lower, false, {0.05, 1e-3}, label, what};
}
// a speed along the path, mm/s: neither way is better
MetricFacts speed(const char* name, const char* label) {
  return {name, "mm/s", Better::neither, false, {0.05, 1e-2}, label, kSpeed};
}
// a ratio of 0 to about 1
MetricFacts ratio(const char* name, Better better, const char* label, const char* what) {
  return {name, "1", better, false, {0.05, 1e-4}, label, what};
}
// a part of the path: 0.005 of it (a 0.5 mm point of a short path), at least
// 0.75 of it printed in every baseline
MetricFacts path_part(const char* name, const char* label, const char* what) {
  return {name, "1", Better::higher, false, {0.0, 5e-3}, label, what};
}
// what must not happen: any change of the count fails
MetricFacts event(const char* name, const char* label, const char* what) {
  return {name, "count", Better::lower, false, {0.0, 0.0}, label, what};
}
// a count that may move a little (a run's length, its iterations)
MetricFacts count(const char* name, Better better, const char* label, const char* what) {
  return {name, "count", better, false, {0.05, 0.0}, label, what};
}
// a wall-clock timing: never compared
MetricFacts clock(const char* name, const char* unit, const char* label, const char* what) {
  return {name, unit, Better::lower, true, {}, label, what};
}

// clang-format off
std::vector<MetricFacts> table() {
  return {
      length("position_rms_mm", "position rms", kRegistered),
      length("position_std_mm", "position std", kRegistered),
      length("position_max_mm", "position max", kRegistered),
      length("position_floor_rms_mm", "position floor rms", kFloor),
      length("position_floor_max_mm", "position floor max", kFloor),
      length("tracking_rms_mm", "tracking rms", kTracking),
      length("tracking_std_mm", "tracking std", kTracking),
      length("tracking_max_mm", "tracking max", kTracking),
      speed("speed_along_path_p5_mm_s", "speed along path p5"),
      speed("speed_along_path_p50_mm_s", "speed along path p50"),
      speed("speed_along_path_p95_mm_s", "speed along path p95"),
      speed("speed_along_path_max_mm_s", "speed along path max"),
      speed("speed_along_path_min_mm_s", "speed along path min"),
      // zero in every baseline: a floor of the path's 0.05 mm, below which
      // a backwards step is the sensor's noise
      {"backtrack_mm", "mm", Better::lower, false, {0.05, 0.05}, "backtrack", "how far the tool's place along the path went back, in all"},
      path_part("path_coverage", "path coverage", "part of the path's length with a printed position within 0.5 mm"),
      angle("angle_rms_deg", "angle rms", kAngle),
      angle("angle_std_deg", "angle std", kAngle),
      angle("angle_max_deg", "angle max", kAngle),
      length("layer_height_rms_error_mm", "layer height rms error", kLayer),
      length("layer_height_max_error_mm", "layer height max error", kLayer),
      ratio("bead_volume_cv", Better::lower, "bead volume cv", "std / mean of the bead's volume per mm over 1 mm bins"),
      length("bead_placement_rms_mm", "bead placement rms", kPlacement),
      length("bead_placement_max_mm", "bead placement max", kPlacement),
      ratio("bead_on_target", Better::higher, "bead on target", "part of the intended bead the deposited bead covers"),
      length("true_gap_rms_error_mm", "true gap rms error", kTrueGap),
      length("true_gap_max_error_mm", "true gap max error", kTrueGap),
      angle("true_angle_rms_deg", "true angle rms", kTrueAngle),
      angle("true_angle_max_deg", "true angle max", kTrueAngle),
      clock("solve_time_mean_ms", "ms", "solve time mean", kSolve),
      clock("solve_time_std_ms", "ms", "solve time std", kSolve),
      clock("solve_time_p99_ms", "ms", "solve time p99", kSolve),
      clock("solve_time_max_ms", "ms", "solve time max", kSolve),
      clock("feedback_time_mean_ms", "ms", "feedback time mean", kFeedback),
      clock("feedback_time_p99_ms", "ms", "feedback time p99", kFeedback),
      clock("feedback_time_max_ms", "ms", "feedback time max", kFeedback),
      event("solver_failures", "solver failures", "control steps whose solve fell back or stopped"),
      clock("solve_overruns", "count", "solve overruns", "solves slower than `controller.time_limit_ms` (wall clock)"),
      count("solves_not_converged", Better::lower, "solves not converged", "solves cut by an iteration or time cap, stalled or failed"),
      event("qp_limit_steps", "QP bound fallbacks", "control steps whose QP hit `controller.realtime_qp_iterations` (rti, deadline) and fell back"),
      count("printed_points", Better::neither, "printed points", "control steps while extruding"),
      count("icp_iterations", Better::neither, "ICP iterations", "iterations of the position metrics' registration"),
      path_part("path_completion", "path completion", "path coverage up to the farthest point reached: a skipped part never counts"),
      {"sim_duration_s", "s", Better::neither, false, {0.05, 0.01}, "sim duration", "simulated time to the loop's end"},  // floor: a control step
      clock("wall_time_s", "s", "wall time", "wall time to the loop's end"),
      {"realtime_factor", "1", Better::higher, true, {}, "real-time factor", "`sim_duration_s` over `wall_time_s`"},
      clock("timing_solver_us", "us", "solver per step", kStepParts),
      clock("timing_controller_us", "us", "controllers per step", kStepParts),
      clock("timing_physics_us", "us", "physics per step", kStepParts),
      clock("timing_sensor_us", "us", "sensor per step", kStepParts),
      clock("timing_record_us", "us", "recorder per step", kStepParts),
      clock("timing_post_us", "us", "after the loop per step", kStepParts),
      clock("timing_step_us", "us", "control step", kStepParts),
      event("joint_limit_violations", "joint limit violations", "joint-samples of the physics steps outside the Panda's joint range"),
      event("velocity_limit_violations", "velocity limit violations", "joint-samples of the physics steps over the Panda's velocity limit"),
      count("acceleration_limit_exceedances", Better::lower, "acceleration limit exceedances", "joint-samples of the control steps over the Panda's acceleration limit"),
      count("command_rate_limited_samples", Better::lower, "rate-limited samples", "joint-samples of the command the interface's rate limiter changed"),
      event("nozzle_contacts", "nozzle contacts", "times the nozzle touched the skin"),
      count("torque_clipping_steps", Better::lower, "torque clips", "joint torques clipped at the Panda's limits"),
      count("sensor_nan_readings", Better::neither, "sensor NaN readings", "rangefinder samples that arrived as NaN flagged valid"),
      count("sensor_invalid_readings", Better::neither, "sensor invalid readings", "rangefinder samples dropped, out of range or without a hit"),
  };
}
// clang-format on

}  // namespace

const std::vector<MetricFacts>& metric_facts() {
  static const std::vector<MetricFacts> facts = table();
  return facts;
}

const MetricFacts* find_metric(const std::string& name) {
  const std::vector<MetricFacts>& facts = metric_facts();
  const auto it = std::find_if(facts.begin(), facts.end(),
                               [&](const MetricFacts& m) { return m.name == name; });
  return it == facts.end() ? nullptr : &*it;
}

const MetricFacts& metric(const std::string& name) {
  const MetricFacts* m = find_metric(name);
  if (!m) throw Error("'" + name + "' is not a metric of the registry (ppfc-sim metrics)");
  return *m;
}

bool depends_on_machine(const std::string& name) {
  const MetricFacts* m = find_metric(name);
  return m && m->machine_dependent;
}

double gate_tolerance(const MetricFacts& metric, double value) {
  return std::max(metric.gate.floor, metric.gate.relative * std::abs(value));
}

const char* better_text(Better better) {
  switch (better) {
    case Better::lower:
      return "lower";
    case Better::higher:
      return "higher";
    case Better::neither:
      break;
  }
  return "neither";
}

std::string metric_title(const MetricFacts& metric) {
  if (metric.unit == "1" || metric.unit == "count") return metric.label;
  return metric.label + " (" + metric.unit + ")";
}

bool is_better(Better better, double a, double b) {
  return better == Better::lower ? a < b : better == Better::higher && a > b;
}

}  // namespace ppfc::app
