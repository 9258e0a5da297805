#pragma once

// Every metric of a run, listed once, as MuJoCo's mjxmacro.h lists the fields
// of mjModel: PPFC_METRICS(X) calls X once per metric with
//
//   X(owner, member, type, unit, better, machine, relative, floor, label, description)
//
//   owner        the struct that holds the member: skin (SkinMetrics, what the
//                skin got, metrics/skin_metrics.hpp) or run (RunMetrics)
//   member       the member, and (stringized) its key in metrics.json, its
//                column in a study's CSV and its name in study files
//   type         double, int or long
//   unit         "mm", "mm^2", "deg", "mm/s", "ms", "us", "s", "1" (a ratio) or "count"
//   better       lower, higher or neither (Better::)
//   machine      true for a wall-clock timing: it varies with the machine and
//                its load, so nothing that compares runs (the gate, merge,
//                scripts/compare_*.py) looks at it
//   relative,    the regression gate's tolerance for a baseline v:
//   floor          max(floor, relative * |v|), floor in the metric's unit
//   label        a table's column ("tracking rms")
//   description  what it measures, shared by a family (rms, std, max)
//
// Everything else is generated from this list: the members of SkinMetrics
// and RunMetrics, MetricId, to_json and metrics_from_json, a study CSV's
// columns and cells and their parser, and the registry (metric_facts(),
// `ppfc-sim metrics`, README's and docs/usage.md's tables). A metric is one
// line here plus the code that computes it.
//
// A name written in code is a member (m.tracking_rms_mm) or a MetricId
// (MetricId::tracking_rms_mm): misspelled, it does not compile ("'struct
// ppfc::app::RunMetrics' has no member named 'tracking_rms'", "'tracking_rms'
// is not a member of 'ppfc::app::MetricId'"). A name read from a file (a
// sweep's or a tune's limits, a tune's objective, a baseline) is looked up
// in the registry when the file is read, and a miss names file, line,
// column and key (scenario/metric_limits.hpp, check/baselines.cpp).
//
// The tolerances, by family:
// - a length or distance error, mm: 5 %, with a floor (0.1 um) far below 20 %
//   of the smallest such error a baseline holds (PPFC+'s 3 um layer height);
// - an angle error, deg: 5 %, floor 0.001 deg (PPFC+'s smallest is 0.05 deg);
// - a speed along the path, mm/s: 5 %, floor 0.01 mm/s;
// - a ratio of 0 to about 1: 5 %, floor 1e-4;
// - a part of the path: 0.005 of it (a 0.5 mm point of a short path), at
//   least 0.75 of it printed in every baseline;
// - what must not happen (an event): any change of the count fails;
// - a count that may move a little (a run's length, its iterations): 5 %;
// - backtrack_mm is zero in every baseline: a floor of the path's 0.05 mm,
//   below which a backwards step is the sensor's noise;
// - sim_duration_s: a floor of a control step.

namespace ppfc::app::metric_text {

// what a family of metrics measures (its rms, std and max alike)
inline constexpr const char* kRegistered =
    "Table II's measure: printed tool positions registered (ICP) onto `P_d - h_d N_d`";
inline constexpr const char* kFloor =
    "the same for a perfect controller's tool path: the calibration error's floor";
inline constexpr const char* kDeposited =
    "the bead's volume in the deposited surface, its height field's integral (layers; 0 "
    "without)";
inline constexpr const char* kFill =
    "the final top (skin plus bead) against the intact skin over the wound, along its normal "
    "(deposit/fill_error.hpp; layers over a wound, 0 without)";
inline constexpr const char* kFillFloor =
    "fill_rms_error_mm and fill_within_fraction for a perfect controller's bead (the achievable "
    "tool path, the same deposit model): the plan's floor (run/fill_floor.hpp; layers over a "
    "wound, 0 without)";
inline constexpr const char* kRegionCover =
    "the deposited bead against the print region, on the true skin (metrics/print_region.hpp)";
inline constexpr const char* kRegionFloor =
    "the same for a perfect controller's bead (the achievable tool path): the calibration "
    "error's floor";
inline constexpr const char* kWoundCover =
    "the deposited bead against the true wound (the same search on the exact skin), on the "
    "true skin: what the patient got, the scan's and the calibration's errors included";
inline constexpr const char* kSpacing = "neighbouring infill lines' spacing along the true skin";
inline constexpr const char* kRegion = "the print region on the skin the planner saw";
inline constexpr const char* kTracking =
    "printed tool positions against the achievable path, no registration";
inline constexpr const char* kSpeed =
    "tool displacement along the achievable path per control period";
inline constexpr const char* kAngle = "tool axis against the interpolated desired normal (7)";
inline constexpr const char* kLayer = "true gap minus `h_d`, in the robot's view";
inline constexpr const char* kPlacement =
    "deposit points against the intended path, along the skin";
inline constexpr const char* kTrueGap =
    "the true gap under the nozzle against `h_d`, on the moving skin";
inline constexpr const char* kTrueAngle =
    "nozzle axis against the true skin's normal at the intended point";
inline constexpr const char* kSolve = "OCP solve times (wall clock)";
inline constexpr const char* kFeedback =
    "the part of each OCP solve after the measurement (wall clock): rti's feedback phase, all of "
    "the solve in the other modes";
inline constexpr const char* kStepParts =
    "wall time of a control step by part (solver, controllers, physics, sensor, recorder, after "
    "the loop); `timing_step_us` is their sum";

}  // namespace ppfc::app::metric_text

