#include "run/runner.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "ppfc/error.hpp"
#include "ppfc/approach_controller.hpp"
#include "metrics/polyline_distance.hpp"
#include "ppfc/path_following_controller.hpp"
#include "common/atomic_write.hpp"
#include "common/folder_lock.hpp"
#include "common/progress.hpp"
#include "common/random.hpp"
#include "run/rangefinder.hpp"
#include "scenario/scenario_loader.hpp"
#include "sim/command_stream.hpp"
#include "sim/joint_controller.hpp"
#include "sim/plant.hpp"
#include "sim/scene.hpp"
#include "surface/mesh_io.hpp"

namespace ppfc::app {

namespace {

constexpr double kNozzleRadius = 0.2e-3;  // a contact is the tip closer to the skin than this
constexpr double kSettleTolerance = 0.05e-3;  // |h_m - h_d| that ends the approach
constexpr int kSettleSteps = 20;              // control periods it must hold
constexpr double kApproachTimeout = 10.0;     // s
constexpr double kApproachLateralTolerance = 0.02e-3;  // m off the line over point 0
constexpr double kApproachAxisTolerance = 0.1 * M_PI / 180;

ControllerConfig controller_config(const Scenario& s, double speed) {
  ControllerConfig c;
  const ControllerSection& k = s.controller;
  c.ocp.horizon = k.horizon;
  c.ocp.dt = k.dt_ms * 1e-3;
  c.ocp.gains = {k.k_u, k.k_du, k.k_qd, k.k_d, k.k_a, k.k_v, speed};
  c.solver.max_outer_iterations = k.max_outer_iterations;
  c.solver.max_sqp_iterations = k.max_sqp_iterations;
  // without enforcement the iteration caps alone bound a solve (reproducible)
  c.solver.time_limit_s = k.enforce_time_limit ? k.time_limit_ms * 1e-3 : 3600.0;
  c.integration = k.integration;
  c.previous_input = k.previous_input;
  return c;
}

std::unique_ptr<LayerHeightController> layer_height_controller(const Scenario& s) {
  const LayerHeightSection& lh = s.layer_height;
  return std::make_unique<LayerHeightController>(
      LayerHeightGains{lh.target_mm * 1e-3, lh.gain, lh.max_speed_mm_s * 1e-3});
}

// true gap along the tool axis from the nozzle tip, NaN without a hit
double true_gap(const SurfaceQuery& truth, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  const std::optional<SurfaceHit> hit = truth.ray(p, n, 1.0);
  return hit ? hit->distance : std::nan("");
}

// arc length reached along the path, 0 to 1
double completion(const Path& path, const SegmentLocation& loc) {
  const double along = path.arc_length(loc.k) + std::clamp(loc.lambda, 0.0, path.length(loc.k));
  return std::clamp(along / path.total_length(), 0.0, 1.0);
}

// The robot behind its joint velocity interface: MuJoCo's Panda with its
// joint loop, or joints that follow the interface's samples exactly
class Robot {
 public:
  Robot(Plant& plant, const Scenario& s)
      : plant_(plant),
        kinematic_(s.sim.plant == PlantKind::kinematic),
        joints_(joint_controller_config(plant, s.sim.joint_bandwidth_hz, s.sim.joint_damping_ratio,
                                        s.controller.dt_ms * 1e-3, s.sim.command_latency_ms * 1e-3,
                                        s.sim.friction_compensation)),
        stream_(plant.dof(), joints_.config().stream) {
    joints_.reset(plant.q(), plant.bias_forces());
  }
  void command(const Eigen::VectorXd& qd) {
    if (kinematic_) {
      stream_.set_command(qd);
    } else {
      joints_.set_velocity_command(qd);
    }
  }
  // one physics step
  void step() {
    if (kinematic_) {
      step_kinematic(plant_, stream_);
    } else {
      step_robot(plant_, joints_);
    }
  }
  long torque_clips() const { return joints_.clip_counts().torque; }
  long rate_limited_samples() const {
    return kinematic_ ? stream_.limited_samples() : joints_.stream().limited_samples();
  }

