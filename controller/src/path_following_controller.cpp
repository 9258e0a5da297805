#include "ppfc/path_following_controller.hpp"

#include <algorithm>
#include <chrono>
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

ControlInput::ControlInput(int dof)
    : q(Eigen::VectorXd::Zero(dof)), qd(Eigen::VectorXd::Zero(dof)) {}

ControlOutput::ControlOutput(int dof)
    : qd_command(Eigen::VectorXd::Zero(dof)),
      qd_ppfc(Eigen::VectorXd::Zero(dof)),
      qd_ec(Eigen::VectorXd::Zero(dof)),
      u(Eigen::VectorXd::Zero(dof)) {}

PathFollowingController::PathFollowingController(RobotModel model, Path path,
                                                 ControllerConfig config,
                                                 std::unique_ptr<ExternalController> external)
    : config_(config),
      ocp_(std::make_unique<const Ocp>(std::move(model), std::move(path), config.ocp)),
      external_(std::move(external)),
      solver_(*ocp_, config.solver),
      input_(ocp_->dof(), ocp_->horizon()),
      predicted_(ocp_->dof(), ocp_->horizon()),
      kin_(ocp_->dof()),
      kin_predicted_(ocp_->dof()),
      mu_(Eigen::VectorXd::Zero(ocp_->num_variables())),
      mu_shifted_(Eigen::VectorXd::Zero(ocp_->num_variables())),
      a_(ocp_->dof()),
      base_(Eigen::VectorXd::Zero(ocp_->dof())),
      axial_(Eigen::VectorXd::Zero(ocp_->dof())),
      qd_f_(Eigen::VectorXd::Zero(ocp_->dof())),
      u0_(Eigen::VectorXd::Zero(ocp_->dof())) {
  if (!external_) throw Error("controller: an external controller is required");
}

void PathFollowingController::reset() noexcept {
  k0_ = 0;
  mu_.setZero();
  qd_f_.setZero();
  u0_.setZero();
  predict_ = false;
  solver_.clear_warm_start();
  external_->reset();
}

// warm start: the previous mu* one stage later, its last stage repeated
void PathFollowingController::shift_previous_solution() {
  const int n = ocp_->dof(), nv = ocp_->num_variables();
  mu_shifted_.head(nv - n) = mu_.tail(nv - n);
  mu_shifted_.tail(n) = mu_.tail(n);
  mu_ = mu_shifted_;
}

// safety layer: never command more than qd_max, nor a velocity that would
// leave [q_min, q_max] within one period
void PathFollowingController::limit_command(const Eigen::Ref<const Eigen::VectorXd>& q,
                                            ControlOutput& out) noexcept {
  const bool scaled = scale_to_velocity_limits(ocp_->model(), 1.0, out.qd_command);
  const bool clipped = clip_to_position_limits(ocp_->model(), q, ocp_->config().dt, out.qd_command);
  out.command_limited = scaled || clipped;
}

// the u_0 of the next OCP; base_ holds the velocity (b) integrated from
void PathFollowingController::set_next_u0(const Eigen::Ref<const Eigen::VectorXd>& qd,
                                          const ControlOutput& out) noexcept {
  const double dt = ocp_->config().dt;
  switch (config_.previous_input) {
    case PreviousInput::applied:
      u0_ = (qd_f_ - base_) / dt;
      break;
    case PreviousInput::optimizer:
      u0_ = out.u;
      break;
    case PreviousInput::commanded:
      u0_ = (out.qd_command - qd) / dt;
      break;
  }
}

// (c): no motion of the tool along n in qd_ppfc
void PathFollowingController::project_off_axis() noexcept {
  const auto Jp = kin_.J.topRows<3>();
  bool exact = false;
  if (config_.projection == Projection::task) {
    // the translation along n that qd_ppfc plans, taken away by itself
    const double v_n = kin_.n.dot(Jp * qd_f_);
    exact = axial_joint_velocity(kin_.J, kin_.n, v_n, axial_);
    qd_f_ -= axial_;
  }
  if (exact) return;
  // the paper's (and, near a singularity, what the damped inverse left):
  // a = J_p^T n
  a_.noalias() = Jp.transpose() * kin_.n;
  const double aa = a_.squaredNorm();
  if (aa > 1e-12) qd_f_ -= a_ * (a_.dot(qd_f_) / aa);
}

