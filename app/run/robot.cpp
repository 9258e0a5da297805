#include "run/robot.hpp"

#include <cmath>

#include "common/random.hpp"
#include "deposit/skin_and_bead.hpp"
#include "ppfc/error.hpp"
#include "run/rangefinder.hpp"
#include "run/run_config.hpp"
#include "run/world.hpp"
#include "sim/elastic_joints.hpp"
#include "sim/robot_errors.hpp"
#include "sim/scene.hpp"

namespace ppfc::app {

namespace {

constexpr double kNozzleRadius = 0.2e-3;   // a contact is the tip closer to the skin than this
constexpr double kContactCheckGap = 5e-3;  // m: farther than this the tip cannot touch in 10 ms

// the robot's own errors in its compiled model: the bodies the actuated
// joints move, in joint order, and the print head's (the nozzle's) body
void apply_plant_errors(mjModel& m, const RobotErrors& errors) {
  if (!errors.any()) return;
  std::vector<int> bodies;
  for (int a = 0; a < m.nu; ++a) bodies.push_back(m.jnt_bodyid[m.actuator_trnid[2 * a]]);
  const int nozzle = mj_name2id(&m, mjOBJ_SITE, kToolSite);
  if (nozzle < 0) throw Error(std::string("the scene has no site '") + kToolSite + "'");
  apply_robot_errors(m, bodies, m.site_bodyid[nozzle], errors);
}

// the run's plant: a copy of its scene (the true skin, the rangefinder on
// its mount, the joints' elasticity, the physics step, the robot's own
// errors), at rest where the controller reads q_start; series-elastic joints
// take their dynamics from a copy of the rigid arm (sim/elastic_step.cpp)
Plant make_plant(const World& w) {
  const RunConfig& c = w.config;
  Plant plant(copy_model(*w.scene), panda_friction(),
              w.rigid_arm ? copy_model(*w.rigid_arm) : nullptr);
  if (plant.dof() != w.model.dof()) {
    throw Error(c.robot.mjcf + ": the plant has " + std::to_string(plant.dof()) +
                " joints, the chain of " + c.robot.urdf + " " + std::to_string(w.model.dof()));
  }
  plant.set_friction_enabled(c.robot.friction);
  // farther than the sensor's maximum range is out of range whatever it hits
  // (RangefinderModel), so the ray need not look beyond it
  plant.set_range_limit(c.rangefinder.max_range);
  // the plant where the controller reads q_start: its angles are the reading plus the offsets
  plant.reset(w.q_start + w.robot_errors.joint_offset);
  return plant;
}

}  // namespace

SceneLayout scene_layout(const RangefinderConfig& rangefinder, bool movable_skin) {
  SceneLayout layout;
  layout.movable_skin = movable_skin;
  layout.rangefinder_offset = rangefinder.offset;
  layout.rangefinder_direction = rangefinder.direction;
  return layout;
}

ModelPtr plant_scene(const RobotConfig& robot, SceneLayout layout, const std::string& skin_stl,
                     const RobotErrors& errors) {
  layout.elasticity = robot.elasticity;
  ModelPtr model = load_scene(robot.mjcf, skin_stl, layout);
  model->opt.timestep = robot.timestep;
  apply_plant_errors(*model, errors);
  return model;
}

ModelPtr rigid_arm_scene(const RobotConfig& robot, const SceneLayout& layout,
                         const RobotErrors& errors) {
  const JointElasticity springs{robot.elasticity.stiffness, {}, {}};
  if (springs.rigid()) return nullptr;
  RobotConfig rigid = robot;
  rigid.elasticity = {};
  return plant_scene(rigid, layout, "", errors);
}

bool robot_differs(const RobotConfig& robot, const RobotErrors& errors) {
  if (errors.kinematic()) return true;
  for (double k : robot.elasticity.stiffness) {
    if (k > 0) return true;
  }
  return false;
}

Eigen::Isometry3d robot_belief(const RobotConfig& robot, const mjModel& scene,
                               const RobotModel& model, const RobotErrors& errors,
                               const Eigen::VectorXd& q) {
  Plant plant(copy_model(scene));
  plant.reset(q + errors.joint_offset);
  // what the controller reads there, through its own kinematics
  const Eigen::VectorXd read =
      (robot.measures_motor ? Eigen::VectorXd(plant.motor_q()) : Eigen::VectorXd(plant.q())) -
      errors.joint_offset;
  Kinematics kin(model.dof());
  forward_kinematics(model, read, kin);
  Eigen::Isometry3d believed = Eigen::Isometry3d::Identity();
  believed.linear() = kin.R;
  believed.translation() = kin.p;
  return believed * plant.tool_pose().inverse();
}

SimulatedRobot::SimulatedRobot(const World& w)
    : truth_(*w.truth),
      max_range_(w.config.rangefinder.max_range),
      motion_(w.skin_motion),
      spot_diameter_(w.config.rangefinder.spot_diameter),
      plant_(make_plant(w)),
      kinematic_(w.config.robot.plant == PlantKind::kinematic),
      joints_(joint_controller_config(plant_, w.config.robot.joint_bandwidth_hz,
                                      w.config.robot.joint_damping_ratio,
                                      w.config.robot.control_period, w.config.robot.command_latency,
                                      w.config.robot.friction_compensation)),
      stream_(plant_.dof(), joints_.config().stream),
      encoders_(w.config.encoders, w.robot_errors.joint_offset, plant_.timestep(),
                derive_seed(w.scenario.seed, 6)),
      measures_motor_(w.config.robot.measures_motor) {
  if (w.robot_errors.payload_mass > 0) {
    const int nozzle = mj_name2id(plant_.model(), mjOBJ_SITE, kToolSite);
    payload_ =
        std::make_unique<UnknownPayload>(w.robot_errors.payload_mass, w.robot_errors.payload_com,
                                         plant_.model()->site_bodyid[nozzle]);
    payload_->update(plant_);
    joints_.reset(plant_.motor_q(), payload_->bias());
  } else {
    joints_.reset(plant_.motor_q(), plant_.bias_forces());
  }
  if (!encoders_.exact()) encoders_.reset(read_side());
  exact_ = !w.robot_errors.any() && encoders_.exact() && !plant_.elastic();
}

// the side of each joint the controller reads (the one side of a rigid joint)
Eigen::VectorXd SimulatedRobot::read_side() const {
  if (measures_motor_) return plant_.motor_q();
  return plant_.q();
}

Eigen::VectorXd SimulatedRobot::measured_q() const {
  if (encoders_.exact()) return read_side();
  return encoders_.q();
}

Eigen::VectorXd SimulatedRobot::measured_qd() const {
  if (!encoders_.exact()) return encoders_.qd();
  if (measures_motor_) return plant_.motor_qd();
  return plant_.qd();
}

void SimulatedRobot::command(const Eigen::VectorXd& qd) {
  if (kinematic_) {
    stream_.set_command(qd);
  } else {
    joints_.set_velocity_command(qd);
  }
}

RobotCounts SimulatedRobot::counts() const {
  RobotCounts c = counts_;
  c.torque_clipping_steps = joints_.clip_counts().torque;
  c.command_rate_limited_samples =
      kinematic_ ? stream_.limited_samples() : joints_.stream().limited_samples();
  return c;
}

// the true robot's limits, not the margin the controller keeps
void SimulatedRobot::count_violations() {
  const auto q = plant_.q(), qd = plant_.qd();
  const bool velocity_limits = plant_.velocity_limits().size() == plant_.dof();
  for (int j = 0; j < plant_.dof(); ++j) {
    if (q(j) < plant_.q_min()(j) || q(j) > plant_.q_max()(j)) ++counts_.joint_limit_violations;
    if (velocity_limits && std::abs(qd(j)) > plant_.velocity_limits()(j)) {
      ++counts_.velocity_limit_violations;
    }
  }
}

double SimulatedRobot::range() {
  if (motion_.moving()) plant_.set_skin_offset(skin_offset());
  if (bead_ && !bead_->empty(Top::layer_below)) return range_with_bead();
  return plant_.spot_range(spot_diameter_);
}

// each of the spot's rays to the nearer of the scene and the bead (the rays
// taken to the skin's rest place), their mean as Plant::spot_range takes it
double SimulatedRobot::range_with_bead() {
  const Plant::SpotRays spot = plant_.spot_rays(spot_diameter_);
  const Eigen::Vector3d offset = skin_offset();
  double sum = 0.0;
  int hits = 0;
  for (int i = 0; i < spot.count; ++i) {
    double r = spot.ranges[i];
    const std::optional<BeadHit> hit = bead_->bead_ray(spot.origins[i] - offset, spot.axis,
                                                       r >= 0 ? r : max_range_, Top::layer_below);
    if (hit) r = hit->distance;
    if (r < 0) continue;
    sum += r;
    ++hits;
  }
  return hits > 0 ? sum / hits : -1.0;
}

// the motion's value at the plant's time, kept for the next call at the same time
Eigen::Vector3d SimulatedRobot::skin_offset() const {
  if (!motion_.moving()) return Eigen::Vector3d::Zero();
  if (plant_.time() != offset_time_) {
    offset_time_ = plant_.time();
    offset_ = motion_.displacement(offset_time_);
  }
  return offset_;
}

void SimulatedRobot::advance(int substeps, double gap, const std::function<void()>& after_step) {
  for (int i = 0; i < substeps; ++i) {
    if (kinematic_) {
      step_kinematic(plant_, stream_);
    } else if (payload_) {
      step_robot(plant_, joints_, *payload_);
    } else {
      step_robot(plant_, joints_);
    }
    count_violations();
    if (!encoders_.exact()) encoders_.sample(read_side());
    after_step();
    check_contact(gap);
  }
}

// Nozzle contact: the tip within its radius of the skin, or inside it, the
// tip taken to the skin's rest place (the skin only translates). The
// distance to the skin is 1-Lipschitz in the tip's position, so a tip that
// moved less than the clearance found at the last query is still clear, and
// still outside (to get in it would have crossed the skin): the answer of a
// query, without one (about one in ten steps while printing). A moving skin
// adds at most its speed bound times the time since the query to how far the
// tip moved against it. gap (the true gap at the control instant, NaN
// without a hit) decides whether contacts are checked at all.
void SimulatedRobot::check_contact(double gap) {
  if (!(std::isfinite(gap) && gap < kContactCheckGap)) {
    in_contact_ = false;
    clearance_ = 0.0;
    return;
  }
  const Eigen::Vector3d tip = plant_.tool_pose().translation();
  const double moved =
      (tip - clear_tip_).norm() + motion_.speed_bound() * (plant_.time() - clear_time_);
  if (!in_contact_ && moved < clearance_) return;
  double clearance = 0.0;
  const bool touching = touches(tip - skin_offset(), clearance);
  if (touching && !in_contact_) ++counts_.nozzle_contacts;
  in_contact_ = touching;
  clear_tip_ = tip;
  clear_time_ = plant_.time();
  clearance_ = clearance;
}

// the tip (the skin's rest place) against the skin, or skin plus bead in
// layers (deposit/skin_and_bead.hpp); clearance: how far it can move and stay clear
bool SimulatedRobot::touches(const Eigen::Vector3d& at_rest, double& clearance) const {
  if (bead_ && !bead_->empty(Top::layer_below)) {
    const NozzleContact c =
        nozzle_contact(truth_, *bead_, Top::layer_below, at_rest, kNozzleRadius);
    clearance = c.clearance;
    return c.touching;
  }
  const SurfaceHit c = truth_.closest(at_rest);
  const bool touching = c.distance < kNozzleRadius || behind(c, at_rest);
  clearance = touching ? 0.0 : c.distance - kNozzleRadius;
  return touching;
}

}  // namespace ppfc::app