 private:
  Plant& plant_;
  const bool kinematic_;
  JointController joints_;
  CommandStream stream_;  // the kinematic robot's
};

}  // namespace

int exit_code(const RunMetrics& m) { return m.outcome == "completed" ? 0 : 1; }

RunResult run_world(const World& w, const RunOptions& options) {
  const Scenario& s = w.scenario;
  const auto wall_start = std::chrono::steady_clock::now();

  // the plant: the true skin in the scene, the rangefinder where the scenario puts it
  const Eigen::Vector3d sensor_offset(s.rangefinder.offset_mm[0] * 1e-3,
                                      s.rangefinder.offset_mm[1] * 1e-3,
                                      s.rangefinder.offset_mm[2] * 1e-3);
  Plant plant(load_scene(s.robot.mjcf, to_binary_stl(w.true_skin), Eigen::Isometry3d::Identity(),
                         sensor_offset));
  plant.set_friction_enabled(s.sim.friction);
  plant.reset(w.q_start);
  Robot robot(plant, s);

  // the controllers: the approach comes down the line over point 0, then
  // the PPFC prints at pdot_d
  ApproachGains approach_gains;
  approach_gains.dt = s.controller.dt_ms * 1e-3;
  ApproachController approach(w.model, w.path.point(0), w.path.normal(0),
                              layer_height_controller(s), approach_gains);
  PathFollowingController print(w.model, w.path,
                                controller_config(s, s.path.speed_mm_s * 1e-3),
                                layer_height_controller(s));
  RangefinderModel sensor(s.rangefinder, derive_seed(s.seed, 2));

  const double dt_control = s.controller.dt_ms * 1e-3;
  const int substeps = static_cast<int>(std::lround(dt_control / plant.timestep()));
  const double target = s.layer_height.target_mm * 1e-3;
  const RobotModel& model = w.model;

  // outputs
  RunResult result;
  RunMetrics& m = result.metrics;
  m.seed = s.seed;
  m.scenario = s.name;
  m.scenario_hash = scenario_hash(s);
  std::unique_ptr<std::ofstream> trace_file;
  std::unique_ptr<FolderLock> lock;  // one writer per folder
  if (!options.out_dir.empty()) {
    lock = std::make_unique<FolderLock>(options.out_dir);
    trace_file = std::make_unique<std::ofstream>(options.out_dir + "/trace.csv");
    *trace_file << trace_header() << "\n";
  }
  std::vector<TraceRow> trace;

  const int dof = plant.dof();
  Kinematics kin(dof);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dof), qd_prev = Eigen::VectorXd::Zero(dof);
  int settled = 0;
  bool printing = false, in_contact = false, approach_aligned = false;
  double best_completion = 0.0;
  Progress progress("ppfc-sim " + s.name, 1.0, options.quiet);
  const PolylineDistance achievable(w.achievable_tool_path);
  // control periods beyond sim.max_path_deviation_mm that end the run
  const int lost_steps_limit =
      1 + static_cast<int>(std::floor(s.sim.max_path_deviation_s / dt_control + 1e-9));
  int lost_steps = 0;

  m.outcome = "time_limit";
  for (long step = 0;; ++step) {
    const double t = plant.time();
    if (t > s.sim.time_limit_s) break;
    if (!plant.healthy()) {
      m.outcome = "diverged";
      break;
    }

    // the sensor at the control instant, then the controller
    const Eigen::VectorXd q = plant.q(), qd = plant.qd();
    forward_kinematics(model, q, kin);
    sensor.observe(t, plant.range());
    const SensorReading& reading = sensor.reading();
    const double gap = true_gap(*w.truth, kin.p, kin.n);
    TraceRow row;
    row.t = t;
    row.q = q;
    row.qd = qd;
    row.p = kin.p;
    row.n = kin.n;
    row.h_measured = reading.valid ? reading.value : std::nan("");  // NaN from a faulty sensor too
    row.h_true = gap;
    const Eigen::VectorXd* command = nullptr;
    StepStatus status = StepStatus::ok;
    SegmentLocation location{0, 0.0};
    if (!printing) {
      const ApproachResult& a = approach.step(q, reading);
      command = &a.qd_command;
      row.lambda = w.path.segment_coordinate(0, kin.p);
      row.status = "approach";
      if (a.command_limited) row.status += "|command_limited";
      approach_aligned = a.lateral_error < kApproachLateralTolerance &&
                         a.axis_error < kApproachAxisTolerance;
    } else {
      const StepResult& r = print.step(q, qd, u, reading);
      if (options.on_print_step) options.on_print_step(print, r);
      u = r.next_u0;
      command = &r.qd_command;
      status = r.status;
      location = r.location;
      row.k_hat = r.location.k;
      row.lambda = r.location.lambda;
      row.extruding = r.status != StepStatus::path_complete;
      row.solve_us = r.status == StepStatus::path_complete ? 0.0 : r.solve.solve_time_s * 1e6;
      row.status = to_string(r.status);
      // a solve cut short by a cap, stalled at a kink or failed is an event
      if (r.status != StepStatus::path_complete && r.solve.status != SolveStatus::converged) {
        row.status += std::string("|") + to_string(r.solve.status);
        ++m.solves_not_converged;
      }
      if (r.command_limited) row.status += "|command_limited";
    }
    if (!reading.valid) row.status += "|sensor_invalid";
    if (reading.valid && !std::isfinite(reading.value)) row.status += "|sensor_nan";
    if (trace_file) write_trace_row(*trace_file, row);
    if (options.keep_trace) result.trace.push_back(row);
    trace.push_back(row);
    if (row.extruding && std::isfinite(gap)) {
      result.deposit.push_back({t, kin.p + gap * kin.n, gap});
    }

    // acceleration limits, at the control rate (when the model has them)
    if (step > 0 && plant.acceleration_limits().size() == dof) {
      for (int j = 0; j < dof; ++j) {
        if (std::abs(qd(j) - qd_prev(j)) / dt_control > plant.acceleration_limits()(j)) {
          ++m.acceleration_limit_exceedances;
        }
      }
    }
    qd_prev = qd;

    // phases: approach until the gap has settled, then print to the end
    if (!printing) {
      // settled after kSettleSteps valid readings near h_d with the tool on
      // the line; a lost or NaN sample neither counts nor resets the count
      const bool usable = reading.valid && std::isfinite(reading.value);
      if (usable) {
        const bool still = std::abs(reading.value - target) < kSettleTolerance && approach_aligned;
        settled = still ? settled + 1 : 0;
      }
      if (settled >= kSettleSteps) {
        printing = true;
        u.setZero();
      } else if (t > kApproachTimeout) {
        m.outcome = "approach_failed";
        break;
      }
    } else {
      best_completion = std::max(best_completion, completion(w.path, location));
      // a controller that lost the path is stopped, not left to wander:
      // beyond sim.max_path_deviation_mm for longer than max_path_deviation_s
      const bool far = achievable.closest(kin.p).distance > s.sim.max_path_deviation_mm * 1e-3;
      lost_steps = far ? lost_steps + 1 : 0;
      if (status == StepStatus::path_complete) {
        m.outcome = "completed";
        break;
      }
      if (lost_steps >= lost_steps_limit) {
        m.outcome = "lost_path";
        break;
      }
      if (status == StepStatus::stopped) {
        m.outcome = "controller_stopped";
        break;
      }
    }
    progress.update(printing ? best_completion : 0.0);

    // physics until the next control instant
    robot.command(*command);
    for (int i = 0; i < substeps; ++i) {
      robot.step();
      // limits of the true robot (not the margin the controller keeps)
      const auto qn = plant.q(), qdn = plant.qd();
      for (int j = 0; j < dof; ++j) {
        if (qn(j) < plant.q_min()(j) || qn(j) > plant.q_max()(j)) ++m.joint_limit_violations;
        if (plant.velocity_limits().size() == dof && std::abs(qdn(j)) > plant.velocity_limits()(j)) {
          ++m.velocity_limit_violations;
        }
      }
      // nozzle contact: the tip within its radius of the skin, or inside it
      if (std::isfinite(gap) && gap < 5e-3) {
        const Eigen::Vector3d tip = plant.tool_pose().translation();
        const SurfaceHit c = w.truth->closest(tip);
        const bool touching = c.distance < kNozzleRadius || c.normal.dot(tip - c.point) < 0;
        if (touching && !in_contact) ++m.nozzle_contacts;
        in_contact = touching;
      } else {
        in_contact = false;
      }
    }
  }
  progress.finish();

