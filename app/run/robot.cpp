#include "run/robot.hpp"

#include <cmath>

#include "common/random.hpp"
#include "ppfc/error.hpp"
#include "run/rangefinder.hpp"
#include "sim/robot_errors.hpp"
#include "sim/scene.hpp"
#include "surface/mesh_io.hpp"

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

// the scene's model with the scenario's elasticity (or rigid joints),
// physics step and errors
ModelPtr robot_scene(const Scenario& s, const std::string& skin_stl, SceneLayout layout,
                     const RobotErrors& errors, bool elastic = true) {
  const ElasticitySection& e = s.elasticity;
  if (elastic) layout.elasticity = {e.stiffness_nm_rad, e.damping_nms_rad, e.motor_inertia_kgm2};
  ModelPtr model = load_scene(s.robot.mjcf, skin_stl, layout);
  model->opt.timestep = s.sim.timestep_ms * 1e-3;
  apply_plant_errors(*model, errors);
  return model;
}

// the scene: the true skin (a mocap body when the patient moves), the
// rangefinder on its mount in the tool frame, the joints' elasticity, the
// scenario's physics step, the robot's own errors
Plant make_plant(const World& w) {
  const Scenario& s = w.scenario;
  // series-elastic joints: their dynamics from the rigid arm (sim/elastic_step.cpp)
  const SceneLayout layout = scene_layout(w);
  JointElasticity elasticity{s.elasticity.stiffness_nm_rad, {}, {}};
  ModelPtr rigid_arm =
      elasticity.rigid() ? nullptr : robot_scene(s, "", layout, w.robot_errors, false);
  Plant plant(robot_scene(s, to_binary_stl(w.true_skin), layout, w.robot_errors), panda_friction(),
              std::move(rigid_arm));
  if (plant.dof() != w.model.dof()) {
    throw Error(s.robot.mjcf + ": the plant has " + std::to_string(plant.dof()) +
                " joints, the chain of " + s.robot.urdf + " " + std::to_string(w.model.dof()));
  }
  plant.set_friction_enabled(s.sim.friction);
  // farther than the sensor's maximum range is out of range whatever it hits
  // (RangefinderModel), so the ray need not look beyond it
  plant.set_range_limit(s.rangefinder.max_range_mm * 1e-3);
  // the plant where the controller reads q_start: its angles are the reading plus the offsets
  plant.reset(w.q_start + w.robot_errors.joint_offset);
  return plant;
}

}  // namespace

SceneLayout scene_layout(const World& w) {
  const RangefinderSection& r = w.scenario.rangefinder;
  SceneLayout layout;
  layout.movable_skin = w.skin_motion.moving();
  layout.rangefinder_offset =
      Eigen::Vector3d(r.offset_mm[0], r.offset_mm[1], r.offset_mm[2]) * 1e-3;
  layout.rangefinder_direction = beam_direction(r);
  return layout;
}

bool robot_differs(const Scenario& s, const RobotErrors& errors) {
  if (errors.kinematic()) return true;
  for (double k : s.elasticity.stiffness_nm_rad) {
    if (k > 0) return true;
  }
  return false;
}

Eigen::Isometry3d robot_belief(const Scenario& s, const RobotModel& model,
                               const RobotErrors& errors, const Eigen::VectorXd& q) {
  Plant plant(robot_scene(s, "", SceneLayout{}, errors));
  plant.reset(q + errors.joint_offset);
  // what the controller reads there, through its own kinematics
  const Eigen::VectorXd read =
      (s.elasticity.measured == MeasuredSide::motor ? Eigen::VectorXd(plant.motor_q())
                                                    : Eigen::VectorXd(plant.q())) -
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
      motion_(w.skin_motion),
      spot_diameter_(w.scenario.rangefinder.spot_diameter_mm * 1e-3),
      plant_(make_plant(w)),
      kinematic_(w.scenario.sim.plant == PlantKind::kinematic),
      joints_(joint_controller_config(
          plant_, w.scenario.sim.joint_bandwidth_hz, w.scenario.sim.joint_damping_ratio,
          w.scenario.controller.dt_ms * 1e-3, w.scenario.sim.command_latency_ms * 1e-3,
          w.scenario.sim.friction_compensation)),
      stream_(plant_.dof(), joints_.config().stream),
      encoders_(w.scenario.encoder, w.robot_errors.joint_offset, plant_.timestep(),
                derive_seed(w.scenario.seed, 6)),
      measures_motor_(w.scenario.elasticity.measured == MeasuredSide::motor) {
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

long SimulatedRobot::rate_limited_samples() const {
  return kinematic_ ? stream_.limited_samples() : joints_.stream().limited_samples();
}

// the true robot's limits, not the margin the controller keeps
void SimulatedRobot::count_violations(RunMetrics& m) {
  const auto q = plant_.q(), qd = plant_.qd();
  const bool velocity_limits = plant_.velocity_limits().size() == plant_.dof();
  for (int j = 0; j < plant_.dof(); ++j) {
    if (q(j) < plant_.q_min()(j) || q(j) > plant_.q_max()(j)) ++m.joint_limit_violations;
    if (velocity_limits && std::abs(qd(j)) > plant_.velocity_limits()(j)) {
      ++m.velocity_limit_violations;
    }
  }
}

double SimulatedRobot::range() {
  if (motion_.moving()) plant_.set_skin_offset(skin_offset());
  return plant_.spot_range(spot_diameter_);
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

void SimulatedRobot::advance(int substeps, double gap, RunMetrics& m,
                             const std::function<void()>& after_step) {
  for (int i = 0; i < substeps; ++i) {
    if (kinematic_) {
      step_kinematic(plant_, stream_);
    } else if (payload_) {
      step_robot(plant_, joints_, *payload_);
    } else {
      step_robot(plant_, joints_);
    }
    count_violations(m);
    if (!encoders_.exact()) encoders_.sample(read_side());
    after_step();
    // nozzle contact: the tip within its radius of the skin, or inside it,
    // the tip taken to the skin's rest place (the skin only translates).
    // The distance to the skin is 1-Lipschitz in the tip's position, so a tip
    // that moved less than the clearance found at the last query is still
    // clear, and still outside (to get in it would have crossed the skin):
    // the answer of a query, without one (about one in ten steps while
    // printing). A moving skin adds at most its speed bound times the time
    // since the query to how far the tip moved against it.
    if (std::isfinite(gap) && gap < kContactCheckGap) {
      const Eigen::Vector3d tip = plant_.tool_pose().translation();
      const double moved =
          (tip - clear_tip_).norm() + motion_.speed_bound() * (plant_.time() - clear_time_);
      if (in_contact_ || !(moved < clearance_)) {
        const Eigen::Vector3d at_rest = tip - skin_offset();
        const SurfaceHit c = truth_.closest(at_rest);
        const bool touching = c.distance < kNozzleRadius || c.normal.dot(at_rest - c.point) < 0;
        if (touching && !in_contact_) ++m.nozzle_contacts;
        in_contact_ = touching;
        clear_tip_ = tip;
        clear_time_ = plant_.time();
        clearance_ = touching ? 0.0 : c.distance - kNozzleRadius;
      }
    } else {
      in_contact_ = false;
      clearance_ = 0.0;
    }
  }
}

}  // namespace ppfc::app
