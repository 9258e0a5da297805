#include "ppfc/sqp_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ppfc {

double steady_clock_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::converged:
      return "converged";
    case SolveStatus::iteration_limit:
      return "iteration_limit";
    case SolveStatus::time_limit:
      return "time_limit";
    case SolveStatus::stalled:
      return "stalled";
    case SolveStatus::infeasible:
      return "infeasible";
    case SolveStatus::failed:
      return "failed";
    case SolveStatus::real_time:
      return "real_time";
    case SolveStatus::qp_limit:
      return "qp_limit";
  }
  return "unknown";
}

SqpSolver::SqpSolver(const Ocp& ocp, SolverOptions options)
    : ocp_(&ocp),
      options_(options),
      ws_(ocp.dof(), ocp.horizon()),
      qp_(ocp.num_variables(), ocp.num_constraints()),
      constraint_rows_(ocp.num_constraints(), ocp.num_variables()),
      problem_(ocp.dof(), ocp.horizon()),
      staged_(ocp.dof(), ocp.horizon()),
      probe_(ocp.dof(), ocp.horizon()) {
  constraint_rows_.set(ocp.constraint_matrix());
  const int nv = ocp.num_variables(), nc = ocp.num_constraints();
  for (Eigen::VectorXd* v :
       {&grad_, &step_, &h_step_, &trial_, &analytic_gradient_, &mu_prev_, &dual_residual_}) {
    v->resize(nv);
  }
  for (Eigen::VectorXd* v :
       {&lower_, &upper_, &shifted_lower_, &shifted_upper_, &constraint_values_}) {
    v->resize(nc);
  }
  hessian_.resize(nv, nv);
  state_hessian_.resize(nv, 2 * ocp.dof());
  state_shift_.resize(2 * ocp.dof());
  k_posed_.resize(ocp.horizon(), std::max(options_.max_outer_iterations, 1));
}

bool SqpSolver::out_of_time() const { return clock_() - start_time_s_ > options_.time_limit_s; }

bool SqpSolver::past_deadline() const {
  return options_.mode == SolveMode::deadline && clock_() - start_time_s_ > options_.deadline_s;
}

int SqpSolver::qp_iteration_cap() const {
  return options_.mode == SolveMode::converged ? options_.max_qp_iterations
                                               : options_.realtime_qp_iterations;
}

// deadline mode, between two SQP iterations (IterationBudget: the slowest
// of the recent iterations is the next one's estimate)
bool SqpSolver::no_time_for_another() {
  return options_.mode == SolveMode::deadline && !budget_.allows_another(clock_());
}

double SqpSolver::cost_and_gradient(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                                    Eigen::MatrixXd* hessian) {
  if (options_.gradient == GradientMode::analytic) {
    return ocp_->cost_gradient(in, mu, ws_, grad_, hessian);
  }
  // the Gauss-Newton model still needs the Jacobians; only the gradient is numeric
  if (hessian) ocp_->cost_gradient(in, mu, ws_, analytic_gradient_, hessian);
  return ocp_->cost_gradient_fd(in, mu, ws_, grad_);
}

double SqpSolver::constraint_violation(const OcpInput& in,
                                       const Eigen::Ref<const Eigen::VectorXd>& mu) {
  ocp_->constraint_bounds(in, lower_, upper_);
  constraint_rows_.multiply(mu, constraint_values_);
  return std::max(
      {0.0, (lower_ - constraint_values_).maxCoeff(), (constraint_values_ - upper_).maxCoeff()});
}

QpStatus SqpSolver::project_feasible(const OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu) {
  // min 0.5 ||d||^2 s.t. lower - A mu <= A d <= upper - A mu
  ocp_->constraint_bounds(in, lower_, upper_);
  constraint_rows_.multiply(mu, constraint_values_);
  shifted_lower_ = lower_ - constraint_values_;
  shifted_upper_ = upper_ - constraint_values_;
  hessian_.setIdentity();
  grad_.setZero();
  const QpStatus status = qp_.solve(hessian_, grad_, ocp_->constraint_matrix(), shifted_lower_,
                                    shifted_upper_, qp_iteration_cap());
  qp_.clear_warm_start();
  if (status == QpStatus::optimal) mu += qp_.x();
  return status;
}

double SqpSolver::kkt_residual(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu) {
  // stationarity with the last QP's multipliers, primal feasibility, complementarity
  if (!at_mu_) cost_and_gradient(in, mu, nullptr);
  const Eigen::VectorXd& y = qp_.multipliers();
  dual_residual_ = grad_;
  constraint_rows_.subtract_transposed(y, dual_residual_);
  const double violation = constraint_violation(in, mu);
  double complementarity = 0.0;
  for (Eigen::Index r = 0; r < y.size(); ++r) {
    const double slack =
        y(r) > 0.0 ? constraint_values_(r) - lower_(r) : upper_(r) - constraint_values_(r);
    if (y(r) != 0.0) complementarity = std::max(complementarity, std::abs(y(r) * slack));
  }
  return std::max({dual_residual_.lpNorm<Eigen::Infinity>(), violation, complementarity});
}

