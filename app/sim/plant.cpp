#include "sim/plant.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "ppfc/error.hpp"
#include "sim/scene.hpp"

namespace ppfc::app {
namespace {

int find(const mjModel* m, mjtObj type, const char* name, const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw Error(std::string("plant model has no ") + what + " '" + name + "'");
  return id;
}

}  // namespace

Plant::Plant(ModelPtr model, GazFriction friction, ModelPtr rigid_arm)
    : model_(std::move(model)), friction_(std::move(friction)) {
  if (!model_) throw Error("plant needs a model");
  const mjModel* m = model_.get();
  find_axes();
  if (friction_.a.size() != dof_ || friction_.alpha.size() != dof_ ||
      friction_.phi.size() != dof_) {
    throw Error("plant: friction parameters for " + std::to_string(friction_.a.size()) +
                " joints, model has " + std::to_string(dof_));
  }
  tool_site_ = find(m, mjOBJ_SITE, kToolSite, "site");
  const int sensor = find(m, mjOBJ_SENSOR, kRangefinderSensor, "sensor");
  if (m->sensor_type[sensor] != mjSENS_RANGEFINDER)
    throw Error("plant: sensor 'range' is not a rangefinder");
  range_adr_ = m->sensor_adr[sensor];
  rangefinder_site_ = m->sensor_objid[sensor];
  range_cutoff_ = m->sensor_cutoff[sensor];
  if (mjENABLED(mjENBL_SENSORNOISE) && m->sensor_noise[sensor] > 0) {
    // MuJoCo draws it from the C library's rand(), which no seed of ours fixes
    throw Error(
        "plant: the rangefinder 'range' has MuJoCo sensor noise (noise=\"" +
        std::to_string(m->sensor_noise[sensor]) +
        "\" with sensornoise enabled); set the scenario's rangefinder.noise_std_mm instead");
  }
  tau_f_ = Eigen::VectorXd::Zero(dof_);
  mass_ = Eigen::MatrixXd::Zero(dof_, dof_);
  read_limits();
  model_->opt.disableflags |= mjDSBL_SENSOR;  // range() evaluates them on demand
  // the skin, when it is a mocap body the patient's motion moves
  skin_body_ = mj_name2id(m, mjOBJ_BODY, kSkinName);
  if (skin_body_ >= 0 && m->body_mocapid[skin_body_] >= 0) {
    skin_mocap_ = m->body_mocapid[skin_body_];
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == skin_body_) skin_geoms_.push_back(g);
    }
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->body_weldid[m->geom_bodyid[g]] != 0) moving_geoms_.push_back(g);
  }
  find_ray_geoms();
  implicit_step_ = implicit_step_applies();
  if (implicit_step_) {
    implicit_ = Eigen::MatrixXd::Zero(m->nv, m->nv);
    force_ = Eigen::VectorXd::Zero(m->nv);
  }
  if (elastic_ && rigid_arm) attach_rigid_arm(std::move(rigid_arm));
  data_ = make_data(m);
  reset(Eigen::VectorXd::Zero(dof_));
}

void Plant::find_axes() {
  const mjModel* m = model_.get();
  const ModelAxes axes = model_axes(*m);
  motor_dof_ = axes.motor_dof;
  link_dof_ = axes.link_dof;
  dof_ = static_cast<int>(motor_dof_.size());
  stiffness_ = Eigen::VectorXd::Zero(dof_);
  for (int a = 0; a < dof_; ++a) {
    if (link_dof_[a] < 0) continue;
    stiffness_(a) = m->jnt_stiffness[link_dof_[a]];
    elastic_ = true;
  }
  if (elastic_) {
    q_ = qd_ = motor_q_ = motor_qd_ = bias_ = Eigen::VectorXd::Zero(dof_);
    full_mass_ = Eigen::MatrixXd::Zero(m->nv, m->nv);
    full_bias_ = Eigen::VectorXd::Zero(m->nv);
  }
}

