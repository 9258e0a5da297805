#pragma once

// Everything a run of a scenario is set up from, built once before the
// simulation starts: the robot model, the true and the perceived skin, the
// print path planned on the perceived one, and the start configuration.
// Building it is also what `ppfc-sim validate` checks.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "metrics/skin_metrics.hpp"
#include "ppfc/path.hpp"
#include "ppfc/robot_model.hpp"
#include "run/run_config.hpp"
#include "scenario/scenario.hpp"
#include "sim/mujoco_handles.hpp"
#include "sim/robot_errors.hpp"
#include "surface/mesh.hpp"
#include "surface/path_planner.hpp"
#include "surface/scan.hpp"
#include "surface/skin_motion.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app {

struct World {
  Scenario scenario;
  // every part's settings in SI (run/run_config.hpp)
  RunConfig config;
  RobotModel model;
  TriangleMesh true_skin;               // robot base frame
  std::string skin_stl;                 // its binary STL, as the scene and the run folder hold it
  std::unique_ptr<SurfaceQuery> truth;  // what physics and the rangefinder see
  // perceived = calibration_error * true: the registration's error, and the
  // robot's own where the registration absorbs it
  Eigen::Isometry3d calibration_error;
  PlannedPath plan;  // on the perceived skin
  // the perceived skin the plan was made on (the exact one or the scan's,
  // moved by calibration_error), robot base frame
  std::unique_ptr<SurfaceQuery> planned_skin;
  Path path;  // P_d, N_d for the controller
  // what a perfect controller prints: each p_d,k carried along n_d,k onto
  // the true skin and lifted by h_d (metrics.hpp)
  Eigen::Matrix3Xd achievable_tool_path;
  Eigen::VectorXd q_start;  // the tool above point 0 at the clearance
  // the patient's motion: the skin's translation from its rest place over time
  SkinMotion skin_motion;
  // the place on the patient where the planner meant to print: each p_d,k
  // carried back through the calibration error and onto the true skin, in
  // the skin's own frame (coordinates that move with the skin; the base
  // frame's while the skin is at rest), with the true outward normals there
  IntendedPath intended;
  // the camera's scan the path was planned on (scan.enabled), else empty
  std::optional<SkinScan> scan;
  // the plant's own kinematics and payload against the URDF (robot_error.*, drawn)
  RobotErrors robot_errors;
  // The skin as the robot's own kinematics place it: the true skin moved by
  // the robot's view of its nozzle where the approach starts (robot_belief),
  // when the registration absorbs the robot's errors (else the true skin).
  // The robot's view of the print (the achievable path, its tracking and
  // layer height) is taken against it; robot_skin is null when it is the truth.
  Eigen::Isometry3d robot_view = Eigen::Isometry3d::Identity();
  std::unique_ptr<SurfaceQuery> robot_skin;
  const SurfaceQuery& skin_seen_by_robot() const { return robot_skin ? *robot_skin : *truth; }
  // what validate and run print before the run (a mount that misreads, ...)
  std::vector<std::string> warnings;
  // the plant's scene (robot::plant_scene), compiled once: each plant is a copy
  ModelPtr scene;
  // with series-elastic joints, the same scene rigid and without the skin
  // (robot::rigid_arm_scene), compiled once; null for rigid joints
  ModelPtr rigid_arm;
};

// Throws ppfc::Error (naming the scenario file) when the skin, the path or
// the start cannot be built: a path that leaves the mesh, a point the arm
// cannot reach.
World build_world(const Scenario& scenario);

}  // namespace ppfc::app
