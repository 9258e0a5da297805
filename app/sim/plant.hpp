#pragma once

// The simulated Panda: MuJoCo's rigid-body dynamics of the scene at 1 kHz,
// driven by joint torques, with Gaz et al.'s joint friction applied through
// qfrc_applied. Between steps the data holds the state's positions,
// velocities, mass matrix and bias forces (mj_step1 is done, or on an
// elastic model the parts of it sim/elastic_step.cpp needs), so the joint
// controller reads the bias forces of the state it acts on.
//
// MuJoCo's sensor stage and the geoms' poses are left out of the physics
// steps (the dynamics reads neither; plant.cpp): a rangefinder
// ray costs about 1 ms on a 30k-face skin mesh, far too much at 1 kHz.
// range() casts the rangefinder's ray on demand instead, once per state, at
// whatever rate the app samples the sensor: MuJoCo's mj_ray, geom by geom,
// skipping the static meshes (the skin's tiles) whose bounding box the ray
// misses or enters beyond the nearest hit found (they are tested nearest box
// first), and each mesh's faces the ray passes far from (sim/mesh_rays.hpp),
// so the same reading at a fraction of the cost.
//
// Each axis is a motor hinge, driven by its motor, and when the joint is
// series-elastic (sim/elastic_joints.hpp) the link hinge after it. q() and
// qd() are the link side (the rigid joint's angle when rigid), motor_q() and
// motor_qd() the motor side (the same as q when rigid); the motor's torque,
// its friction and the robot's model of itself (mass_matrix(),
// bias_forces()) belong to the motor side.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <utility>
#include <vector>

#include "sim/friction.hpp"
#include "sim/mesh_rays.hpp"
#include "sim/mujoco_handles.hpp"

namespace ppfc::app {

class Plant {
 public:
  // The model's joints must all be hinges, each driven by a motor (gear 1,
  // limited ctrlrange) in joint order, or the link side of the hinge before
  // it (the next joint of its body, on its axis and anchor, unlimited and
  // undriven); the site "nozzle" and the rangefinder sensor "range". Throws
  // ppfc::Error otherwise.
  //
  // rigid_arm, for a series-elastic model: the same scene with rigid joints
  // and without the skin (the same bodies, sites, rangefinder and robot
  // errors), whose dynamics at the link angles give the two-hinge model's
  // mass matrix and bias forces, and its poses, at a rigid arm's cost
  // (sim/elastic_step.cpp); ignored on a rigid model. Throws ppfc::Error
  // when its bodies, joints or sites are not the model's.
  explicit Plant(ModelPtr model, GazFriction friction = panda_friction(),
                 ModelPtr rigid_arm = nullptr);

  // the axes (the motors)
  int dof() const { return dof_; }
  // whether an axis has a link hinge, and each axis's spring (0 when rigid)
  bool elastic() const { return elastic_; }
  // the motor hinges' dof addresses, in axis order (the joints' own when rigid)
  const std::vector<int>& motor_dofs() const { return motor_dof_; }
  const Eigen::VectorXd& stiffness() const { return stiffness_; }

