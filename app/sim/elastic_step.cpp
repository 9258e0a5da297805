// The physics step of a series-elastic plant (sim/elastic_joints.hpp),
// MuJoCo 2.2's Euler step of the two-hinge model with the work its model
// does not need left out (the rest of the plant: plant.cpp).
//
// mj_step2 then mj_step1 on the 14 hinges cost about 1.8 times a rigid
// arm's step, most of it in MuJoCo's sparse factorisations of the two-hinge
// mass matrix (mj_factorM, and mj_factorI for the implicit damping), whose
// chain of 14 dofs makes them dense. Here the same equations, in the same
// order: the motors' torques (clamped to ctrlrange), the springs and
// dampers (mj_passive), the bias forces of the last state, then
//
//   (M + h D) qacc = qfrc_passive - qfrc_bias + qfrc_applied + qfrc_actuator,
//   qvel += h qacc,  qpos += h qvel,
//
// M the mass matrix with the armature, D the dofs' damping, solved by one
// dense Cholesky factorisation; then the new state's positions (bodies,
// sites), its mass matrix and its bias forces (mj_kinematics, mj_comPos,
// mj_crb, mj_comVel, mj_rne). The results differ from MuJoCo's own step in
// rounding only. A step that a constraint would act on (a motor hinge at its
// limit) or whose controls or accelerations MuJoCo would flag as bad is
// MuJoCo's own, mj_step2 and mj_step1.

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "ppfc/error.hpp"
#include "sim/plant.hpp"

namespace ppfc::app {

// the model has only what step_implicit_elastic computes: hinges, the
// motors of sim/elastic_joints.hpp (fixed gain, no force limit), joint
// limits as its only constraints, passive forces of joint springs and
// dampers only, Euler integration
bool Plant::implicit_step_applies() const {
  const mjModel* m = model_.get();
  if (!elastic_ || m->opt.integrator != mjINT_EULER || m->na != 0 || m->neq != 0 ||
      m->ntendon != 0 || m->opt.viscosity > 0 || m->opt.density > 0 || mjENABLED(mjENBL_FWDINV) ||
      !mjDISABLED(mjDSBL_CONTACT) ||
      (m->opt.disableflags & (mjDSBL_PASSIVE | mjDSBL_ACTUATION | mjDSBL_CLAMPCTRL | mjDSBL_LIMIT |
                              mjDSBL_CONSTRAINT)) != 0) {
    return false;
  }
  for (int i = 0; i < m->nv; ++i) {
    if (m->dof_frictionloss[i] > 0) return false;
  }
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_gaintype[a] != mjGAIN_FIXED || m->actuator_forcelimited[a]) return false;
  }
  return true;
}

// a limited hinge within its margin of a limit: MuJoCo would add a constraint
bool Plant::limit_reached() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  for (int j = 0; j < m->njnt; ++j) {
    if (!m->jnt_limited[j]) continue;
    const double q = d->qpos[m->jnt_qposadr[j]], margin = m->jnt_margin[j];
    if (q - m->jnt_range[2 * j] < margin || m->jnt_range[2 * j + 1] - q < margin) return true;
  }
  return false;
}

// one step from the last state (its mass matrix and bias forces computed);
// false, the state untouched, where MuJoCo's own step must take it
bool Plant::step_implicit_elastic() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const int nv = m->nv;
  const double h = m->opt.timestep;
  if (limit_reached()) return false;
  // mj_fwdActuation: ctrl clamped to ctrlrange, force = gain ctrl on the motor's hinge
  force_.setZero();
  for (int a = 0; a < m->nu; ++a) {
    const double ctrl =
        mju_clip(d->ctrl[a], m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    if (mju_isBad(ctrl)) return false;
    force_(m->actuator_trnid[2 * a]) += m->actuator_gainprm[mjNGAIN * a] * ctrl;
  }
  // mj_passive's springs and dampers, then mj_fwdAcceleration's sum
  for (int i = 0; i < nv; ++i) {
    const double passive =
        -m->jnt_stiffness[i] * (d->qpos[i] - m->qpos_spring[i]) - m->dof_damping[i] * d->qvel[i];
    force_(i) += passive - full_bias_(i) + d->qfrc_applied[i];
  }
  // mj_EulerSkip: (M + h D) qacc = force
  implicit_ = full_mass_;
  for (int i = 0; i < nv; ++i) implicit_(i, i) += h * m->dof_damping[i];
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> factor(implicit_);
  factor.solveInPlace(force_);
  const Eigen::VectorXd& qacc = force_;
  for (int i = 0; i < nv; ++i) {
    if (mju_isBad(qacc(i))) return false;
  }
  // mj_advance: velocities, then positions from them, then time
  for (int i = 0; i < nv; ++i) {
    d->qvel[i] += h * qacc(i);
    d->qpos[i] += h * d->qvel[i];
  }
  d->time += h;
  // mj_step1's checks, then what the next step and the app read of the new
  // state (read_state() has the rigid arm's)
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  if (!arm_model_) {
    const GeomsHidden hidden(model_.get());
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 0, d->qfrc_bias);
  }
  return true;
}