SolveStatus SqpSolver::solve_fixed_segments(const OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu) {
  start_time_s_ = clock_();
  stats_ = SolveStats{};
  cost_at_mu_ = false;
  budget_.start(start_time_s_, options_.deadline_s);
  prepared_ = false;
  const SolveStatus status = sqp(in, mu, false);
  stats_.status = status;
  if (usable(status)) stats_.cost = ocp_->cost(in, mu, ws_);
  stats_.solve_time_s = clock_() - start_time_s_;
  return status;
}

// an iterate's segments that an earlier outer iteration already solved for
// do not end the SQP early: leaving for them could cycle between two
// sequences at a segment boundary, one step each
bool SqpSolver::posed_before(const Eigen::VectorXi& k_hat) const {
  for (int c = 0; c < posed_count_; ++c) {
    if (k_posed_.col(c) == k_hat) return true;
  }
  return false;
}

// The Gauss-Newton Hessian of an iterate is kept for the next one when the
// step to it was a full one (and its Cholesky factor with it), never for two:
// the gradient is exact at each iterate, so the stationary point is the same.
// From a warm start the last iteration only confirms convergence, and
// re-forming H there cost a fifth of the solve; from a cold start
// (test_solver_reference) an H kept longer slows the SQP down. (14b,c)'s
// matrix never changes: the QP keeps its row norms and nonzeros.
SolveStatus SqpSolver::sqp(const OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu, bool segment_exit) {
  left_for_segments_ = false;
  ocp_->constraint_bounds(in, lower_, upper_);
  bool feasible = constraint_violation(in, mu) <= 1e-12;
  double f = cost_and_gradient(in, mu, &hessian_);
  if (!std::isfinite(f)) return SolveStatus::failed;
  at_mu_ = true;
  f_at_mu_ = f;

  QpReuse reuse = QpReuse::rows;
  for (int it = 0; it < options_.max_sqp_iterations; ++it) {
    // the deadline keeps a feasible mu: the step from an infeasible one is taken
    if (out_of_time() || (feasible && past_deadline())) return SolveStatus::time_limit;
    ++stats_.sqp_iterations;
    // the deadline cuts the QP too, rather than let it run past the deadline
    // by its active-set iterations: mu (feasible) is then the answer
    const QpStatus qp_status = step_qp(mu, reuse, feasible && options_.mode == SolveMode::deadline);
    if (qp_status != QpStatus::optimal) return qp_failure(qp_status);
    if (step_negligible(f) && feasible) return SolveStatus::converged;

    double alpha = 1.0, f_trial = f;
    if (!line_search(in, mu, f, feasible, alpha, f_trial)) {
      // no decrease along a descent direction: a kink of J, where (7) clamps
      // lambda (or, in deadline mode, no time left to find one)
      return feasible && past_deadline() ? SolveStatus::time_limit : SolveStatus::stalled;
    }
    if (!std::isfinite(f_trial)) return SolveStatus::failed;
    // a backtracked step that barely lowers J: the iterate sits at a kink of
    // (7), a stage's lambda pinned where it is clamped (in ppfc-bench's
    // stalls always within 1e-7 m of a segment's start), and the model's
    // one-sided slope promises a decrease the cost does not give; more
    // halvings would gain nothing (alpha ~ 1e-9 for a relative 1e-8), and
    // Algorithm 2's next segment update moves past the kink
    const bool stall =
        feasible && alpha < 1.0 && f - f_trial < options_.stall_tolerance * (1.0 + std::abs(f));
    mu = trial_;
    feasible = true;
    at_mu_ = cost_at_mu_ = false;
    if (stall) return SolveStatus::stalled;
    if (segment_exit && segments_changed(in, mu)) {
      left_for_segments_ = true;
      if (options_.mode == SolveMode::deadline) {
        f_at_mu_ = f_trial;  // for in's segments, should the deadline end the solve here
        cost_at_mu_ = true;
      }
      return SolveStatus::converged;
    }
    if (no_time_for_another()) {
      f_at_mu_ = f_trial;
      cost_at_mu_ = true;
      return SolveStatus::time_limit;
    }
    reuse = alpha == 1.0 && reuse == QpReuse::rows ? QpReuse::factor_and_rows : QpReuse::rows;
    f = cost_and_gradient(in, mu, reuse == QpReuse::rows ? &hessian_ : nullptr);
    at_mu_ = true;
    f_at_mu_ = f;
  }
  return SolveStatus::iteration_limit;
}

// the QP for the step d into step_: min 0.5 d^T H d + g^T d  s.t.
// lower - A mu <= A d <= upper - A mu
QpStatus SqpSolver::step_qp(const Eigen::Ref<const Eigen::VectorXd>& mu, QpReuse reuse,
                            bool by_deadline) {
  constraint_rows_.multiply(mu, constraint_values_);
  shifted_lower_ = lower_ - constraint_values_;
  shifted_upper_ = upper_ - constraint_values_;
  if (by_deadline) qp_.set_time_limit(clock_, start_time_s_ + options_.deadline_s);
  const QpStatus status = qp_.solve(hessian_, grad_, ocp_->constraint_matrix(), shifted_lower_,
                                    shifted_upper_, qp_iteration_cap(), reuse);
  qp_.set_time_limit(nullptr, 0.0);
  stats_.qp_iterations += qp_.iterations();
  if (status == QpStatus::optimal) step_ = qp_.x();
  return status;
}