// rti's preparation: the shifted mu* linearised at the x0 of `at`, with its
// segment and reference normals from `where`
void PathFollowingController::prepare_at(OcpInput& at, const SegmentLocation& where) noexcept {
  const auto start = std::chrono::steady_clock::now();
  at.k0 = where.k;
  if (config_.ocp.alignment == AlignmentNormal::reference) ocp_->set_reference_normals(at, where);
  shift_previous_solution();
  solver_.prepare(at, mu_);
  preparation_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// (a): the OCP (14) from the measured state, warm-started by the shifted mu*
// (in rti, the step of the QP prepared at it)
void PathFollowingController::solve(ControlOutput& out) noexcept {
  if (config_.solver.mode == SolveMode::rti) {
    if (!solver_.prepared()) prepare_at(input_, out.location);
    out.solve = solver_.feedback(input_, mu_);
    out.solve.preparation_time_s = preparation_s_;
    out.solve.solve_time_s = preparation_s_ + out.solve.feedback_time_s;
    return;
  }
  if (config_.ocp.alignment == AlignmentNormal::reference) {
    ocp_->set_reference_normals(input_, out.location);
  }
  shift_previous_solution();
  out.solve = solver_.solve(input_, mu_);
}

// the shifted previous solution, projected onto the limits; in the real-time
// modes, where the projection's QP is bounded too, as it is when the bound
// cuts the projection short (the safety layer keeps the joints in range)
void PathFollowingController::fall_back(ControlOutput& out) noexcept {
  mu_ = mu_shifted_;
  const QpStatus projected = solver_.project_feasible(input_, mu_);
  const bool bounded = config_.solver.mode != SolveMode::converged;
  out.status = projected == QpStatus::optimal || (bounded && projected == QpStatus::iteration_limit)
                   ? StepStatus::fallback
                   : StepStatus::stopped;
}

// (a) and (b) of a step on the path: the OCP's mu*, or the fallback, and
// the joint velocity it integrates to
void PathFollowingController::solve_and_integrate(const ControlInput& in,
                                                  ControlOutput& out) noexcept {
  input_.q0 = in.q;
  input_.qd0 = in.qd;
  input_.u0 = u0_;
  input_.k0 = k0_;
  solve(out);
  out.status = StepStatus::ok;
  if (!usable(out.solve.status)) fall_back(out);

  if (out.status == StepStatus::stopped) {
    mu_.setZero();
    out.u.setZero();
    qd_f_.setZero();
    base_.setZero();
  } else {
    // (b): integrate u_1 over one period
    out.u = mu_.head(ocp_->dof());
    if (config_.integration == IntegrationBase::measured_velocity) {
      base_ = in.qd;
    } else {
      base_ = qd_f_;
    }
    qd_f_ = base_ + ocp_->config().dt * out.u;
    project_off_axis();
  }
}

// rti: the next measurement as this command predicts it
void PathFollowingController::predict_next(const ControlInput& in,
                                           const ControlOutput& out) noexcept {
  predict_ = config_.solver.mode == SolveMode::rti && out.status != StepStatus::path_complete &&
             out.status != StepStatus::stopped;
  if (!predict_) return;
  predicted_.qd0 = out.qd_command;
  predicted_.q0 = in.q + (0.5 * ocp_->config().dt) * (in.qd + out.qd_command);
  predicted_.u0 = u0_;
}

void PathFollowingController::prepare() noexcept {
  if (!predict_) return;
  predict_ = false;
  // Algorithm 1 for the predicted tool position
  forward_kinematics(ocp_->model(), predicted_.q0, kin_predicted_);
  prepare_at(predicted_, ocp_->path().closest_segment(kin_predicted_.p, k0_));
}

StepStatus PathFollowingController::update(const ControlInput& in, ControlOutput& out) noexcept {
  const StepStatus status = feedback(in, out);
  prepare();
  return status;
}

StepStatus PathFollowingController::feedback(const ControlInput& in, ControlOutput& out) noexcept {
  const Path& path = ocp_->path();
  out.command_limited = false;

  // where the measured tool is: Algorithm 1 from the last k0
  forward_kinematics(ocp_->model(), in.q, kin_);
  out.location = path.closest_segment(kin_.p, k0_);
  k0_ = out.location.k;
  const bool complete = k0_ == path.last_segment() && out.location.lambda >= path.length(k0_);

  if (complete) {
    out.status = StepStatus::path_complete;
    out.u.setZero();
    qd_f_.setZero();
    base_.setZero();
    out.solve = SolveStats{};
  } else {
    solve_and_integrate(in, out);
  }
  out.qd_ppfc = qd_f_;

  // (d): the external controller along n
  out.axial_speed = external_->joint_velocity(kin_, in.reading, out.qd_ec);
  out.qd_command = qd_f_ + out.qd_ec;
  limit_command(in.q, out);
  set_next_u0(in.qd, out);
  predict_next(in, out);
  return out.status;
}

}  // namespace ppfc
