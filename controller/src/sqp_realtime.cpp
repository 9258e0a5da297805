// SqpSolver's real-time iteration (SolveMode::rti), as acados's SQP_RTI:
// the preparation builds the QP of one SQP iteration before the measurement
// arrives, the feedback solves it once it has.
//
// The QP is (14) in the controls alone, the states eliminated by (2), so x0
// enters it in two places: (14b,c)'s bounds, which are exact for any x0 and
// are computed in the feedback, and J's gradient. The preparation evaluates
// that gradient at the predicted x0 together with the Gauss-Newton model's
// derivative of it by x0 (Ocp::cost_gradient's state_hessian), and the
// feedback moves it to the measured x0 along that derivative: the QP acados
// builds with x0 among its variables, condensed. The Hessian and its
// Cholesky factor are the preparation's, so the feedback is a matrix-vector
// product, the bounds and the QP's active-set iterations, at most
// options().realtime_qp_iterations of them. The factor's inverse, which
// those iterations start from, costs a third of a preparation and is needed
// only by a QP with an active row (none on the nominal, spiral and figure
// eight runs): the preparation's own QP forms it when it needs it, and the
// feedback's reuses it; the second iteration's factor gets it ahead when
// the first QP had active rows, since the feedback's QP then likely has too.
//
// The segment sequence. J is posed for a fixed K_hat (Algorithm 1 along the
// warm start), and a step that carries a stage past its segment's end is
// judged against the old segment's line and normal. Algorithm 2 poses the
// problem again for the sequence its step reached; one iteration per step
// that never does so tracks differently: on the paper's controller, seeds
// 1-10, -2.5 % on the spiral and up to +2.4 % on the figure eight against
// the converged solve, where one SQP iteration plus one more whenever the
// segments changed stays within 1 % (docs/results/solve_modes.md). So the
// preparation solves its QP for the predicted x0 (the feedback's QP, to
// first order) and, when that step changes the sequence, takes the step and
// prepares the QP again at its end for the new sequence: the second
// iteration, before the measurement, so the feedback's cost is unchanged.

#include <cmath>

#include "ppfc/sqp_solver.hpp"

namespace ppfc {

bool SqpSolver::prepare_qp(const Eigen::Ref<const Eigen::VectorXd>& mu, bool with_inverse) {
  f_at_mu_ = ocp_->cost_gradient(staged_, mu, ws_, grad_, &hessian_, &state_hessian_);
  return std::isfinite(f_at_mu_) && qp_.prepare(hessian_, ocp_->constraint_matrix(), with_inverse);
}

bool SqpSolver::step_changes_segments(const Eigen::Ref<const Eigen::VectorXd>& mu) {
  ocp_->constraint_bounds(staged_, lower_, upper_);
  if (step_qp(mu, QpReuse::factor_and_rows) != QpStatus::optimal) return false;
  trial_ = mu + step_;
  probe_.k0 = staged_.k0;
  probe_.q0 = staged_.q0;
  probe_.qd0 = staged_.qd0;
  probe_.u0 = staged_.u0;
  ocp_->update_segments(probe_, trial_, ws_);
  return probe_.k_hat != staged_.k_hat;
}

bool SqpSolver::prepare(const OcpInput& predicted, Eigen::Ref<Eigen::VectorXd> mu) {
  const double start = clock_();
  stats_.qp_iterations = 0;  // the preparation's QP, counted in the feedback's stats
  staged_ = predicted;
  // Algorithm 1 along mu's predicted tool positions, then the QP's terms there
  ocp_->update_segments(staged_, mu, ws_);
  prepared_ = prepare_qp(mu, false);
  // the second iteration, when the first one's step changes the segments
  refreshed_ = prepared_ && step_changes_segments(mu);
  if (refreshed_) {
    mu_prev_ = mu;
    k_posed_.col(0) = staged_.k_hat;
    mu = trial_;
    staged_.k_hat = probe_.k_hat;
    prepared_ = prepare_qp(mu, qp_.active_count() > 0);
    if (!prepared_) {  // no QP at the step's end: the first one's, prepared again
      mu = mu_prev_;
      staged_.k_hat = k_posed_.col(0);
      refreshed_ = false;
      prepared_ = prepare_qp(mu, false);
    }
  }
  preparation_qp_iterations_ = stats_.qp_iterations;
  preparation_time_s_ = clock_() - start;
  return prepared_;
}

const SolveStats& SqpSolver::feedback(const OcpInput& measured, Eigen::Ref<Eigen::VectorXd> mu) {
  const double start = clock_();
  stats_ = SolveStats{};
  stats_.status = SolveStatus::failed;
  stats_.qp_iterations = preparation_qp_iterations_;
  if (prepared_) {
    prepared_ = false;
    // the gradient at the measured x0, to first order
    const int n = ocp_->dof();
    problem_ = staged_;
    state_shift_.head(n) = measured.q0 - problem_.q0;
    state_shift_.tail(n) = measured.qd0 - problem_.qd0;
    problem_.q0 = measured.q0;
    problem_.qd0 = measured.qd0;
    grad_.noalias() += state_hessian_ * state_shift_;
    // (14b,c) from the measured x0, and the QP on the prepared factor
    ocp_->constraint_bounds(problem_, lower_, upper_);
    stats_.outer_iterations = stats_.sqp_iterations = refreshed_ ? 2 : 1;
    const QpStatus qp_status = step_qp(mu, QpReuse::factor_and_rows);
    if (qp_status == QpStatus::optimal) {
      mu += step_;
      stats_.status = SolveStatus::real_time;
      stats_.cost = f_at_mu_;  // J where the QP was built, before its step
    } else {
      stats_.status = qp_failure(qp_status);
    }
  }
  stats_.preparation_time_s = preparation_time_s_;
  stats_.feedback_time_s = clock_() - start;
  stats_.solve_time_s = stats_.preparation_time_s + stats_.feedback_time_s;
  return stats_;
}

}  // namespace ppfc
