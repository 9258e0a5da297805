#include "run/runner.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/progress.hpp"
#include "common/random.hpp"
#include "deposit/skin_and_bead.hpp"
#include "metrics/bead.hpp"
#include "run/approach_phase.hpp"
#include "run/bead_feed.hpp"
#include "run/layer_outputs.hpp"
#include "run/outputs.hpp"
#include "run/print_sequence.hpp"
#include "run/rangefinder.hpp"
#include "run/region_outputs.hpp"
#include "run/robot.hpp"
#include "run/truth.hpp"
#include "scenario/scenario_loader.hpp"
#include "scenario/units.hpp"

namespace ppfc::app {

namespace {

// the run's parts, each counting what it sees: built before the loop, read after it
struct RunParts {
  explicit RunParts(const World& w, const RunOptions& options)
      : robot(w),
        approach(w),
        print(w, options.on_print_step),
        sensor(w.config.rangefinder, derive_seed(w.scenario.seed, 2)),
        folder(options.out_dir.empty()
                   ? nullptr
                   : std::make_unique<RunFolderWriter>(options.out_dir, robot.plant().dof())),
        recorder(folder.get(), robot.plant().acceleration_limits(), w.config.control_period),
        bead(w.config.layers.on() ? std::make_unique<BeadFeed>(w) : nullptr) {
    if (bead) robot.see_bead(&bead->surface());
  }
  SimulatedRobot robot;
  ApproachPhase approach;
  PrintSequence print;
  RangefinderModel sensor;
  std::unique_ptr<RunFolderWriter> folder;  // null: no files
  StepRecorder recorder;
  std::unique_ptr<BeadFeed> bead;  // layers: the bead as part of the world; null without
};

// what the run's parts counted, once the loop is over
void add_counts(const RunParts& parts, RunMetrics& m) {
  const RobotCounts robot = parts.robot.counts();
  m.joint_limit_violations = robot.joint_limit_violations;
  m.velocity_limit_violations = robot.velocity_limit_violations;
  m.nozzle_contacts = robot.nozzle_contacts;
  m.torque_clipping_steps = static_cast<int>(robot.torque_clipping_steps);
  m.command_rate_limited_samples = robot.command_rate_limited_samples;
  m.acceleration_limit_exceedances = parts.recorder.acceleration_exceedances();
  m.solves_not_converged = parts.print.solves_not_converged();
  m.sensor_invalid_readings = parts.sensor.invalid_samples();
  m.sensor_nan_readings = parts.sensor.nan_samples();
  m.layers_printed = 1;
  if (const BeadFeed* bead = parts.bead.get()) {
    m.layers_printed = bead->layer() + 1;
    m.deposited_volume_mm3 = bead->surface().integrated_volume() * 1e9;
    m.extruded_volume_mm3 = bead->delivered() * 1e9;
    m.spilled_volume_mm3 =
        (bead->surface().spilled_volume() + bead->surface().pending_volume()) * 1e9;
  }
}

// the printing rows' tool positions in the achievable path's frame
// (tracked_point), the path carried with the skin only where a row needs it
std::vector<Eigen::Vector3d> tracked_points(const World& w, const std::vector<TraceRow>& trace) {
  std::unique_ptr<MovingAchievablePath> moving;
  std::vector<Eigen::Vector3d> out;
  for (const TraceRow& r : trace) {
    if (!r.extruding) continue;
    if ((r.skin_offset + r.belief).isZero(0.0)) {
      out.push_back(r.p);
      continue;
    }
    if (!moving) {
      moving = std::make_unique<MovingAchievablePath>(
          w.path, w.achievable_tool_path, w.skin_seen_by_robot(), w.config.layer_height.target);
    }
    out.push_back(tracked_point(*moving, r));
  }
  return out;
}

// what the trace determines (metrics.hpp), with each printing row's samples
void trace_metrics(const World& w, const std::vector<TraceRow>& trace, RunMetrics& m,
                   std::vector<PrintedSample>& printed) {
  const std::vector<Eigen::Vector3d> tracked = tracked_points(w, trace);
  const std::vector<char> links = link_segments(w);  // a print in pieces: never printed
  compute_error_metrics(trace, w.path, w.config.layer_height.target, m, &w.achievable_tool_path,
                        &tracked, &printed, links.empty() ? nullptr : &links);
  m.solve_overruns = solve_overruns(trace, w.config.solve_time_limit);
}

// the bead's volumes, then what the skin got (metrics/skin_metrics.hpp),
// each deposit point's samples kept with it, and the region (run/region_outputs.hpp)
void bead_metrics(const World& w, StepRecorder& recorder, RunMetrics& m) {
  const RunConfig& c = w.config;
  const BeadVolume bead = bead_volume(recorder.trace(), c.extruder);
  m.bead_volume_cv = bead.cv;
  recorder.set_volumes(bead.per_row);
  std::vector<SkinSample> samples;
  const std::vector<BeadSample> beads =
      bead_samples(recorder.deposit(), recorder.trace(), c.bead_width);
  static_cast<SkinMetrics&>(m) =
      skin_metrics(beads, w.intended, c.layer_height.target, c.bead_width, &samples);
  region_metrics(w, recorder.trace(), beads, m);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    recorder.deposit()[i].placement_mm = samples[i].placement_mm;
    recorder.deposit()[i].true_angle_deg = samples[i].true_angle_deg;
  }
}

// When the rangefinder samples: at the control instants, where its period
// is a whole number of control periods (every sample then falls on one);
// else after each physics step, each sample on the physics step nearest its
// time on the sensor's clock
struct RangefinderTiming {
  bool every_step = false;
  double tolerance = RangefinderModel::kDueTolerance;  // s
};

RangefinderTiming rangefinder_timing(const RunConfig& c, double physics_step) {
  const double periods = 1.0 / c.rangefinder.rate / c.control_period;
  if (std::abs(periods - std::round(periods)) < 1e-9 && std::round(periods) >= 1) return {};
  return {true, 0.5 * physics_step};
}

// wall time by part of a control step (RunMetrics::timing_*_us)
class StepClock {
 public:
  using Clock = std::chrono::steady_clock;
  // the time since the last lap, added to `part`
  void lap(double& part) {
    const Clock::time_point now = Clock::now();
    part += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  void restart() { last_ = Clock::now(); }
  double sensor = 0, controller = 0, record = 0, physics = 0, post = 0;

 private:
  Clock::time_point last_ = Clock::now();
};

// seconds of each part over the run as microseconds per control step; the
// solver's share comes out of the controllers' from the trace's solve times
void set_timing(const StepClock& c, const StepRecorder& recorder, RunMetrics& m) {
  const double steps = static_cast<double>(std::max<std::size_t>(recorder.trace().size(), 1));
  double solve_s = 0;
  for (const TraceRow& r : recorder.trace()) solve_s += from_us(r.solve_us);
  const double per_step = 1e6 / steps;
  m.timing_solver_us = solve_s * per_step;
  m.timing_controller_us = std::max(0.0, c.controller - solve_s) * per_step;
  m.timing_sensor_us = c.sensor * per_step;
  m.timing_record_us = c.record * per_step;
  m.timing_physics_us = c.physics * per_step;
  m.timing_post_us = c.post * per_step;
  m.timing_step_us = m.timing_solver_us + m.timing_controller_us + m.timing_sensor_us +
                     m.timing_record_us + m.timing_physics_us + m.timing_post_us;
}

// What the head makes of the rangefinder: its samples due by now, each on
// the skin as it is when taken; none where a sensor beside the nozzle has
// its site inside the skin (a mount at the tip's height over a skin that
// rises towards it: its window is under the skin, and a ray from inside
// would read the skin's far side); each corrected by the head at the pose
// the robot reads then (rangefinder.compensate)
struct HeadRangefinder {
  SimulatedRobot& robot;
  const RangefinderTiming timing;
  RangefinderModel& sensor;
  const Eigen::Vector3d site;  // the sensor's place, tool frame (m)
  std::shared_ptr<PlannedSurfaceCompensation> compensation;
  SkinSide side;  // of the sensor's site, on the true skin

