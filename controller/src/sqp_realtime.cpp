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
// builds with x0 among its variables, condensed. The Hessian, its Cholesky
// factor and the factor's inverse are the preparation's, so the feedback is
// a matrix-vector product, the bounds and the QP's active-set iterations,
// at most options().realtime_qp_iterations of them.

#include <chrono>
#include <cmath>

#include "ppfc/sqp_solver.hpp"

namespace ppfc {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

bool SqpSolver::prepare(const OcpInput& predicted, const Eigen::Ref<const Eigen::VectorXd>& mu) {
  const auto start = std::chrono::steady_clock::now();
  staged_ = predicted;
  // Algorithm 1 along mu's predicted tool positions, then the QP's terms there
  ocp_->update_segments(staged_, mu, ws_);
  f_at_mu_ = ocp_->cost_gradient(staged_, mu, ws_, grad_, &hessian_, &state_hessian_);
  prepared_ = std::isfinite(f_at_mu_) && qp_.prepare(hessian_, ocp_->constraint_matrix());
  preparation_time_s_ = seconds_since(start);
  return prepared_;
}

const SolveStats& SqpSolver::feedback(const OcpInput& measured, Eigen::Ref<Eigen::VectorXd> mu) {
  const auto start = std::chrono::steady_clock::now();
  stats_ = SolveStats{};
  stats_.status = SolveStatus::failed;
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
    stats_.outer_iterations = stats_.sqp_iterations = 1;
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
  stats_.feedback_time_s = seconds_since(start);
  stats_.solve_time_s = stats_.preparation_time_s + stats_.feedback_time_s;
  return stats_;
}

}  // namespace ppfc
