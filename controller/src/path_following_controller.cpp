#include "ppfc/path_following_controller.hpp"

#include <algorithm>
#include <cmath>

#include "ppfc/error.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/joint_command.hpp"

namespace ppfc {

const char* to_string(StepStatus status) {
  switch (status) {
    case StepStatus::ok:
      return "ok";
    case StepStatus::fallback:
      return "fallback";
    case StepStatus::stopped:
      return "stopped";
    case StepStatus::path_complete:
      return "path_complete";
  }
  return "unknown";
}

StepResult::StepResult(int dof)
    : qd_command(Eigen::VectorXd::Zero(dof)),
      qd_ppfc(Eigen::VectorXd::Zero(dof)),
      qd_ec(Eigen::VectorXd::Zero(dof)),
      u(Eigen::VectorXd::Zero(dof)),
      next_u0(Eigen::VectorXd::Zero(dof)) {}

PathFollowingController::PathFollowingController(RobotModel model, Path path,
                                                 ControllerConfig config,
                                                 std::unique_ptr<ExternalController> external)
    : config_(config),
      ocp_(std::move(model), std::move(path), config.ocp),
      external_(std::move(external)),
      solver_(ocp_, config.solver),
      input_(ocp_.dof(), ocp_.horizon()),
      kin_(ocp_.dof()),
      mu_(Eigen::VectorXd::Zero(ocp_.num_variables())),
      mu_shifted_(Eigen::VectorXd::Zero(ocp_.num_variables())),
      a_(ocp_.dof()),
      base_(Eigen::VectorXd::Zero(ocp_.dof())),
      axial_(Eigen::VectorXd::Zero(ocp_.dof())),
      result_(ocp_.dof()) {
  if (!external_) throw Error("controller: an external controller is required");
}

void PathFollowingController::reset() {
  k0_ = 0;
  mu_.setZero();
  result_.qd_ppfc.setZero();
  result_.u.setZero();
  result_.next_u0.setZero();
  solver_.clear_warm_start();
  external_->reset();
}

// warm start: the previous mu* one stage later, its last stage repeated
void PathFollowingController::shift_previous_solution() {
  const int n = ocp_.dof(), nv = ocp_.num_variables();
  mu_shifted_.head(nv - n) = mu_.tail(nv - n);
  mu_shifted_.tail(n) = mu_.tail(n);
  mu_ = mu_shifted_;
}

// safety layer: never command more than qd_max, nor a velocity that would
// leave [q_min, q_max] within one period
void PathFollowingController::limit_command(const Eigen::Ref<const Eigen::VectorXd>& q) {
  const bool scaled = scale_to_velocity_limits(ocp_.model(), 1.0, result_.qd_command);
  const bool clipped =
      clip_to_position_limits(ocp_.model(), q, ocp_.config().dt, result_.qd_command);
  result_.command_limited = scaled || clipped;
}

// the u_0 of the next OCP; base_ holds the velocity (b) integrated from
void PathFollowingController::set_next_u0(const Eigen::Ref<const Eigen::VectorXd>& qd) noexcept {
  const double dt = ocp_.config().dt;
  switch (config_.previous_input) {
    case PreviousInput::applied:
      result_.next_u0 = (result_.qd_ppfc - base_) / dt;
      break;
    case PreviousInput::optimizer:
      result_.next_u0 = result_.u;
      break;
    case PreviousInput::commanded:
      result_.next_u0 = (result_.qd_command - qd) / dt;
      break;
  }
}

// (c): no motion of the tool along n in qd_ppfc
void PathFollowingController::project_off_axis() noexcept {
  const auto Jp = kin_.J.topRows<3>();
  bool exact = false;
  if (config_.projection == Projection::task) {
    // the translation along n that qd_ppfc plans, taken away by itself
    const double v_n = kin_.n.dot(Jp * result_.qd_ppfc);
    exact = axial_joint_velocity(kin_.J, kin_.n, v_n, axial_);
    result_.qd_ppfc -= axial_;
  }
  if (exact) return;
  // the paper's (and, near a singularity, what the damped inverse left):
  // a = J_p^T n
  a_.noalias() = Jp.transpose() * kin_.n;
  const double aa = a_.squaredNorm();
  if (aa > 1e-12) result_.qd_ppfc -= a_ * (a_.dot(result_.qd_ppfc) / aa);
}

// (a) and (b) of a step on the path: the OCP's mu*, or the fallback, and
// the joint velocity it integrates to
void PathFollowingController::solve_and_integrate(
    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
    const Eigen::Ref<const Eigen::VectorXd>& u_prev) noexcept {
  // (a): the OCP (14) from the measured state, warm-started by the shifted mu*
  input_.q0 = q;
  input_.qd0 = qd;
  input_.u0 = u_prev;
  input_.k0 = k0_;
  if (config_.ocp.alignment == AlignmentNormal::reference) {
    ocp_.set_reference_normals(input_, result_.location);
  }
  shift_previous_solution();
  result_.solve = solver_.solve(input_, mu_);
  result_.status = StepStatus::ok;
  if (!usable(result_.solve.status)) {
    // fallback: the shifted previous solution, projected onto the limits
    mu_ = mu_shifted_;
    result_.status =
        solver_.project_feasible(input_, mu_) ? StepStatus::fallback : StepStatus::stopped;
  }

  if (result_.status == StepStatus::stopped) {
    mu_.setZero();
    result_.u.setZero();
    result_.qd_ppfc.setZero();
    base_.setZero();
  } else {
    // (b): integrate u_1 over one period
    result_.u = mu_.head(ocp_.dof());
    if (config_.integration == IntegrationBase::measured_velocity) {
      base_ = qd;
    } else {
      base_ = result_.qd_ppfc;
    }
    result_.qd_ppfc = base_ + ocp_.config().dt * result_.u;
    project_off_axis();
  }
}

const StepResult& PathFollowingController::step(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                const Eigen::Ref<const Eigen::VectorXd>& u_prev,
                                                const SensorReading& reading) noexcept {
  const Path& path = ocp_.path();
  result_.command_limited = false;

  // where the measured tool is: Algorithm 1 from the last k0
  forward_kinematics(ocp_.model(), q, kin_);
  result_.location = path.closest_segment(kin_.p, k0_);
  k0_ = result_.location.k;
  const bool complete = k0_ == path.last_segment() && result_.location.lambda >= path.length(k0_);

  if (complete) {
    result_.status = StepStatus::path_complete;
    result_.u.setZero();
    result_.qd_ppfc.setZero();
    base_.setZero();
    result_.solve = SolveStats{};
  } else {
    solve_and_integrate(q, qd, u_prev);
  }

  // (d): the external controller along n
  result_.axial_speed = external_->joint_velocity(kin_, reading, result_.qd_ec);
  result_.qd_command = result_.qd_ppfc + result_.qd_ec;
  limit_command(q);
  set_next_u0(qd);
  return result_;
}

}  // namespace ppfc