  void operator()() {
    const double now = robot.plant().time();
    if (!sensor.sample_due(now, timing.tolerance)) {
      sensor.observe(now, -1.0, timing.tolerance);
      return;
    }
    double range = robot.range();
    if (!site.isZero(0.0) && side.inside(robot.plant().tool_pose() * site - robot.skin_offset())) {
      range = -1.0;
    }
    const double correction = compensation ? compensation->correction(robot.measured_q()) : 0.0;
    sensor.observe(now, range, timing.tolerance, correction);
  }
};

HeadRangefinder head_rangefinder(const World& w, SimulatedRobot& robot,
                                 const RangefinderTiming& timing, RangefinderModel& sensor) {
  const RangefinderConfig& r = w.config.rangefinder;
  std::shared_ptr<PlannedSurfaceCompensation> compensation;
  if (r.compensate == MountCompensation::planned_surface) {
    compensation = std::make_shared<PlannedSurfaceCompensation>(r, w.model, *w.planned_skin);
  }
  return {robot, timing, sensor, r.offset, std::move(compensation), SkinSide(*w.truth)};
}

// at a control instant: the true nozzle on the skin as it is now, where the
// robot believes the skin is, and the gap the controller's kinematics give;
// in layers both gaps to skin plus the layers laid before (bead, else null)
Sight look_at_skin(const World& w, SimulatedRobot& robot, const Kinematics& kin,
                   const DepositedSurface* bead) {
  Sight sight;
  sight.skin_offset = robot.skin_offset();
  const Eigen::Isometry3d nozzle_pose = robot.plant().tool_pose();
  sight.nozzle_position = nozzle_pose.translation();
  sight.nozzle = nozzle_truth(*w.truth, nozzle_pose, sight.skin_offset);
  // a robot that is not its own model sees the skin moved by its own error
  // at the nozzle (beyond the one the registration absorbed, robot_view)
  if (!robot.exact()) sight.belief = kin.p - w.robot_view * sight.nozzle_position;
  const Eigen::Vector3d seen_tip = kin.p - sight.skin_offset - sight.belief;
  if (bead && !bead->empty(Top::layer_below)) {
    sight.nozzle.gap =
        skin_and_bead_gap(*w.truth, *bead, Top::layer_below, sight.nozzle.tip, sight.nozzle.axis);
    sight.gap = skin_and_bead_gap(w.skin_seen_by_robot(), *bead, Top::layer_below, seen_tip, kin.n);
    return sight;
  }
  sight.gap = signed_gap(w.skin_seen_by_robot(), seen_tip, kin.n);
  return sight;
}

// in layers: the row's bead laid, and a new layer begun where the print has
// moved on to one (its travel to it included)
void feed_bead(RunParts& parts, const NozzleTruth& nozzle) {
  if (!parts.bead) return;
  parts.bead->step(parts.recorder.trace().back(), nozzle);
}

void next_layer(RunParts& parts) {
  if (parts.bead && parts.print.layer() != parts.bead->layer()) {
    parts.bead->begin_layer(parts.print.layer());
  }
}

// a path whose end was reached is completed only when it was printed
Outcome print_outcome(const PrintLimits& limits, const RunMetrics& m) {
  const bool printed = m.path_coverage >= limits.min_path_coverage;
  return m.outcome == Outcome::completed && !printed ? Outcome::not_printed : m.outcome;
}

// the approach ends when the gap has settled (printing turns true); the
// print ends the run. The run's outcome when it ends here
std::optional<Outcome> next_phase(RunParts& parts, const SensorReading& reading, double t,
                                  const Sight& sight, const Eigen::Vector3d& tool, bool& printing) {
  if (printing) return parts.print.outcome(tool, sight.nozzle.gap, t);
  printing = parts.approach.settled(reading);
  if (!printing && parts.approach.timed_out(t)) return Outcome::approach_failed;
  return std::nullopt;
}

// After the loop: the metrics, assembled once from the trace, the bead and
// what the parts counted; then the run's files, metrics.json last, with the
// timing of all but that last write
RunResult finish_run(const World& w, RunParts& parts, Outcome outcome,
                     std::chrono::steady_clock::time_point wall_start, const RunOptions& options,
                     StepClock& clock) {
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  clock.restart();
  RunResult result;
  RunMetrics& m = result.metrics;
  m.seed = w.scenario.seed;
  m.scenario = w.scenario.name;
  m.scenario_hash = scenario_hash(w.scenario);
  m.outcome = outcome;
  std::vector<PrintedSample> printed;
  trace_metrics(w, parts.recorder.trace(), m, printed);
  bead_metrics(w, parts.recorder, m);
  add_counts(parts, m);
  LayerOutputs layers;
  if (parts.bead) layers = layer_outputs(w, *parts.bead, parts.recorder.trace(), m);
  m.outcome = print_outcome(w.config.print, m);
  m.sim_duration_s = parts.robot.plant().time();
  m.wall_time_s = wall_s;
  m.realtime_factor = m.sim_duration_s / std::max(m.wall_time_s, 1e-9);
  if (parts.folder) {
    parts.folder->write_files(run_setup(w), parts.recorder.deposit(), printed, m.registration,
                              w.scenario);
  }
  if (parts.folder && parts.bead) parts.folder->write_layers(layers.rows);
  if (parts.folder && layers.fill) parts.folder->write_fill(*layers.fill);
  clock.lap(clock.post);
  set_timing(clock, parts.recorder, m);
  if (parts.folder) parts.folder->write_metrics(m);
  if (options.keep_trace) result.trace = parts.recorder.trace();
  result.deposit = parts.recorder.deposit();
  return result;
}

}  // namespace

int exit_code(const RunMetrics& m) { return m.outcome == Outcome::completed ? 0 : 1; }

RunResult run_world(const World& w, const RunOptions& options) { return run_world(w, options, {}); }

RunResult run_world(const World& w, const RunOptions& options, const RecordObserver& observer) {
  const Scenario& s = w.scenario;
  const auto wall_start = std::chrono::steady_clock::now();
  RunParts parts(w, options);
  SimulatedRobot& robot = parts.robot;
  Plant& plant = robot.plant();
  StepRecorder& recorder = parts.recorder;
  const int substeps = static_cast<int>(std::lround(w.config.control_period / plant.timestep()));
  Outcome outcome = Outcome::time_limit;
  Progress progress("ppfc-sim " + s.name, 1.0, options.quiet);
  Kinematics kin(plant.dof());
  bool printing = false;
  StepClock clock;
  const RangefinderTiming timing = rangefinder_timing(w.config, plant.timestep());
  const std::function<void()> sense = head_rangefinder(w, robot, timing, parts.sensor);
  const std::function<void()> between = timing.every_step ? sense : std::function<void()>([] {});

  while (plant.time() <= w.config.time_limit) {
    if (!plant.healthy()) {
      outcome = Outcome::diverged;
      break;
    }
    // the sensor at the control instant, then the phase's controller
    const double t = plant.time();
    const Eigen::VectorXd q = robot.measured_q(), qd = robot.measured_qd();
    forward_kinematics(w.model, q, kin);
    sense();
    const SensorReading& reading = parts.sensor.reading();
    const Sight sight = look_at_skin(w, robot, kin, parts.bead ? &parts.bead->surface() : nullptr);
    clock.lap(clock.sensor);
    TraceRow row = recorder.start_row(t, q, qd, kin, reading, sight);
    clock.lap(clock.record);
    const Eigen::VectorXd& command = printing ? parts.print.step(q, qd, reading, row)
                                              : parts.approach.step(q, kin.p, reading, row);
    clock.lap(clock.controller);
    const double gap = row.h_true;
    recorder.record(std::move(row), reading, sight.nozzle);
    feed_bead(parts, sight.nozzle);
    if (observer) observer(recorder.trace(), recorder.deposit());
    if (const std::optional<Outcome> end = next_phase(parts, reading, t, sight, kin.p, printing)) {
      outcome = *end;
      break;
    }
    next_layer(parts);
    progress.update(printing ? parts.print.progress() : 0.0);
    clock.lap(clock.record);
    robot.command(command);
    robot.advance(substeps, gap, between);
    clock.lap(clock.physics);
  }
  progress.finish();
  recorder.finish();
  if (parts.bead) parts.bead->finish();
  clock.lap(clock.record);
  return finish_run(w, parts, outcome, wall_start, options, clock);
}

}  // namespace ppfc::app
