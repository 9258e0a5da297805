#include "run/world.hpp"

#include <cmath>
#include <cstdio>

#include "common/random.hpp"
#include "ppfc/error.hpp"
#include "run/ik.hpp"
#include "run/plant_errors.hpp"
#include "run/rangefinder.hpp"
#include "run/robot.hpp"
#include "run/run_config.hpp"
#include "scenario/units.hpp"
#include "surface/mesh_io.hpp"
#include "surface/scan_noise.hpp"
#include "surface/skin.hpp"

namespace ppfc::app {

namespace {

[[noreturn]] void fail(const Scenario& s, const std::string& what) {
  throw Error(s.source_file + ": " + what);
}

// the true skin's point under the path centre, seen from above
Eigen::Vector3d point_under_centre(const Scenario& s, const SurfaceQuery& truth,
                                   const Eigen::Isometry3d& skin_frame) {
  const std::optional<SurfaceHit> hit =
      surface_below(truth, skin_frame, Eigen::Vector2d(s.path.centre_mm[0], s.path.centre_mm[1]));
  if (!hit) fail(s, "path.centre_mm: no skin under the path centre");
  return hit->point;
}

// the URDF's chain, inside its limits by the scenario's margin, with a start
// angle for each of its joints
RobotModel robot_model(const Scenario& s) {
  LimitOverrides limits;
  limits.position_margin = s.robot.position_margin_rad;
  RobotModel model =
      RobotModel::from_urdf_file(s.robot.urdf, s.robot.base_link, s.robot.tool_link, limits);
  if (static_cast<int>(s.robot.initial_q.size()) != model.dof()) {
    fail(s, "key 'robot.initial_q': expected " + std::to_string(model.dof()) +
                " numbers, one per joint of the chain " + s.robot.base_link + " to " +
                s.robot.tool_link + " in " + s.robot.urdf + ", found " +
                std::to_string(s.robot.initial_q.size()));
  }
  return model;
}

// the start: the tool over point 0 at the clearance, its axis along n_d,0;
// and every point of the path reachable, followed from there (about a
// hundred of them, evenly spaced, suffice at sub-millimetre spacing)
Eigen::VectorXd start_configuration(const Scenario& s, const RunConfig& c, const RobotModel& model,
                                    const Path& path) {
  const Eigen::VectorXd seed =
      Eigen::Map<const Eigen::VectorXd>(s.robot.initial_q.data(), model.dof());
  const Eigen::Vector3d start = path.point(0) - c.approach_clearance * path.normal(0);
  const IkResult ik = solve_tool_ik(model, start, path.normal(0), seed);
  if (!ik.converged) {
    fail(s, "the arm cannot reach the approach pose above path point 0 (" +
                std::to_string(to_mm(ik.position_error)) + " mm, " +
                std::to_string(ik.axis_error * 180 / M_PI) + " deg off)");
  }
  Eigen::VectorXd q = ik.q;
  const int stride = std::max(1, path.size() / 100);
  for (int k = 0; k < path.size(); k += stride) {
    const IkResult r = solve_tool_ik(model, path.point(k), path.normal(k), q);
    if (!r.converged) {
      fail(s, "the arm cannot reach path point " + std::to_string(k) + " at (" +
                  std::to_string(to_mm(path.point(k).x())) + ", " +
                  std::to_string(to_mm(path.point(k).y())) + ", " +
                  std::to_string(to_mm(path.point(k).z())) + ") mm within its joint limits");
    }
    q = r.q;
  }
  return ik.q;
}

// the print path on the skin the planner saw (the scan's or the exact one,
// moved by `seen`), and the start over its first point
// (a region or G-code: its pieces, run/region_plan.hpp; the wound found on
// the exact skin, truth, too)
struct Planned {
  PlannedPath plan;
  Path path;
  Eigen::VectorXd q_start;
  std::unique_ptr<SurfaceQuery> perceived;
  std::shared_ptr<const RegionPlan> region;
};

// the tool path a perfect controller prints through the calibration error:
// each p_d,k carried along n_d,k onto the true skin, lifted by h_d (in
// layers also by the bead planned under it: RegionPlan::planned_bead)
Eigen::Matrix3Xd achievable_tool_path(const Scenario& s, const RunConfig& c,
                                      const SurfaceQuery& truth, const Planned& planned) {
  const Path& path = planned.path;
  static const std::vector<double> kNone;
  const std::vector<double>& planned_bead = planned.region ? planned.region->planned_bead : kNone;
  constexpr double kLookBack = 0.05;  // m: the true skin may lie above the perceived one
  const double target = c.layer_height.target;
  Eigen::Matrix3Xd achievable(3, path.size());
  for (int k = 0; k < path.size(); ++k) {
    const std::optional<SurfaceHit> hit =
        truth.ray(path.point(k) - kLookBack * path.normal(k), path.normal(k), 2 * kLookBack);
    if (!hit) {
      fail(s, "path point " + std::to_string(k) +
                  ": the true skin is not under it along its normal (the calibration error "
                  "moves the path off the skin)");
    }
    if (planned_bead.empty()) {
      achievable.col(k) = hit->point - target * path.normal(k);
    } else {
      achievable.col(k) = hit->point - (target + planned_bead[k]) * path.normal(k);
    }
  }
  return achievable;
}

// the place on the patient each p_d,k meant: carried back through the
// calibration error (onto the skin the planner saw, the exact one or the
// scan's) and onto the closest point of the true skin
IntendedPath intended_path(const Path& path, const Eigen::Isometry3d& error,
                           const SurfaceQuery& truth) {
  const Eigen::Isometry3d back = error.inverse();
  IntendedPath out;
  out.points.resize(3, path.size());
  out.normals.resize(3, path.size());
  for (int k = 0; k < path.size(); ++k) {
    const SurfaceHit hit = truth.closest(back * path.point(k));
    out.points.col(k) = hit.point;
    out.normals.col(k) = hit.normal;
  }
  return out;
}

// the surface the planner sees before the calibration error: the exact
// skin, or the one rebuilt from the camera's scan
std::optional<SkinScan> scanned_skin(const Scenario& s, const SurfaceQuery& truth,
                                     const Eigen::Isometry3d& skin_frame) {
  if (!s.scan.enabled) return std::nullopt;
  try {
    return scan_skin(s.scan, truth, skin_frame, derive_seed(s.seed, 3));
  } catch (const Error& e) {
    fail(s, e.what());
  }
}

std::string mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f mm", to_mm(metres));
  return text;
}

// The rangefinder's mount against the true skin at the first path point:
// with the nozzle h_d over the true skin there (the achievable tool path's
// first point), its beam must meet the skin from outside, within its range.
// Refused otherwise. A mount that will misread the gap there, or that sees
// nothing where the approach starts, is a warning.
void check_mount(const Scenario& s, const RunConfig& c, const RobotModel& model,
                 const Eigen::Vector3d& approach_end, const Eigen::VectorXd& q_start,
                 const SurfaceQuery& truth, const SurfaceQuery& planned,
                 std::vector<std::string>& warnings) {
  const RangefinderConfig& r = c.rangefinder;
  Kinematics kin(model.dof());
  forward_kinematics(model, q_start, kin);
  const Eigen::Vector3d offset = r.offset;
  const Eigen::Vector3d beam = kin.R * r.direction;
  const double h_d = c.layer_height.target;
  const std::string keys = "keys 'rangefinder.offset_mm' and 'rangefinder.direction': ";
  const std::string where = "with the nozzle at layer_height.target_mm over the first path point";
  const Eigen::Vector3d sensor = approach_end + kin.R * offset;
  const SurfaceHit near = truth.closest(sensor);
  if (behind(near, sensor)) {
    fail(s, keys + "the sensor sits " + mm(near.distance) + " inside the skin " + where +
                " (offset z runs along the nozzle towards the skin: a sensor above the tip has "
                "a negative z)");
  }
  const std::optional<SurfaceHit> hit = truth.ray(sensor, beam, r.max_range);
  if (!hit) {
    fail(s, keys + "the beam meets no skin within rangefinder.max_range_mm (" + mm(r.max_range) +
                ") " + where);
  }
  if (hit->distance < r.min_range) {
    fail(s, keys + "the beam meets the skin " + mm(hit->distance) + " away " + where +
                ", nearer than rangefinder.min_range_mm (" + mm(r.min_range) + ")");
  }
  const double range = hit->distance;
  const std::optional<SurfaceHit> start = truth.ray(kin.p + kin.R * offset, beam, r.max_range);
  if (!start || start->distance < r.min_range) {
    warnings.push_back(
        "rangefinder: where the approach starts (path.approach_clearance_mm over "
        "the first path point) the beam sees no skin within its range: the "
        "approach will find no gap to settle on");
  }
  // the gap the mount reads there (with the head's correction), and where it
  // will hold the nozzle
  double reading = range * r.direction.z() + offset.z();
  if (r.compensate == MountCompensation::planned_surface) {
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.linear() = kin.R;
    tool.translation() = approach_end;
    reading -= PlannedSurfaceCompensation(r, model, planned).correction(tool);
  }
  if (std::abs(reading - h_d) > 0.1e-3) {
    const double held = 2 * h_d - reading;
    warnings.push_back("rangefinder: with the nozzle " + mm(h_d) +
                       " over the first path point this mount reads a gap of " + mm(reading) +
                       (r.compensate == MountCompensation::planned_surface
                            ? " (the true skin under its spot is not where the planned skin is)"
                            : " (the skin under its spot is not where a flat skin would put it)") +
                       ": the layer-height controller will hold the nozzle near " + mm(held) +
                       " over the skin" + (held < 0 ? ", inside it" : ""));
  }
}

Planned plan_seen(const Scenario& s, const RunConfig& c, const RobotModel& model,
                  const TriangleMesh& surface, const Eigen::Isometry3d& seen,
                  const Eigen::Isometry3d& skin_frame, const SurfaceQuery& truth) {
  auto perceived = std::make_unique<SurfaceQuery>(surface.transformed(seen));
  std::shared_ptr<const RegionPlan> region;
  if (prints_pieces(s)) {
    region = std::make_shared<const RegionPlan>(
        plan_region(s, *perceived, seen * skin_frame, truth, skin_frame));
  }
  PlannedPath plan =
      region ? joined_path(*region) : plan_path(s.path, *perceived, seen * skin_frame);
  Path path(plan.points, plan.normals);
  Eigen::VectorXd q_start = start_configuration(s, c, model, path);
  return {std::move(plan), std::move(path), std::move(q_start), std::move(perceived),
          std::move(region)};
}

// what validate and run print before the run: a mount that misreads, a
// scan too noisy for the normals the controller follows
std::vector<std::string> world_warnings(const Scenario& s, const RunConfig& c,
                                        const RobotModel& model,
                                        const Eigen::Vector3d& approach_end, const Planned& planned,
                                        const SurfaceQuery& seen) {
  std::vector<std::string> warnings;
  check_mount(s, c, model, approach_end, planned.q_start, seen, *planned.perceived, warnings);
  if (const std::string noisy = scan_noise_warning(s.scan); !noisy.empty()) {
    warnings.push_back(noisy);
  }
  return warnings;
}

}  // namespace

