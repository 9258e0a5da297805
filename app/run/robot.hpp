#pragma once

// The simulated robot of a run: MuJoCo's Panda over the true skin, with the
// rangefinder where the scenario puts it, behind its joint velocity
// interface (sim/joint_controller.hpp), or, with sim.plant: kinematic,
// joints that follow the interface's samples exactly. Between two control
// instants it steps the physics and counts what the true robot did wrong:
// joint-limit and velocity-limit violations and nozzle contacts.

#include <Eigen/Core>
#include <functional>
#include <memory>

#include "deposit/deposited_surface.hpp"
#include "ppfc/robot_model.hpp"
#include "run/encoders.hpp"
#include "run/rangefinder.hpp"
#include "scenario/scenario.hpp"
#include "sim/command_stream.hpp"
#include "sim/joint_controller.hpp"
#include "sim/plant.hpp"
#include "sim/robot_errors.hpp"
#include "sim/scene.hpp"
#include "surface/skin_motion.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app {

struct World;

// the plant and its joint velocity interface (sim.*, elasticity.*), SI
struct RobotConfig {
  std::string mjcf, urdf;  // the scene, and the chain the controller models (for messages)
  double timestep = 1e-3;  // s: the physics step, the interface's sample period
  PlantKind plant = PlantKind::mujoco;
  bool friction = true;  // Gaz et al.'s joint friction in the plant
  // the interface's computed-torque loop (sim/joint_controller.hpp)
  double joint_bandwidth_hz = 10.0, joint_damping_ratio = 1.0, friction_compensation = 0.8;
  double command_latency = 0.0;  // s
  double control_period = 0.01;  // s, the controller's
  JointElasticity elasticity;    // series-elastic joints (sim/elastic_joints.hpp)
  bool measures_motor = true;    // the controller reads the motor side
};

// where the scene puts the skin (a mocap body when it moves) and the rangefinder
SceneLayout scene_layout(const RangefinderConfig& rangefinder, bool movable_skin);

// The scene the plant runs, compiled once per run (World::scene) and copied
// into each plant: robot.mjcf with skin_stl as the skin (none when empty),
// the rangefinder on its mount, the joints' elasticity, the physics step and
// the robot's own errors
ModelPtr plant_scene(const RobotConfig& robot, SceneLayout layout, const std::string& skin_stl,
                     const RobotErrors& errors);

// for series-elastic joints (a spring's stiffness > 0): the same scene with
// rigid joints and without the skin, which the plant's elastic step takes its
// dynamics from (sim/plant.hpp); null for rigid joints
ModelPtr rigid_arm_scene(const RobotConfig& robot, const SceneLayout& layout,
                         const RobotErrors& errors);

// The robot's own view of where its nozzle is, against where it is, at rest
// where the controller reads q (the arm of scene, with its errors and elastic
// joints at static equilibrium): the transform that takes the nozzle's true
// pose to the one the controller's forward kinematics gives
Eigen::Isometry3d robot_belief(const RobotConfig& robot, const mjModel& scene,
                               const RobotModel& model, const RobotErrors& errors,
                               const Eigen::VectorXd& q);

// the plant differs from the controller's model where it stands (its
// kinematics, or joints that sag): robot_belief is not the identity
bool robot_differs(const RobotConfig& robot, const RobotErrors& errors);

// what the true robot did wrong, counted between control instants: the
// physics steps with a joint beyond its limits (each joint counted), and
// the nozzle's contacts with the skin; and what its joint velocity
// interface changed: torques clipped, command samples rate-limited
struct RobotCounts {
  int joint_limit_violations = 0, velocity_limit_violations = 0;
  int nozzle_contacts = 0;
  long torque_clipping_steps = 0, command_rate_limited_samples = 0;
};

class SimulatedRobot {
 public:
  // at w.q_start, at rest
  explicit SimulatedRobot(const World& w);

  Plant& plant() { return plant_; }
  const Plant& plant() const { return plant_; }

  // the robot is its own model: no kinematic or payload error, rigid joints,
  // exact encoders (the controller's forward kinematics are then the plant's)
  bool exact() const { return exact_; }

  // the joint angles and velocities the controller reads now (run/encoders.hpp)
  Eigen::VectorXd measured_q() const;
  Eigen::VectorXd measured_qd() const;

  // the rangefinder's true range along its beam now (m, -1 without a hit),
  // over its spot, on the skin where the patient's motion has it
  double range();
  // how far the skin has moved from its rest place now (base frame, m)
  Eigen::Vector3d skin_offset() const;
  // In layers, the bead laid so far is part of the world: the rangefinder's
  // rays and the nozzle's contacts see skin plus its layer_below top (null:
  // the skin alone, as always). Kept by pointer; it must outlive the robot's use.
  void see_bead(const DepositedSurface* bead) { bead_ = bead; }

  // the next joint velocity command of the controller
  void command(const Eigen::VectorXd& qd);
  // the physics up to the next control instant; gap (the true gap at the
  // control instant, NaN without a hit) decides whether contacts are
  // checked; after_step runs after each physics step (the rangefinder's
  // samples that fall between control instants)
  void advance(int substeps, double gap, const std::function<void()>& after_step);

  // what it counted so far
  RobotCounts counts() const;

 private:
  void count_violations();
  void check_contact(double gap);
  Eigen::VectorXd read_side() const;

  double range_with_bead();
  bool touches(const Eigen::Vector3d& at_rest, double& clearance) const;

  const SurfaceQuery& truth_;
  const DepositedSurface* bead_ = nullptr;
  double max_range_ = 0.0;
  const SkinMotion& motion_;
  mutable double offset_time_ = -1.0;  // skin_offset()'s last time and value
  mutable Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  const double spot_diameter_;
  Plant plant_;
  const bool kinematic_;
  JointController joints_;
  CommandStream stream_;  // the kinematic robot's
  JointEncoders encoders_;
  std::unique_ptr<UnknownPayload> payload_;  // robot_error.payload_mass_kg > 0
  const bool measures_motor_;                // elasticity.measured
  bool exact_ = true;
  RobotCounts counts_;
  bool in_contact_ = false;
  // where (world frame) and when the tip was last found clear of the skin, and by how much more
  // than the nozzle's radius (0: query at the next step)
  Eigen::Vector3d clear_tip_ = Eigen::Vector3d::Zero();
  double clear_time_ = 0.0;
  double clearance_ = 0.0;
};

}  // namespace ppfc::app