// clang-format off
#define PPFC_METRICS(X) \
  /* owner, member,                    type,  unit,  better, machine, relative, floor, label, description */ \
  X(run,  position_rms_mm,                double, "mm",    lower,   false, 0.05, 1e-4, "position rms",            metric_text::kRegistered) \
  X(run,  position_std_mm,                double, "mm",    lower,   false, 0.05, 1e-4, "position std",            metric_text::kRegistered) \
  X(run,  position_max_mm,                double, "mm",    lower,   false, 0.05, 1e-4, "position max",            metric_text::kRegistered) \
  X(run,  position_floor_rms_mm,          double, "mm",    lower,   false, 0.05, 1e-4, "position floor rms",      metric_text::kFloor) \
  X(run,  position_floor_max_mm,          double, "mm",    lower,   false, 0.05, 1e-4, "position floor max",      metric_text::kFloor) \
  X(run,  tracking_rms_mm,                double, "mm",    lower,   false, 0.05, 1e-4, "tracking rms",            metric_text::kTracking) \
  X(run,  tracking_std_mm,                double, "mm",    lower,   false, 0.05, 1e-4, "tracking std",            metric_text::kTracking) \
  X(run,  tracking_max_mm,                double, "mm",    lower,   false, 0.05, 1e-4, "tracking max",            metric_text::kTracking) \
  X(run,  speed_along_path_p5_mm_s,       double, "mm/s",  neither, false, 0.05, 1e-2, "speed along path p5",     metric_text::kSpeed) \
  X(run,  speed_along_path_p50_mm_s,      double, "mm/s",  neither, false, 0.05, 1e-2, "speed along path p50",    metric_text::kSpeed) \
  X(run,  speed_along_path_p95_mm_s,      double, "mm/s",  neither, false, 0.05, 1e-2, "speed along path p95",    metric_text::kSpeed) \
  X(run,  speed_along_path_max_mm_s,      double, "mm/s",  neither, false, 0.05, 1e-2, "speed along path max",    metric_text::kSpeed) \
  X(run,  speed_along_path_min_mm_s,      double, "mm/s",  neither, false, 0.05, 1e-2, "speed along path min",    metric_text::kSpeed) \
  X(run,  backtrack_mm,                   double, "mm",    lower,   false, 0.05, 0.05, "backtrack",               "how far the tool's place along the path went back, in all") \
  X(run,  path_coverage,                  double, "1",     higher,  false, 0.0,  5e-3, "path coverage",           "part of the path's length with a printed position within 0.5 mm") \
  X(run,  angle_rms_deg,                  double, "deg",   lower,   false, 0.05, 1e-3, "angle rms",               metric_text::kAngle) \
  X(run,  angle_std_deg,                  double, "deg",   lower,   false, 0.05, 1e-3, "angle std",               metric_text::kAngle) \
  X(run,  angle_max_deg,                  double, "deg",   lower,   false, 0.05, 1e-3, "angle max",               metric_text::kAngle) \
  X(run,  layer_height_rms_error_mm,      double, "mm",    lower,   false, 0.05, 1e-4, "layer height rms error",  metric_text::kLayer) \
  X(run,  layer_height_p95_error_mm,      double, "mm",    lower,   false, 0.05, 1e-4, "layer height p95 error",  metric_text::kLayer) \
  X(run,  layer_height_max_error_mm,      double, "mm",    lower,   false, 0.05, 1e-4, "layer height max error",  metric_text::kLayer) \
  X(run,  bead_volume_cv,                 double, "1",     lower,   false, 0.05, 1e-4, "bead volume cv",          "std / mean of the bead's volume per mm over 1 mm bins") \
  X(skin, bead_placement_rms_mm,          double, "mm",    lower,   false, 0.05, 1e-4, "bead placement rms",      metric_text::kPlacement) \
  X(skin, bead_placement_max_mm,          double, "mm",    lower,   false, 0.05, 1e-4, "bead placement max",      metric_text::kPlacement) \
  X(skin, bead_on_target,                 double, "1",     higher,  false, 0.05, 1e-4, "bead on target",          "part of the intended bead the deposited bead covers") \
  X(skin, true_gap_rms_error_mm,          double, "mm",    lower,   false, 0.05, 1e-4, "true gap rms error",      metric_text::kTrueGap) \
  X(skin, true_gap_max_error_mm,          double, "mm",    lower,   false, 0.05, 1e-4, "true gap max error",      metric_text::kTrueGap) \
  X(skin, true_angle_rms_deg,             double, "deg",   lower,   false, 0.05, 1e-3, "true angle rms",          metric_text::kTrueAngle) \
  X(skin, true_angle_max_deg,             double, "deg",   lower,   false, 0.05, 1e-3, "true angle max",          metric_text::kTrueAngle) \
  X(run,  solve_time_mean_ms,             double, "ms",    lower,   true,  0.0,  0.0,  "solve time mean",         metric_text::kSolve) \
  X(run,  solve_time_std_ms,              double, "ms",    lower,   true,  0.0,  0.0,  "solve time std",          metric_text::kSolve) \
  X(run,  solve_time_p99_ms,              double, "ms",    lower,   true,  0.0,  0.0,  "solve time p99",          metric_text::kSolve) \
  X(run,  solve_time_max_ms,              double, "ms",    lower,   true,  0.0,  0.0,  "solve time max",          metric_text::kSolve) \
  X(run,  feedback_time_mean_ms,          double, "ms",    lower,   true,  0.0,  0.0,  "feedback time mean",      metric_text::kFeedback) \
  X(run,  feedback_time_p99_ms,           double, "ms",    lower,   true,  0.0,  0.0,  "feedback time p99",       metric_text::kFeedback) \
  X(run,  feedback_time_max_ms,           double, "ms",    lower,   true,  0.0,  0.0,  "feedback time max",       metric_text::kFeedback) \
  X(run,  solver_failures,                int,    "count", lower,   false, 0.0,  0.0,  "solver failures",         "control steps whose solve fell back or stopped") \
  X(run,  solve_overruns,                 int,    "count", lower,   true,  0.0,  0.0,  "solve overruns",          "solves slower than `controller.time_limit_ms` (wall clock)") \
  X(run,  solves_not_converged,           int,    "count", lower,   false, 0.05, 0.0,  "solves not converged",    "solves cut by an iteration or time cap, stalled or failed") \
  X(run,  qp_limit_steps,                 int,    "count", lower,   false, 0.0,  0.0,  "QP bound fallbacks",      "control steps whose QP hit `controller.realtime_qp_iterations` (rti, deadline) and fell back") \
  X(run,  printed_points,                 int,    "count", neither, false, 0.05, 0.0,  "printed points",          "control steps while extruding") \
  X(run,  icp_iterations,                 int,    "count", neither, false, 0.05, 0.0,  "ICP iterations",          "iterations of the position metrics' registration") \
  X(run,  path_completion,                double, "1",     higher,  false, 0.0,  5e-3, "path completion",         "path coverage up to the farthest point reached: a skipped part never counts") \
  X(run,  sim_duration_s,                 double, "s",     neither, false, 0.05, 0.01, "sim duration",            "simulated time to the loop's end") \
  X(run,  wall_time_s,                    double, "s",     lower,   true,  0.0,  0.0,  "wall time",               "wall time to the loop's end") \
  X(run,  realtime_factor,                double, "1",     higher,  true,  0.0,  0.0,  "real-time factor",        "`sim_duration_s` over `wall_time_s`") \
  X(run,  timing_solver_us,               double, "us",    lower,   true,  0.0,  0.0,  "solver per step",         metric_text::kStepParts) \
  X(run,  timing_controller_us,           double, "us",    lower,   true,  0.0,  0.0,  "controllers per step",    metric_text::kStepParts) \
  X(run,  timing_physics_us,              double, "us",    lower,   true,  0.0,  0.0,  "physics per step",        metric_text::kStepParts) \
  X(run,  timing_sensor_us,               double, "us",    lower,   true,  0.0,  0.0,  "sensor per step",         metric_text::kStepParts) \
  X(run,  timing_record_us,               double, "us",    lower,   true,  0.0,  0.0,  "recorder per step",       metric_text::kStepParts) \
  X(run,  timing_post_us,                 double, "us",    lower,   true,  0.0,  0.0,  "after the loop per step", metric_text::kStepParts) \
  X(run,  timing_step_us,                 double, "us",    lower,   true,  0.0,  0.0,  "control step",            metric_text::kStepParts) \
  X(run,  joint_limit_violations,         int,    "count", lower,   false, 0.0,  0.0,  "joint limit violations",  "joint-samples of the physics steps outside the Panda's joint range") \
  X(run,  velocity_limit_violations,      int,    "count", lower,   false, 0.0,  0.0,  "velocity limit violations", "joint-samples of the physics steps over the Panda's velocity limit") \
  X(run,  acceleration_limit_exceedances, int,    "count", lower,   false, 0.05, 0.0,  "acceleration limit exceedances", "joint-samples of the control steps over the Panda's acceleration limit") \
  X(run,  command_rate_limited_samples,   long,   "count", lower,   false, 0.05, 0.0,  "rate-limited samples",    "joint-samples of the command the interface's rate limiter changed") \
  X(run,  nozzle_contacts,                int,    "count", lower,   false, 0.0,  0.0,  "nozzle contacts",         "times the nozzle touched the skin") \
  X(run,  torque_clipping_steps,          int,    "count", lower,   false, 0.05, 0.0,  "torque clips",            "joint torques clipped at the Panda's limits") \
  X(run,  sensor_nan_readings,            int,    "count", neither, false, 0.05, 0.0,  "sensor NaN readings",     "rangefinder samples that arrived as NaN flagged valid") \
  X(run,  sensor_invalid_readings,        int,    "count", neither, false, 0.05, 0.0,  "sensor invalid readings", "rangefinder samples dropped, out of range or without a hit") \
  X(run,  region_coverage,                double, "1",     higher,  false, 0.0,  2e-3, "region coverage",         metric_text::kRegionCover) \
  X(run,  overfill_fraction,              double, "1",     lower,   false, 0.0,  2e-3, "overfill",                metric_text::kRegionCover) \
  X(run,  region_coverage_floor,          double, "1",     higher,  false, 0.0,  2e-3, "region coverage floor",   metric_text::kRegionFloor) \
  X(run,  overfill_floor,                 double, "1",     lower,   false, 0.0,  2e-3, "overfill floor",          metric_text::kRegionFloor) \
  X(run,  wound_coverage,                 double, "1",     higher,  false, 0.0,  2e-3, "wound coverage",          metric_text::kWoundCover) \
  X(run,  wound_overfill_fraction,        double, "1",     lower,   false, 0.0,  2e-3, "wound overfill",          metric_text::kWoundCover) \
  X(run,  line_spacing_rms_error_mm,      double, "mm",    lower,   false, 0.05, 1e-3, "line spacing rms error",  metric_text::kSpacing) \
  X(run,  line_spacing_mean_mm,           double, "mm",    neither, false, 0.01, 1e-3, "line spacing mean",       metric_text::kSpacing) \
  X(run,  region_area_mm2,                double, "mm^2",  neither, false, 0.01, 0.1,  "region area",             metric_text::kRegion) \
  X(run,  region_perimeter_mm,            double, "mm",    neither, false, 0.01, 0.1,  "region perimeter",        metric_text::kRegion) \
  X(run,  region_edge_rms_mm,             double, "mm",    lower,   false, 0.05, 1e-3, "region edge rms",         "the found region's edge against the edge the same search finds on the exact skin") \
  X(run,  pieces,                         int,    "count", neither, false, 0.0,  0.0,  "pieces",                  "extruding pieces of the print, travel between them") \
  X(run,  travel_mm,                      double, "mm",    lower,   false, 0.05, 0.1,  "travel",                  "the nozzle's path between pieces, the extruder off") \
  X(run,  print_time_s,                   double, "s",     lower,   false, 0.05, 0.01, "print time",              "from the first extruding step to the last, travel included") \
  X(run,  layers_printed,                 int,    "count", neither, false, 0.0,  0.0,  "layers",                  "layers printed (layers.*; 1 without layers)") \
  X(run,  deposited_volume_mm3,           double, "mm^3",  neither, false, 0.01, 1e-3, "deposited volume",        metric_text::kDeposited) \
  X(run,  extruded_volume_mm3,            double, "mm^3",  neither, false, 0.01, 1e-3, "extruded volume",         "the volume the head delivered while printing, in layers (0 without)") \
  X(run,  spilled_volume_mm3,             double, "mm^3",  lower,   false, 0.05, 1e-3, "spilled volume",          "delivered volume that found no room in the deposited surface (layers)") \
  X(run,  fill_rms_error_mm,              double, "mm",    lower,   false, 0.05, 1e-4, "fill rms error",          metric_text::kFill) \
  X(run,  fill_max_error_mm,              double, "mm",    lower,   false, 0.05, 1e-4, "fill max error",          metric_text::kFill) \
  X(run,  fill_under_fraction,            double, "1",     lower,   false, 0.05, 1e-4, "fill under",              "the wound's area more than 0.1 mm below the intact skin at the end (layers over a wound)") \
  X(run,  fill_over_fraction,             double, "1",     lower,   false, 0.05, 1e-4, "fill over",               "the wound's area more than 0.1 mm above the intact skin at the end (layers over a wound)") \
  X(run,  fill_within_fraction,           double, "1",     higher,  false, 0.05, 1e-4, "fill within",             "the wound's area within 0.15 mm of the intact skin at the end (layers over a wound)") \
  X(run,  fill_volume_ratio,              double, "1",     neither, false, 0.05, 1e-4, "fill volume ratio",       "the bead's volume in the wound over the wound's volume (layers over a wound; 0 without)") \
  X(run,  fill_rms_floor_mm,              double, "mm",    lower,   false, 0.05, 1e-4, "fill rms floor",          metric_text::kFillFloor) \
  X(run,  fill_within_floor,              double, "1",     higher,  false, 0.05, 1e-4, "fill within floor",       metric_text::kFillFloor)
