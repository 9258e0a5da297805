#include "run/runner.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/progress.hpp"
#include "common/random.hpp"
#include "metrics/bead.hpp"
#include "run/approach_phase.hpp"
#include "run/outputs.hpp"
#include "run/rangefinder.hpp"
#include "run/robot.hpp"
#include "run/truth.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

namespace {

RunMetrics started_metrics(const Scenario& s) {
  RunMetrics m;
  m.seed = s.seed;
  m.scenario = s.name;
  m.scenario_hash = scenario_hash(s);
  m.outcome = Outcome::time_limit;
  return m;
}

// with a moving skin: each printing row's tool taken back to the skin's rest
// place, so that the achievable path at rest measures it as the path where
// the skin was at that instant
// or, for a robot that is not its own model, where its own kinematics saw the
// skin: moved by how far its forward kinematics put the nozzle from the
// plant's (belief, one per trace row); empty when neither applies
std::vector<Eigen::Vector3d> printed_at_rest(const World& w, const std::vector<TraceRow>& trace,
                                             const std::vector<Eigen::Vector3d>& belief) {
  std::vector<Eigen::Vector3d> out;
  if (!w.skin_motion.moving() && belief.empty()) return out;
  const MovingAchievablePath moving(w.path, w.achievable_tool_path, w.skin_seen_by_robot(),
                                    w.scenario.layer_height.target_mm * 1e-3);
  for (std::size_t i = 0; i < trace.size(); ++i) {
    if (!trace[i].extruding) continue;
    Eigen::Vector3d seen = w.skin_motion.displacement(trace[i].t);
    if (i < belief.size()) seen += belief[i];
    out.push_back(moving.to_rest(trace[i].p, seen));
  }
  return out;
}

// what the trace determines, and what the robot and the sensor counted
void finish_metrics(const World& w, const SimulatedRobot& robot, const RangefinderModel& sensor,
                    const StepRecorder& recorder, double wall_s, RunMetrics& m) {
  const Scenario& s = w.scenario;
  const double target = s.layer_height.target_mm * 1e-3;
  const std::vector<Eigen::Vector3d> at_rest =
      printed_at_rest(w, recorder.trace(), recorder.belief_offsets());
  compute_error_metrics(recorder.trace(), w.path, target, m, &w.achievable_tool_path,
                        at_rest.empty() ? nullptr : &at_rest);
  m.sim_duration_s = robot.plant().time();
  m.wall_time_s = wall_s;
  m.realtime_factor = m.sim_duration_s / std::max(m.wall_time_s, 1e-9);
  m.torque_clipping_steps = static_cast<int>(robot.torque_clips());
  m.command_rate_limited_samples = robot.rate_limited_samples();
  m.sensor_invalid_readings = sensor.invalid_samples();
  m.sensor_nan_readings = sensor.nan_samples();
  for (const TraceRow& r : recorder.trace()) {
    m.solve_overruns += r.solve_us > s.controller.time_limit_ms * 1e3;
  }
}

// the print head of extruder.* in the bead model's terms (SI)
ExtruderSettings extruder_settings(const Scenario& s) {
  ExtruderSettings e;
  e.mode = s.extruder.mode == ExtruderMode::speed_proportional ? FlowMode::speed_proportional
                                                               : FlowMode::constant_flow;
  e.area = s.extruder.bead_width_mm * 1e-3 * s.layer_height.target_mm * 1e-3;
  e.path_speed = s.path.speed_mm_s * 1e-3;
  e.response = s.extruder.response_ms * 1e-3;
  return e;
}

// Where the bead landed and how wide it is: the true nozzle's deposit
// points with the width the bead's volume per mm spreads to at the true gap
// (conservation of volume: width = (Q / v) / gap), at most kWidestBead times
// the nominal width, and none where the nozzle is in the skin; each
// measured against the plan's segment the robot was following (its row's k_hat)
std::vector<BeadSample> bead_samples(const std::vector<DepositPoint>& deposit,
                                     const std::vector<TraceRow>& trace, double nominal) {
  constexpr double kWidestBead = 3.0;
  std::vector<BeadSample> out;
  out.reserve(deposit.size());
  for (const DepositPoint& d : deposit) {
    const double volume = d.volume_per_mm * 1e-6;  // mm^3/mm -> m^2
    const double width =
        d.gap > 0 && std::isfinite(volume) ? std::min(volume / d.gap, kWidestBead * nominal) : 0.0;
    const int segment = d.row < trace.size() ? trace[d.row].k_hat : -1;
    out.push_back({d.t, d.point, d.axis, d.gap, width, segment});
  }
  return out;
}

// what the skin got (metrics/skin_metrics.hpp)
void truth_metrics(const World& w, const std::vector<TraceRow>& trace,
                   const std::vector<DepositPoint>& deposit, RunMetrics& m) {
  const Scenario& s = w.scenario;
  const double width = s.extruder.bead_width_mm * 1e-3;
  static_cast<SkinMetrics&>(m) = skin_metrics(bead_samples(deposit, trace, width), w.intended,
                                              s.layer_height.target_mm * 1e-3, width);
}

// When the rangefinder samples: at the control instants, where its period
// is a whole number of control periods (every sample then falls on one);
// else after each physics step, each sample on the physics step nearest its
// time on the sensor's clock
struct RangefinderTiming {
  bool every_step = false;
  double tolerance = RangefinderModel::kDueTolerance;  // s
};

RangefinderTiming rangefinder_timing(const Scenario& s, double physics_step) {
  const double periods = 1e3 / s.rangefinder.rate_hz / s.controller.dt_ms;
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
  for (const TraceRow& r : recorder.trace()) solve_s += r.solve_us * 1e-6;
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
  const SurfaceQuery& truth;
  SimulatedRobot& robot;
  const RangefinderTiming timing;
  RangefinderModel& sensor;
  const Eigen::Vector3d site;  // the sensor's place, tool frame (m)
  std::shared_ptr<PlannedSurfaceCompensation> compensation;

  void operator()() const {
    const double now = robot.plant().time();
    if (!sensor.sample_due(now, timing.tolerance)) {
      sensor.observe(now, -1.0, timing.tolerance);
      return;
    }
    double range = robot.range();
    if (!site.isZero(0.0) &&
        inside(truth, robot.plant().tool_pose() * site - robot.skin_offset())) {
      range = -1.0;
    }
    const double correction = compensation ? compensation->correction(robot.measured_q()) : 0.0;
    sensor.observe(now, range, timing.tolerance, correction);
  }
};

HeadRangefinder head_rangefinder(const World& w, SimulatedRobot& robot,
                                 const RangefinderTiming& timing, RangefinderModel& sensor) {
  const RangefinderSection& r = w.scenario.rangefinder;
  std::shared_ptr<PlannedSurfaceCompensation> compensation;
  if (r.compensate == MountCompensation::planned_surface) {
    compensation = std::make_shared<PlannedSurfaceCompensation>(r, w.model, *w.planned_skin);
  }
  const Eigen::Vector3d site =
      Eigen::Vector3d(r.offset_mm[0], r.offset_mm[1], r.offset_mm[2]) * 1e-3;
  return {*w.truth, robot, timing, sensor, site, std::move(compensation)};
}

// at a control instant: the true nozzle on the skin as it is now, where the
// robot believes the skin is, and the gap the controller's kinematics give
struct Sight {
  NozzleTruth nozzle;
  Eigen::Vector3d belief;
  double gap;
};

Sight look_at_skin(const World& w, SimulatedRobot& robot, const Kinematics& kin) {
  const Eigen::Vector3d skin = robot.skin_offset();
  const Eigen::Isometry3d nozzle_pose = robot.plant().tool_pose();
  const NozzleTruth nozzle = nozzle_truth(*w.truth, nozzle_pose, skin);
  // a robot that is not its own model sees the skin moved by its own error
  // at the nozzle (beyond the one the registration absorbed, robot_view)
  const Eigen::Vector3d belief =
      robot.exact() ? Eigen::Vector3d::Zero()
                    : Eigen::Vector3d(kin.p - w.robot_view * nozzle_pose.translation());
  const double gap_now = signed_gap(w.skin_seen_by_robot(), kin.p - skin - belief, kin.n);
  return {nozzle, belief, gap_now};
}

// a path whose end was reached is completed only when it was printed
Outcome print_outcome(const Scenario& s, const RunMetrics& m) {
  const bool printed = m.path_coverage >= s.sim.min_path_coverage;
  return m.outcome == Outcome::completed && !printed ? Outcome::not_printed : m.outcome;
}

// the approach ends when the gap has settled (printing turns true); the
// print ends the run. The run's outcome when it ends here
std::optional<Outcome> next_phase(ApproachPhase& approach, PrintPhase& print,
                                  const SensorReading& reading, double t, const Sight& sight,
                                  const Eigen::Vector3d& tool, bool& printing) {
  if (printing) return print.outcome(tool, sight.nozzle.gap);
  printing = approach.settled(reading);
  if (!printing && approach.timed_out(t)) return Outcome::approach_failed;
  return std::nullopt;
}

// after the loop: the metrics, the bead's volumes, the run's files and the
// timing (metrics.json again with it: the other files are written once)
void finish_run(const World& w, const SimulatedRobot& robot, const RangefinderModel& sensor,
                std::chrono::steady_clock::time_point wall_start, const RunOptions& options,
                StepClock& clock, StepRecorder& recorder, RunResult& result) {
  RunMetrics& m = result.metrics;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  clock.restart();
  finish_metrics(w, robot, sensor, recorder, wall_s, m);
  const BeadVolume bead = bead_volume(recorder.trace(), extruder_settings(w.scenario));
  m.bead_volume_cv = bead.cv;
  recorder.set_volumes(bead.per_row);
  truth_metrics(w, recorder.trace(), recorder.deposit(), m);
  m.outcome = print_outcome(w.scenario, m);
  if (!options.out_dir.empty()) write_run_outputs(options.out_dir, w, m, recorder.deposit());
  clock.lap(clock.post);
  set_timing(clock, recorder, m);
  if (!options.out_dir.empty()) write_metrics_json(options.out_dir, m);
  if (options.keep_trace) result.trace = recorder.trace();
  result.deposit = recorder.deposit();
}

}  // namespace