void Plant::read_limits() {
  const mjModel* m = model_.get();
  q_min_.resize(dof_);
  q_max_.resize(dof_);
  torque_limits_.resize(dof_);
  viscous_damping_.resize(dof_);
  for (int a = 0; a < dof_; ++a) {
    const int j = motor_dof_[a];
    const bool limited = m->jnt_limited[j];
    q_min_(a) = limited ? m->jnt_range[2 * j] : -mjMAXVAL;
    q_max_(a) = limited ? m->jnt_range[2 * j + 1] : mjMAXVAL;
    torque_limits_(a) = std::min(-m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    viscous_damping_(a) = m->dof_damping[j];
  }
  // limits MJCF has no field for
  const auto per_joint = [&](const char* name) {
    const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
    if (id < 0 || m->numeric_size[id] != dof_) return Eigen::VectorXd();
    return Eigen::VectorXd(
        Eigen::Map<const Eigen::VectorXd>(m->numeric_data + m->numeric_adr[id], dof_));
  };
  velocity_limits_ = per_joint("joint_velocity_limit");
  acceleration_limits_ = per_joint("joint_acceleration_limit");
  jerk_limits_ = per_joint("joint_jerk_limit");
  const int rate = mj_name2id(m, mjOBJ_NUMERIC, "torque_rate_limit");
  if (rate >= 0 && m->numeric_size[rate] >= 1) {
    torque_rate_limit_ = m->numeric_data[m->numeric_adr[rate]];
  }
}

void Plant::reset(const Eigen::Ref<const Eigen::VectorXd>& q) {
  reset(q, Eigen::VectorXd::Zero(dof_));
}

void Plant::reset(const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd) {
  if (q.size() != dof_ || qd.size() != dof_) {
    throw Error("plant reset with " + std::to_string(q.size()) + " positions and " +
                std::to_string(qd.size()) + " velocities, model has " + std::to_string(dof_));
  }
  mj_resetData(model_.get(), data_.get());
  if (skin_mocap_ >= 0) {
    // mj_resetData put the skin at its rest place; keep its offset
    skin_rest_ = Eigen::Map<const Eigen::Vector3d>(model_->body_pos + 3 * skin_body_);
    Eigen::Map<Eigen::Vector3d> mocap(data_->mocap_pos + 3 * skin_mocap_);
    mocap = skin_rest_ + skin_offset_;
  }
  if (elastic_) {
    place_elastic_state(q, qd);
  } else {
    Eigen::Map<Eigen::VectorXd>(data_->qpos, dof_) = q;
    Eigen::Map<Eigen::VectorXd>(data_->qvel, dof_) = qd;
  }
  mj_forward(model_.get(), data_.get());
  mujoco_current_ = true;
  read_state();
  range_current_ = false;
  geoms_current_ = true;
  place_ray_boxes();
  reset_offset_ = skin_offset_;
  skin_geom_reset_pos_.resize(3, static_cast<Eigen::Index>(skin_geoms_.size()));
  for (std::size_t i = 0; i < skin_geoms_.size(); ++i) {
    skin_geom_reset_pos_.col(static_cast<Eigen::Index>(i)) =
        Eigen::Map<const Eigen::Vector3d>(data_->geom_xpos + 3 * skin_geoms_[i]);
  }
  skin_geom_stamp_.assign(skin_geoms_.size(), skin_stamp_);
}

// The static deflection: at rest the link hinge's spring holds the link
// against gravity, -k d = g(q), with g(q) the bias force of either hinge at
// the link angles q (the bodies' poses depend on th + d only), so one
// evaluation at th = q, d = 0 gives it; the motor side is then at q - d.
void Plant::place_elastic_state(const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qd) {
  mjData* d = data_.get();
  for (int a = 0; a < dof_; ++a) d->qpos[motor_dof_[a]] = q(a);
  mj_forward(model_.get(), d);
  for (int a = 0; a < dof_; ++a) {
    const int l = link_dof_[a];
    if (l < 0) continue;
    const double deflection = -d->qfrc_bias[l] / stiffness_(a);
    d->qpos[l] = deflection;
    d->qpos[motor_dof_[a]] = q(a) - deflection;
  }
  // both sides at the link's velocity: the spring's rate is zero
  for (int a = 0; a < dof_; ++a) d->qvel[motor_dof_[a]] = qd(a);
}

// the mass matrix (an elastic model's motor hinges' block) and, on an
// elastic model, its axes from its dofs, with the two-hinge model's mass
// matrix and bias forces from the rigid arm if it has one. mj_fullM writes
// row-major; M is symmetric, so the column-major matrix is the same.
void Plant::read_state() {
  const mjData* d = data_.get();
  if (!elastic_) {
    mj_fullM(model_.get(), mass_.data(), d->qM);
    return;
  }
  for (int a = 0; a < dof_; ++a) {
    const int m = motor_dof_[a], l = link_dof_[a];
    motor_q_(a) = d->qpos[m];
    motor_qd_(a) = d->qvel[m];
    q_(a) = l < 0 ? d->qpos[m] : d->qpos[m] + d->qpos[l];
    qd_(a) = l < 0 ? d->qvel[m] : d->qvel[m] + d->qvel[l];
  }
  if (arm_model_) {
    forward_rigid_arm();
  } else {
    mj_fullM(model_.get(), full_mass_.data(), d->qM);
    full_bias_ = Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, model_->nv);
  }
  for (int a = 0; a < dof_; ++a) {
    bias_(a) = full_bias_(motor_dof_[a]);
    for (int b = 0; b < dof_; ++b) mass_(a, b) = full_mass_(motor_dof_[a], motor_dof_[b]);
  }
}