// clang-format on

// The members of one owner: inside `struct SkinMetrics`,
// PPFC_METRIC_MEMBERS(skin) declares `double bead_placement_rms_mm = 0;` and
// the others of owner skin.
#define PPFC_METRIC_OWNED_skin_skin(...) __VA_ARGS__
#define PPFC_METRIC_OWNED_skin_run(...)
#define PPFC_METRIC_OWNED_run_skin(...)
#define PPFC_METRIC_OWNED_run_run(...) __VA_ARGS__
#define PPFC_METRIC_MEMBER_skin(owner, member, type, ...) \
  PPFC_METRIC_OWNED_##owner##_skin(type member = 0;)
#define PPFC_METRIC_MEMBER_run(owner, member, type, ...) \
  PPFC_METRIC_OWNED_##owner##_run(type member = 0;)
#define PPFC_METRIC_MEMBERS(owner) PPFC_METRICS(PPFC_METRIC_MEMBER_##owner)

namespace ppfc::app {

// one value per metric, in the list's order: MetricId::tracking_rms_mm. A
// name written in code is checked by the compiler; one read from a file is
// looked up in the registry (metrics/metric_facts.hpp) when the file is read.
enum class MetricId {
#define PPFC_METRIC_ID(owner, member, ...) member,
  PPFC_METRICS(PPFC_METRIC_ID)
#undef PPFC_METRIC_ID
};

}  // namespace ppfc::app