World build_world(const Scenario& s) {
  RunConfig config = run_config(s);
  RobotModel model = robot_model(s);
  // the true skin in the robot base frame, and what the camera saw of it
  const Eigen::Isometry3d skin_frame = skin_pose(s.skin);
  TriangleMesh true_skin = skin_mesh(s.skin, derive_seed(s.seed, 1)).transformed(skin_frame);
  validate_mesh(true_skin, s.skin.source == SkinSource::mesh ? s.skin.mesh : "generated skin");
  auto truth = std::make_unique<SurfaceQuery>(true_skin);
  const Eigen::Isometry3d calibration =
      calibration_error(s.calibration, point_under_centre(s, *truth, skin_frame));
  std::optional<SkinScan> scan = scanned_skin(s, *truth, skin_frame);
  const TriangleMesh& surface = scan ? scan->surface : true_skin;
  RobotErrors errors =
      plant_errors(s.robot_error, model.dof(), derive_seed(s.seed, 5), s.source_file);
  SkinMotion motion(s.patient, skin_frame.linear(), derive_seed(s.seed, 4));
  // the print path on the perceived skin
  Eigen::Isometry3d error = calibration, view = Eigen::Isometry3d::Identity();
  Planned planned = plan_seen(s, config, model, surface, error, skin_frame, *truth);
  // the plant's scene, compiled once for the run. A registration made with
  // this robot carries its own errors where the approach starts: the skin is
  // perceived where the robot's kinematics put what its nozzle would touch
  std::string skin_stl = to_binary_stl(true_skin);
  const SceneLayout layout = scene_layout(config.rangefinder, motion.moving());
  ModelPtr scene = plant_scene(config.robot, layout, skin_stl, errors);
  ModelPtr rigid_arm = rigid_arm_scene(config.robot, layout, errors);
  std::unique_ptr<SurfaceQuery> robot_skin;
  if (s.calibration.absorbs_robot_errors && robot_differs(config.robot, errors)) {
    view = robot_belief(config.robot, *scene, model, errors, planned.q_start);
    error = calibration * view;
    planned = plan_seen(s, config, model, surface, error, skin_frame, *truth);
    robot_skin = std::make_unique<SurfaceQuery>(true_skin.transformed(view));
  }
  const SurfaceQuery& seen = robot_skin ? *robot_skin : *truth;
  Eigen::Matrix3Xd achievable = achievable_tool_path(s, config, seen, planned);
  std::vector<std::string> warnings =
      world_warnings(s, config, model, achievable.col(0), planned, seen);
  IntendedPath intended = intended_path(planned.path, error, *truth);
  return {s,
          std::move(config),
          std::move(model),
          std::move(true_skin),
          std::move(skin_stl),
          std::move(truth),
          error,
          std::move(planned.plan),
          std::move(planned.perceived),
          std::move(planned.path),
          std::move(achievable),
          std::move(planned.q_start),
          std::move(motion),
          std::move(intended),
          std::move(scan),
          std::move(errors),
          view,
          std::move(robot_skin),
          std::move(warnings),
          std::move(scene),
          std::move(rigid_arm),
          std::move(planned.region)};
}

}  // namespace ppfc::app