  // the link side at q moving at qd (or 0), time = 0, then mj_forward; an
  // elastic axis's motor side at q minus the spring's deflection that holds
  // the link against gravity at q (the motor at the link's velocity), so
  // that at rest both sides are in static equilibrium
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q);
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& qd);
  // qpos, qvel and time set directly (a kinematic plant), then mj_forward;
  // throws ppfc::Error on an elastic model (a kinematic robot has rigid joints)
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& qd, double time);
  // one physics step with motor torques tau (clamped by MuJoCo to the
  // ctrlrange) and, when enabled, the friction torque -tau_f(motor_qd)
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau);

  void set_friction_enabled(bool enabled) { friction_enabled_ = enabled; }
  bool friction_enabled() const { return friction_enabled_; }
  const GazFriction& friction() const { return friction_; }

  // the link side: motor angle plus deflection (rad, rad/s)
  Eigen::Map<const Eigen::VectorXd> q() const { return {elastic_ ? q_.data() : data_->qpos, dof_}; }
  Eigen::Map<const Eigen::VectorXd> qd() const {
    return {elastic_ ? qd_.data() : data_->qvel, dof_};
  }
  // the motor side
  Eigen::Map<const Eigen::VectorXd> motor_q() const {
    return {elastic_ ? motor_q_.data() : data_->qpos, dof_};
  }
  Eigen::Map<const Eigen::VectorXd> motor_qd() const {
    return {elastic_ ? motor_qd_.data() : data_->qvel, dof_};
  }
  // gravity and Coriolis/centrifugal torques (qfrc_bias) at the current
  // state, on the motor hinges: the rigid arm's at the link side's state
  Eigen::Map<const Eigen::VectorXd> bias_forces() const {
    return {elastic_ ? bias_.data() : data_->qfrc_bias, dof_};
  }
  // the joint-space inertia M(q) at the current state, armature included; on
  // an elastic model the motor hinges' block: the rigid arm's inertia at the
  // link angles plus the motors' (sim/elastic_joints.hpp)
  const Eigen::MatrixXd& mass_matrix() const { return mass_; }
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  // nozzle tip (the URDF's tool frame) and rangefinder site in the world
  Eigen::Isometry3d tool_pose() const { return site_pose(tool_site_); }
  Eigen::Isometry3d rangefinder_pose() const { return site_pose(rangefinder_site_); }
  // the rangefinder's sensordata: distance along its site's +z to the
  // nearest geom not on the site's body, -1 without a hit; what MuJoCo's
  // mj_sensorPos gives, evaluated on the first call after a step or reset.
  // Hits farther than the range limit (m; none by default) count as none,
  // and the skin's tiles beyond it are not tested.
  double range();
  void set_range_limit(double metres);
  // a spot of this diameter (m) instead of one ray: the mean range of
  // kSpotRays rays parallel to the sensor's axis, evenly spaced on a ring of
  // radius diameter / (2 sqrt 2) around it, which is the spot's mean over
  // any quadratic surface (three rays already average x^2, y^2 and xy over
  // the ring as the disk does); rays that miss are left out, -1 when all
  // do. 0 gives range().
  static constexpr int kSpotRays = 3;
  double spot_range(double diameter);
  // the rays spot_range averages: their origins (world), the axis and each
  // one's range (-1: no hit); one ray, the site's, for a diameter of 0
  struct SpotRays {
    std::array<Eigen::Vector3d, kSpotRays> origins;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    std::array<double, kSpotRays> ranges{};
    int count = 0;
  };
  SpotRays spot_rays(double diameter);

  // The patient's motion (surface/skin_motion.hpp): the skin body, a mocap
  // body (load_scene with SceneLayout::movable_skin), moved by offset (m,
  // world frame) from where the scene put it. Rays, the renderer and the
  // next reset() see it there; the arm's dynamics never depend on it.
  // Throws ppfc::Error when the scene's skin is static.
  void set_skin_offset(const Eigen::Vector3d& offset);
  const Eigen::Vector3d& skin_offset() const { return skin_offset_; }

  // from the model: joint ranges, the motors' ctrlrange, and the custom
  // numerics joint_velocity_limit, joint_acceleration_limit, joint_jerk_limit
  // and torque_rate_limit (empty / 0 if absent), and the joints' viscous
  // damping; all of the motor hinges
  const Eigen::VectorXd& q_min() const { return q_min_; }
  const Eigen::VectorXd& q_max() const { return q_max_; }
  const Eigen::VectorXd& torque_limits() const { return torque_limits_; }
  const Eigen::VectorXd& velocity_limits() const { return velocity_limits_; }
  const Eigen::VectorXd& acceleration_limits() const { return acceleration_limits_; }
  const Eigen::VectorXd& jerk_limits() const { return jerk_limits_; }
  const Eigen::VectorXd& viscous_damping() const { return viscous_damping_; }  // Nm s/rad
  double torque_rate_limit() const { return torque_rate_limit_; }

  // false once MuJoCo reported a bad qpos/qvel/qacc (it then resets the data)
  bool healthy() const;

  // the arm's kinematics at the link side, where the plant's poses come
  // from: the rigid arm given to an elastic model, else the model itself;
  // and the dofs of the axes in it
  const mjModel* arm_model() const { return arm_model_ ? arm_model_.get() : model_.get(); }
  const mjData* arm_data() const { return arm_data_ ? arm_data_.get() : data_.get(); }
  const std::vector<int>& arm_dofs() const { return arm_model_ ? arm_dofs_ : motor_dof_; }

  // for the renderer and tests; change the state through reset() or set_state() only.
  // After step() the geoms' poses are those of the last reset(), set_state() or range(),
  // and after set_skin_offset() the skin's tiles are where it put them once range() tested
  // them (the others where they were).
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* data() { return data_.get(); }

 private:
  Eigen::Isometry3d site_pose(int site) const;
  void find_axes();
  void read_limits();
  void place_elastic_state(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd);
  void read_state();

  ModelPtr model_;
  DataPtr data_;
  int dof_ = 0;
  // per axis, its motor hinge's dof and its link hinge's (-1: rigid); every
  // joint is a hinge, so a dof is also its joint's qpos address
  std::vector<int> motor_dof_, link_dof_;
  bool elastic_ = false;
  Eigen::VectorXd stiffness_;
  // an elastic model's state per axis, gathered by read_state()
  Eigen::VectorXd q_, qd_, motor_q_, motor_qd_, bias_;
  Eigen::MatrixXd full_mass_;  // all dofs, from qM or the rigid arm's
  Eigen::VectorXd full_bias_;  // all dofs, from qfrc_bias or the rigid arm's
  // the rigid arm (elastic_step.cpp): its model and data at the link side
  ModelPtr arm_model_;
  DataPtr arm_data_;
  std::vector<int> arm_dofs_;
  Eigen::MatrixXd arm_mass_;
  void attach_rigid_arm(ModelPtr rigid_arm);
  void forward_rigid_arm();
  int tool_site_ = -1, rangefinder_site_ = -1, range_adr_ = -1;
  double range_cutoff_ = 0.0;
  double range_limit_ = mjMAXVAL;
  GazFriction friction_;
  bool friction_enabled_ = true;
  Eigen::VectorXd tau_f_;  // scratch
  Eigen::MatrixXd mass_;   // from qM after each mj_step1 / mj_forward
  Eigen::VectorXd q_min_, q_max_, torque_limits_, velocity_limits_, acceleration_limits_,
      jerk_limits_, viscous_damping_;
  double torque_rate_limit_ = 0.0;
  bool range_current_ = false;
  bool geoms_current_ = false;     // geom_xpos/xmat of the state (plant.cpp)
  std::vector<int> moving_geoms_;  // on bodies not welded to the world
  // the geoms mj_ray would test for the rangefinder, and the world bounding
  // boxes of the static meshes among them (plant_rays.cpp): a hierarchy over
  // the skin's (which move with set_skin_offset) and one over the others
  struct RayGeom {
    int id = -1;
    bool boxed = false;
    bool on_skin = false;  // moves with set_skin_offset (its box too)
    int skin = -1;         // then its index in skin_geoms_
    Eigen::AlignedBox3d box;
  };
  std::vector<RayGeom> ray_geoms_;
  std::vector<int> unboxed_;  // in ray_geoms_
  std::vector<int> skin_boxed_, still_boxed_;
  BoxTree skin_boxes_, still_boxes_;  // over them, at the last reset
  MeshRays mesh_rays_;                // mj_rayMesh's answers from the faces near the ray
  // scratch of boxed_geoms: the boxes a ray meets, (entry, index in ray_geoms_)
  mutable std::vector<std::pair<double, int>> met_boxes_;
  // plant_rays.cpp
  void find_ray_geoms();
  void place_ray_boxes();
  void place_geoms();
  double ray_hit(int geom, const mjtNum* origin, const mjtNum* direction, double limit) const;
  double cast_range(const mjtNum* origin, const mjtNum* direction) const;
  template <class Visit>
  void boxed_geoms(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double grow,
                   Visit&& visit) const;
  std::array<double, kSpotRays> cast_spot(const Eigen::Vector3d& centre, double radius,
                                          const std::array<Eigen::Vector3d, kSpotRays>& origins,
                                          const Eigen::Vector3d& direction) const;
  // the movable skin: its body and mocap ids, its rest place, its geoms'
  // positions at the last reset and the skin offset then
  int skin_body_ = -1, skin_mocap_ = -1;
  Eigen::Vector3d skin_rest_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d skin_offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d reset_offset_ = Eigen::Vector3d::Zero();
  std::vector<int> skin_geoms_;
  Eigen::Matrix3Xd skin_geom_reset_pos_;
  // the skin's geoms are placed when a ray needs them: each one's stamp is
  // skin_stamp_ when it is where the current offset puts it
  unsigned skin_stamp_ = 0;
  mutable std::vector<unsigned> skin_geom_stamp_;
  void place_skin_geom(int skin) const;
  // an elastic model's physics step (elastic_step.cpp): the two-hinge model's
  // Euler step without MuJoCo's sparse factorisations, while no constraint acts
  bool implicit_step_ = false;
  bool mujoco_current_ = true;  // mjData holds all of mj_step1's results
  Eigen::MatrixXd implicit_;    // M + h D
  Eigen::VectorXd force_;       // then qacc
  bool implicit_step_applies() const;
  bool limit_reached() const;
  bool step_implicit_elastic();
  // the model's geom count set to 0 for the scope of one physics step
  struct GeomsHidden {
    explicit GeomsHidden(mjModel* m);
    ~GeomsHidden();
    GeomsHidden(const GeomsHidden&) = delete;
    GeomsHidden& operator=(const GeomsHidden&) = delete;
    mjModel* model;
    int ngeom;
  };
};

}  // namespace ppfc::app