int exit_code(const RunMetrics& m) { return m.outcome == Outcome::completed ? 0 : 1; }

RunResult run_world(const World& w, const RunOptions& options) { return run_world(w, options, {}); }

RunResult run_world(const World& w, const RunOptions& options, const RecordObserver& observer) {
  const Scenario& s = w.scenario;
  const auto wall_start = std::chrono::steady_clock::now();
  SimulatedRobot robot(w);
  Plant& plant = robot.plant();
  ApproachPhase approach(w);
  PrintPhase print(w, options.on_print_step);
  RangefinderModel sensor(s.rangefinder, derive_seed(s.seed, 2));
  const double dt = s.controller.dt_ms * 1e-3;
  const int substeps = static_cast<int>(std::lround(dt / plant.timestep()));
  StepRecorder recorder(options.out_dir, plant.dof(), plant.acceleration_limits(), dt);
  RunResult result{started_metrics(s), {}, {}};
  RunMetrics& m = result.metrics;
  Progress progress("ppfc-sim " + s.name, 1.0, options.quiet);
  Kinematics kin(plant.dof());
  bool printing = false;
  StepClock clock;
  const RangefinderTiming timing = rangefinder_timing(s, plant.timestep());
  const std::function<void()> sense = head_rangefinder(w, robot, timing, sensor);
  const std::function<void()> between = timing.every_step ? sense : std::function<void()>([] {});

  while (plant.time() <= s.sim.time_limit_s) {
    if (!plant.healthy()) {
      m.outcome = Outcome::diverged;
      break;
    }
    // the sensor at the control instant, then the phase's controller
    const double t = plant.time();
    const Eigen::VectorXd q = robot.measured_q(), qd = robot.measured_qd();
    forward_kinematics(w.model, q, kin);
    sense();
    const SensorReading& reading = sensor.reading();
    const Sight sight = look_at_skin(w, robot, kin);
    clock.lap(clock.sensor);
    TraceRow row = recorder.start_row(t, q, qd, kin, reading, sight.gap);
    if (!robot.exact()) recorder.add_belief_offset(sight.belief);
    clock.lap(clock.record);
    const Eigen::VectorXd& command =
        printing ? print.step(q, qd, reading, row, m) : approach.step(q, kin.p, reading, row);
    clock.lap(clock.controller);
    const double gap = row.h_true;
    recorder.record(std::move(row), reading, sight.nozzle, m);
    if (observer) observer(recorder.trace(), recorder.deposit());
    if (const std::optional<Outcome> end =
            next_phase(approach, print, reading, t, sight, kin.p, printing)) {
      m.outcome = *end;
      break;
    }
    progress.update(printing ? print.progress() : 0.0);
    clock.lap(clock.record);
    robot.command(command);
    robot.advance(substeps, gap, m, between);
    clock.lap(clock.physics);
  }
  progress.finish();
  recorder.finish();
  clock.lap(clock.record);
  finish_run(w, robot, sensor, wall_start, options, clock, recorder, result);
  return result;
}

}  // namespace ppfc::app