SolveStatus SqpSolver::qp_failure(QpStatus status) const {
  if (status == QpStatus::infeasible) return SolveStatus::infeasible;
  if (status == QpStatus::time_limit) return SolveStatus::time_limit;  // from a feasible mu
  if (status == QpStatus::iteration_limit && options_.mode != SolveMode::converged) {
    return SolveStatus::qp_limit;
  }
  return SolveStatus::failed;
}

// converged when, from a feasible point, the step or the decrease the
// model predicts is negligible (from an infeasible one the step restores
// feasibility and may well increase the cost)
bool SqpSolver::step_negligible(double f) {
  h_step_.noalias() = hessian_ * step_;
  const double predicted = -(grad_.dot(step_) + 0.5 * step_.dot(h_step_));
  return step_.lpNorm<Eigen::Infinity>() < options_.step_tolerance ||
         predicted < options_.decrease_tolerance * (1.0 + std::abs(f));
}

// backtracking line search on J (3) into trial_; an infeasible start takes
// the full step, which the QP made feasible. False when every halving failed
bool SqpSolver::line_search(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                            double f, bool feasible, double& alpha, double& f_trial) {
  const double slope = grad_.dot(step_);
  for (int trials = 0; trials < options_.max_line_search_steps; ++trials) {
    if (feasible && trials > 0 && past_deadline()) return false;
    trial_ = mu + alpha * step_;
    f_trial = ocp_->cost(in, trial_, ws_);
    if (!feasible || (std::isfinite(f_trial) && f_trial <= f + options_.armijo * alpha * slope)) {
      return true;
    }
    alpha *= 0.5;
  }
  return false;
}

// the segment sequence of the new iterate into probe_; a changed one poses
// another inner problem, which Algorithm 2 takes up from here
bool SqpSolver::segments_changed(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu) {
  probe_.k0 = in.k0;
  probe_.q0 = in.q0;
  probe_.qd0 = in.qd0;
  probe_.u0 = in.u0;
  ocp_->update_segments(probe_, mu, ws_);
  return probe_.k_hat != in.k_hat && !posed_before(probe_.k_hat);
}

// Algorithm 2 (docs/paper-notes.md: mu_p <- mu* after each inner solve, and a cap
// on the outer iterations)
const SolveStats& SqpSolver::solve(const OcpInput& input, Eigen::Ref<Eigen::VectorXd> mu) {
  start_time_s_ = clock_();
  stats_ = SolveStats{};
  problem_ = input;
  OcpInput& in = problem_;
  at_mu_ = false;
  cost_at_mu_ = false;
  budget_.start(start_time_s_, options_.deadline_s);
  prepared_ = false;
  left_for_segments_ = false;
  posed_count_ = 0;
  SolveStatus status = SolveStatus::iteration_limit;
  for (int outer = 0; outer < options_.max_outer_iterations; ++outer) {
    if (outer > 0 && no_time_for_another()) {
      status = SolveStatus::time_limit;
      break;
    }
    // step 3: K_hat for the current guess (the one an SQP left for, when
    // it left early); an unchanged K_hat gives the same solution
    if (left_for_segments_) {
      in.k_hat = probe_.k_hat;
    } else {
      ocp_->update_segments(in, mu, ws_);
    }
    if (outer > 0 && in.k_hat == k_posed_.col(posed_count_ - 1)) {
      status = SolveStatus::converged;
      break;
    }
    k_posed_.col(posed_count_++) = in.k_hat;
    ++stats_.outer_iterations;

    // step 4
    mu_prev_ = mu;
    status = sqp(in, mu, options_.segments_each_step);
    if (!usable(status) || status == SolveStatus::time_limit) break;
    // step 5 (an SQP that left early for other segments has not converged)
    if (!left_for_segments_ &&
        (mu - mu_prev_).lpNorm<Eigen::Infinity>() < options_.outer_tolerance) {
      status = status == SolveStatus::converged ? status : SolveStatus::iteration_limit;
      break;
    }
    if (outer + 1 == options_.max_outer_iterations) status = SolveStatus::iteration_limit;
  }
  // the sequence of the last inner problem
  if (posed_count_ > 0) in.k_hat = k_posed_.col(posed_count_ - 1);
  stats_.status = status;
  if (usable(status)) {
    stats_.cost = at_mu_ || cost_at_mu_ ? f_at_mu_ : ocp_->cost(in, mu, ws_);
    if (options_.mode == SolveMode::converged) stats_.kkt_residual = kkt_residual(in, mu);
  }
  stats_.solve_time_s = clock_() - start_time_s_;
  stats_.feedback_time_s = stats_.solve_time_s;
  return stats_;
}

}  // namespace ppfc