  // metrics
  compute_error_metrics(trace, w.path, target, m, &w.achievable_tool_path);
  m.sim_duration_s = plant.time();
  m.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  m.realtime_factor = m.sim_duration_s / std::max(m.wall_time_s, 1e-9);
  m.torque_clipping_steps = static_cast<int>(robot.torque_clips());
  m.command_rate_limited_samples = robot.rate_limited_samples();
  m.sensor_invalid_readings = sensor.invalid_samples();
  m.sensor_nan_readings = sensor.nan_samples();
  for (const TraceRow& r : trace) m.solve_overruns += r.solve_us > s.controller.time_limit_ms * 1e3;

  if (!options.out_dir.empty()) {
    const std::string& dir = options.out_dir;
    trace_file.reset();
    std::ostringstream path_csv, deposit_csv;
    write_path_csv(path_csv, w.path.points(), w.path.normals());
    write_file_atomically(dir + "/path.csv", path_csv.str());
    deposit_csv << "t,x,y,z,gap\n" << std::setprecision(17);
    for (const DepositPoint& d : result.deposit) {
      deposit_csv << d.t << ',' << d.point.x() << ',' << d.point.y() << ',' << d.point.z() << ','
                  << d.gap << '\n';
    }
    write_file_atomically(dir + "/deposit.csv", deposit_csv.str());
    std::ostringstream achievable_csv;
    achievable_csv << "x,y,z\n" << std::setprecision(17);
    for (Eigen::Index k = 0; k < w.achievable_tool_path.cols(); ++k) {
      const auto c = w.achievable_tool_path.col(k);
      achievable_csv << c.x() << ',' << c.y() << ',' << c.z() << '\n';
    }
    write_file_atomically(dir + "/achievable_path.csv", achievable_csv.str());
    write_file_atomically(dir + "/scenario.yaml", to_yaml(s));
    nlohmann::json registration = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) {
      registration.push_back({m.registration(r, 0), m.registration(r, 1), m.registration(r, 2),
                              m.registration(r, 3)});
    }
    write_file_atomically(dir + "/registration.json",
               nlohmann::json{{"desired_to_printed", registration},
                              {"target_height_m", target}}
                       .dump(2) +
                   "\n");
    write_file_atomically(dir + "/metrics.json", to_json(m).dump(2) + "\n");
  }
  return result;
}

}  // namespace ppfc::app