// The rigid arm: the model's bodies, one hinge per axis where the model has
// the motor's (and the link's), the same sites. Both hinges of an axis turn
// the same bodies about the same axis, so at the link angles q the rigid
// arm's inertia M_r(q) is every block of the two-hinge mass matrix between
// the hinges of two axes, and its bias forces are both hinges'
// (sim/elastic_joints.hpp); the armature is each hinge's own, on the diagonal.
void Plant::attach_rigid_arm(ModelPtr rigid_arm) {
  const mjModel* m = model_.get();
  const mjModel* r = rigid_arm.get();
  const auto refuse = [](const std::string& what) {
    throw Error("plant: the rigid arm given for the elastic model differs: " + what);
  };
  if (r->nv != dof_ || r->njnt != dof_ || r->nsite != m->nsite) refuse("joints or sites");
  if (r->nbody != m->nbody - (skin_body_ >= 0 ? 1 : 0)) refuse("bodies");
  const auto same = [](const mjtNum* a, const mjtNum* b, int n) {
    for (int i = 0; i < n; ++i) {
      if (std::abs(a[i] - b[i]) > 1e-12 * std::max(1.0, std::abs(a[i]))) return false;
    }
    return true;
  };
  for (int b = 0; b < r->nbody; ++b) {
    if (r->body_parentid[b] != m->body_parentid[b] || r->body_mass[b] != m->body_mass[b] ||
        !same(r->body_pos + 3 * b, m->body_pos + 3 * b, 3) ||
        !same(r->body_quat + 4 * b, m->body_quat + 4 * b, 4) ||
        !same(r->body_ipos + 3 * b, m->body_ipos + 3 * b, 3) ||
        !same(r->body_inertia + 3 * b, m->body_inertia + 3 * b, 3)) {
      refuse("body " + std::to_string(b));
    }
  }
  for (int a = 0; a < dof_; ++a) {
    const int j = motor_dof_[a];
    if (r->jnt_bodyid[a] != m->jnt_bodyid[j] ||
        !same(r->jnt_axis + 3 * a, m->jnt_axis + 3 * j, 3) ||
        !same(r->jnt_pos + 3 * a, m->jnt_pos + 3 * j, 3)) {
      refuse("joint " + std::to_string(a + 1));
    }
  }
  for (int s = 0; s < r->nsite; ++s) {
    if (r->site_bodyid[s] != m->site_bodyid[s] ||
        !same(r->site_pos + 3 * s, m->site_pos + 3 * s, 3) ||
        !same(r->site_quat + 4 * s, m->site_quat + 4 * s, 4)) {
      refuse("site " + std::to_string(s));
    }
  }
  arm_model_ = std::move(rigid_arm);
  arm_model_->opt.disableflags |= mjDSBL_SENSOR;
  arm_data_ = make_data(arm_model_.get());
  arm_dofs_.resize(static_cast<std::size_t>(dof_));
  for (int a = 0; a < dof_; ++a) arm_dofs_[static_cast<std::size_t>(a)] = a;
  arm_mass_ = Eigen::MatrixXd::Zero(dof_, dof_);
}

// the rigid arm at the link side's state: its poses, then the two-hinge
// model's mass matrix and bias forces from its own
void Plant::forward_rigid_arm() {
  const mjModel* r = arm_model_.get();
  mjData* rd = arm_data_.get();
  for (int a = 0; a < dof_; ++a) {
    rd->qpos[a] = q_(a);
    rd->qvel[a] = qd_(a);
  }
  {
    const GeomsHidden hidden(arm_model_.get());
    mj_kinematics(r, rd);
    mj_comPos(r, rd);
    mj_crb(r, rd);
    mj_comVel(r, rd);
    mj_rne(r, rd, 0, rd->qfrc_bias);
  }
  mj_fullM(r, arm_mass_.data(), rd->qM);
  const mjModel* m = model_.get();
  for (int a = 0; a < dof_; ++a) {
    const int dofs_a[2] = {motor_dof_[a], link_dof_[a]};
    for (int b = 0; b < dof_; ++b) {
      const double rigid = arm_mass_(a, b) - (a == b ? r->dof_armature[a] : 0.0);
      const int dofs_b[2] = {motor_dof_[b], link_dof_[b]};
      for (int i : dofs_a) {
        if (i < 0) continue;
        for (int j : dofs_b) {
          if (j >= 0) full_mass_(i, j) = rigid + (i == j ? m->dof_armature[i] : 0.0);
        }
      }
    }
    for (int i : dofs_a) {
      if (i >= 0) full_bias_(i) = rd->qfrc_bias[a];
    }
  }
}

}  // namespace ppfc::app