// the skin only translates: its body's frames and its geoms move by the
// change of offset, from where mj_forward put them at the last reset (the
// geoms when a ray tests them)
void Plant::set_skin_offset(const Eigen::Vector3d& offset) {
  if (skin_mocap_ < 0) {
    throw Error(
        "plant: the scene's skin is static; a moving patient needs load_scene with "
        "SceneLayout::movable_skin");
  }
  if (offset == skin_offset_) return;
  mjData* d = data_.get();
  const Eigen::Vector3d shift = offset - skin_offset_;
  Eigen::Map<Eigen::Vector3d>(d->mocap_pos + 3 * skin_mocap_) = skin_rest_ + offset;
  // what mj_kinematics gives a mocap body, without a kinematics pass
  Eigen::Map<Eigen::Vector3d>(d->xpos + 3 * skin_body_) = skin_rest_ + offset;
  Eigen::Map<Eigen::Vector3d>(d->xipos + 3 * skin_body_) += shift;
  skin_offset_ = offset;
  ++skin_stamp_;  // its geoms follow when a ray needs them (place_skin_geom)
  range_current_ = false;
}

// skin geom skin_geoms_[skin] where the skin's offset puts it
void Plant::place_skin_geom(int skin) const {
  const std::size_t i = static_cast<std::size_t>(skin);
  if (skin_geom_stamp_[i] == skin_stamp_) return;
  Eigen::Map<Eigen::Vector3d>(data_->geom_xpos + 3 * skin_geoms_[i]) =
      skin_geom_reset_pos_.col(static_cast<Eigen::Index>(i)) + (skin_offset_ - reset_offset_);
  skin_geom_stamp_[i] = skin_stamp_;
}

void Plant::set_state(const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, double time) {
  if (elastic_) {
    throw Error(
        "plant: set_state is a kinematic plant's, and this model has series-elastic joints");
  }
  Eigen::Map<Eigen::VectorXd>(data_->qpos, dof_) = q;
  Eigen::Map<Eigen::VectorXd>(data_->qvel, dof_) = qd;
  data_->time = time;
  mj_forward(model_.get(), data_.get());
  mujoco_current_ = true;
  read_state();
  range_current_ = false;
  geoms_current_ = true;
}

// MuJoCo 2.2 computes every geom's pose in mj_kinematics, and has no switch
// to skip it; here, with contacts and sensors off, nothing in a step reads
// them, and they were 70 % of mj_step1 (the arm's 28 geoms and the skin's
// tiles, callgrind on the nominal run). So a physics step runs with the
// model's geom count set to 0, and range() puts the arm's geoms in place, as
// mj_kinematics does, when it needs them. test_plant's StepMatchesMjStep checks the trajectory is
// MuJoCo's own mj_step on the whole model, to the bit.
Plant::GeomsHidden::GeomsHidden(mjModel* m) : model(m), ngeom(m->ngeom) { m->ngeom = 0; }
Plant::GeomsHidden::~GeomsHidden() { model->ngeom = ngeom; }

void Plant::step(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  mjData* d = data_.get();
  Eigen::Map<Eigen::VectorXd>(d->ctrl, dof_) = tau;
  // the friction of the motor side's velocity, on the motor hinges (the link
  // hinges' entries stay 0)
  if (friction_enabled_) friction_torque(friction_, motor_qd(), tau_f_);
  for (int a = 0; a < dof_; ++a) {
    d->qfrc_applied[motor_dof_[a]] = friction_enabled_ ? -tau_f_(a) : 0.0;
  }
  // finish this step (actuation, acceleration, integration), then compute
  // positions, velocities and bias forces of the new state, without the
  // geoms' poses (GeomsHidden); an elastic model's by elastic_step.cpp
  // unless a constraint acts
  if (implicit_step_ && step_implicit_elastic()) {
    mujoco_current_ = false;
  } else {
    const GeomsHidden hidden(model_.get());
    if (!mujoco_current_) mj_step1(model_.get(), d);
    mj_step2(model_.get(), d);
    mj_step1(model_.get(), d);
    mujoco_current_ = true;
  }
  read_state();
  range_current_ = false;
  geoms_current_ = false;
}

// the arm's geoms where the state puts them (a ray may meet them); the
// world's never move from where mj_forward put them, the skin's move only
// with set_skin_offset
void Plant::place_geoms() {
  if (geoms_current_) return;
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // the bodies where the arm's kinematics put them (arm_data())
  mjData* bodies = arm_data_ ? arm_data_.get() : d;
  for (int g : moving_geoms_) {
    mj_local2Global(bodies, d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_pos + 3 * g,
                    m->geom_quat + 4 * g, m->geom_bodyid[g], m->geom_sameframe[g]);
  }
  geoms_current_ = true;
}

bool Plant::healthy() const {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_BADCTRL}) {
    if (data_->warning[w].number > 0) return false;
  }
  return true;
}

Eigen::Isometry3d Plant::site_pose(int site) const {
  const mjData* d = arm_data();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
  pose.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  return pose;
}

}  // namespace ppfc::app
