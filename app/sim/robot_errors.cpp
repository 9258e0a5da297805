#include "sim/robot_errors.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "ppfc/error.hpp"
#include "sim/joint_controller.hpp"
#include "sim/mujoco_handles.hpp"
#include "sim/plant.hpp"

namespace ppfc::app {

namespace {

// the print head with the payload: mass, centre and inertia of the two, the
// inertia diagonalised into MuJoCo's principal frame
void add_payload(mjModel& m, int body, double mass, const Eigen::Vector3d& at) {
  const double m0 = m.body_mass[body];
  const Eigen::Vector3d c0 = Eigen::Map<const Eigen::Vector3d>(m.body_ipos + 3 * body);
  const double* q = m.body_iquat + 4 * body;
  const Eigen::Matrix3d frame = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  const Eigen::Matrix3d i0 =
      frame * Eigen::Map<const Eigen::Vector3d>(m.body_inertia + 3 * body).asDiagonal() *
      frame.transpose();
  const double total = m0 + mass;
  const Eigen::Vector3d c = (m0 * c0 + mass * at) / total;
  // the parallel axis theorem for each part about the new centre
  const auto shifted = [](double mass_of, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass_of *
                           (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d inertia = i0 + shifted(m0, c0 - c) + shifted(mass, at - c);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1;
  const Eigen::Quaterniond principal(axes);
  m.body_mass[body] = total;
  Eigen::Map<Eigen::Vector3d>(m.body_ipos + 3 * body) = c;
  Eigen::Map<Eigen::Vector3d>(m.body_inertia + 3 * body) = eig.eigenvalues();
  const double principal_quat[4] = {principal.w(), principal.x(), principal.y(), principal.z()};
  for (int k = 0; k < 4; ++k) m.body_iquat[4 * body + k] = principal_quat[k];
  m.body_sameframe[body] = 0;
}

}  // namespace

bool RobotErrors::kinematic() const {
  if (joint_offset.size() > 0 && !joint_offset.isZero(0.0)) return true;
  for (const Eigen::Vector3d& o : link_offset) {
    if (!o.isZero(0.0)) return true;
  }
  for (const Eigen::Matrix3d& r : link_rotation) {
    if (r != Eigen::Matrix3d::Identity()) return true;
  }
  return false;
}

void apply_robot_errors(mjModel& m, const std::vector<int>& bodies, int payload_body,
                        const RobotErrors& e) {
  if (!e.any()) return;
  for (std::size_t j = 0; j < bodies.size() && j < e.link_offset.size(); ++j) {
    const int b = bodies[j];
    Eigen::Map<Eigen::Vector3d>(m.body_pos + 3 * b) += e.link_offset[j];
    double* q = m.body_quat + 4 * b;
    const Eigen::Quaterniond turned =
        (Eigen::Quaterniond(q[0], q[1], q[2], q[3]) * Eigen::Quaterniond(e.link_rotation[j]))
            .normalized();
    q[0] = turned.w();
    q[1] = turned.x();
    q[2] = turned.y();
    q[3] = turned.z();
    // a turned frame: the general (not the simple) path for its mass matrix
    m.body_simple[b] = 0;
  }
  for (int d = 0; d < m.nv; ++d) m.dof_simplenum[d] = 0;
  if (e.payload_mass > 0) add_payload(m, payload_body, e.payload_mass, e.payload_com);
  DataPtr data = make_data(&m);
  mj_setConst(&m, data.get());
}

UnknownPayload::UnknownPayload(double mass, const Eigen::Vector3d& at, int body)
    : mass_(mass), at_(at), body_(body) {}

void UnknownPayload::update(const Plant& plant) {
  // the arm's kinematics at the link side (the rigid arm's, on an elastic plant)
  const mjModel* m = plant.arm_model();
  const mjData* d = plant.arm_data();
  // the point in the world, where the state's kinematics put the body
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d->xmat +
                                                                                9 * body_);
  const Eigen::Vector3d point =
      Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body_) + rotation * at_;
  jac_.resize(3, m->nv);
  mj_jac(m, d, jac_.data(), nullptr, point.data(), body_);
  const std::vector<int>& dofs = plant.arm_dofs();
  jac_motors_.resize(3, static_cast<Eigen::Index>(dofs.size()));
  for (std::size_t j = 0; j < dofs.size(); ++j) {
    jac_motors_.col(static_cast<Eigen::Index>(j)) = jac_.col(dofs[j]);
  }
  const Eigen::Vector3d weight = -mass_ * Eigen::Map<const Eigen::Vector3d>(m->opt.gravity);
  bias_ = plant.bias_forces() - jac_motors_.transpose() * weight;
  mass_matrix_ = plant.mass_matrix() - mass_ * jac_motors_.transpose() * jac_motors_;
}

void step_robot(Plant& plant, JointController& controller, UnknownPayload& payload) {
  payload.update(plant);
  plant.step(
      controller.update(plant.motor_q(), plant.motor_qd(), payload.bias(), payload.mass_matrix()));
}

}  // namespace ppfc::app
