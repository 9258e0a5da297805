#pragma once

#include <Eigen/Core>

#include "ppfc/iteration_budget.hpp"
#include "ppfc/ocp.hpp"
#include "ppfc/qp_solver.hpp"

namespace ppfc {

enum class SolveStatus {
  converged,        // Algorithm 2 and the last SQP met their tolerances
  iteration_limit,  // a cap on outer or SQP iterations hit; mu is feasible and improved
  time_limit,       // the time cap hit; mu is feasible and improved
  stalled,          // no decrease along the QP step (a kink of (7)); mu is feasible
  infeasible,       // the QP found (14b,c) infeasible from x0; mu is not usable
  failed,           // numerical failure (non-finite cost, non-convex model); mu is not usable
  real_time,        // SolveMode::rti's one step: mu satisfies (14b,c) for the measured x0
  qp_limit,  // rti, deadline: the QP hit its bound of active-set iterations; mu is not usable
};
const char* to_string(SolveStatus status);
// true when mu may be applied: it satisfies (14b,c) (and, but for a real-time
// iteration's, the cost went down)
inline bool usable(SolveStatus s) {
  return s == SolveStatus::converged || s == SolveStatus::iteration_limit ||
         s == SolveStatus::time_limit || s == SolveStatus::stalled || s == SolveStatus::real_time;
}
// true when the solve ended as its mode means it to (converged, or a real-time iteration)
inline bool as_intended(SolveStatus s) {
  return s == SolveStatus::converged || s == SolveStatus::real_time;
}

// how much of Algorithm 2 a control step runs
enum class SolveMode {
  converged,  // to its tolerances or caps (the paper's)
  rti,        // one SQP iteration, prepared before the measurement (acados's SQP_RTI)
  deadline,   // iterations until deadline_s, then the last accepted iterate
};

enum class GradientMode { analytic, finite_difference };

struct SolverOptions {
  // Algorithm 2
  int max_outer_iterations = 5;
  double outer_tolerance = 1e-6;  // ||mu* - mu_p||_inf, rad/s^2
  // SQP for a fixed segment sequence
  int max_sqp_iterations = 30;
  // loose enough that Gauss-Newton's linear tail is cut short, tight enough
  // that the cost is within 1e-6 of IPOPT's (ppfc-bench, test_solver_reference)
  double step_tolerance = 1e-7;       // ||d||_inf, rad/s^2
  double decrease_tolerance = 1e-11;  // predicted decrease / (1 + |J|)
  int max_qp_iterations = 400;
  int max_line_search_steps = 30;
  // a backtracked step whose decrease of J is below this, relative to
  // 1 + |J|, ends the SQP as stalled (a kink of (7), sqp_solver.cpp)
  double stall_tolerance = 1e-9;
  // Algorithm 2 re-evaluates the segment sequence (7) after every accepted
  // SQP step and re-poses the inner problem as soon as it changes, instead
  // of solving each inner problem to the tolerances above first (false: the
  // paper's literal loop; docs/paper-notes.md). Both end at the same kind of
  // point: a converged SQP whose segment sequence is its own.
  bool segments_each_step = true;
  double armijo = 1e-4;
  // wall-clock cap on one solve (Algorithm 2 as a whole)
  double time_limit_s = 5e-3;
  GradientMode gradient = GradientMode::analytic;
  SolveMode mode = SolveMode::converged;
  double deadline_s = 50e-6;  // SolveMode::deadline
  // rti and deadline: the bound on a QP's active-set iterations (each adds
  // or drops one of (14b,c)'s rows); a QP that hits it falls back
  int realtime_qp_iterations = 20;
};

struct SolveStats {
  SolveStatus status = SolveStatus::converged;
  int outer_iterations = 0;
  int sqp_iterations = 0;
  int qp_iterations = 0;  // of every QP of the solve (rti: the preparation's too)
  double cost = 0.0;
  // ||grad J(mu) - A^T y||_inf at the returned mu, with the last QP's
  // multipliers y, together with the largest constraint violation and
  // complementarity product there
  double kkt_residual = 0.0;  // converged mode only (0 in rti and deadline)
  // preparation + feedback; the preparation is the work done before the
  // measurement (rti's, 0 in the other modes), the feedback what follows it
  double solve_time_s = 0.0;
  double preparation_time_s = 0.0, feedback_time_s = 0.0;
};

// seconds on a monotonic clock (Clock, qp_solver.hpp): what the solver
// times its phases, its time cap and its deadline by, unless a test injects
// another clock
double steady_clock_s();

// Algorithm 2 around an SQP whose QP subproblems (Gauss-Newton model of (3),
// the exact linear constraints (14b,c)) are solved by QpSolver. Sized once for
// one Ocp, which it refers to and which must outlive it (a move keeps that
// reference); solve() does not allocate.
class SqpSolver {
 public:
  SqpSolver(const Ocp& ocp, SolverOptions options);

  // Algorithm 2 for x0, u0 and k0 of in (its k_hat is not read): mu holds
  // the initial guess and receives mu*
  const SolveStats& solve(const OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu);
  // the problem the last solve() or feedback() posed: its input, with the
  // segment sequence of its last inner problem (feedback(): the prepared
  // one, with the measured x0)
  const OcpInput& problem() const { return problem_; }

  // step 4 of Algorithm 2 on its own: (14) for the fixed in.k_hat, from mu,
  // with its own clock and stats
  SolveStatus solve_fixed_segments(const OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu);

  // the point of (14b,c) nearest to mu (least squares) into mu, when the
  // QP's status is optimal (else mu is left as it was)
  QpStatus project_feasible(const OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu);

  // largest violation of (14b,c) by mu for x0 in in (0 when feasible)
  double constraint_violation(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu);

  // SolveMode::rti, as acados's SQP_RTI, in two phases (sqp_realtime.cpp).
  // The preparation, before the measurement: the QP of one SQP iteration at
  // mu for the predicted x0, u0 and k0 of in (the segment sequence of
  // Algorithm 1 along mu, J's gradient and Gauss-Newton Hessian, factored,
  // and the gradient's derivative by x0); false when there is no such QP
  // (a non-finite cost or a Hessian that is not positive definite). When
  // that QP's step, for the predicted x0, moves a stage onto another
  // segment, mu takes the step and the QP is prepared again there, for the
  // new segment sequence (Algorithm 2's outer iteration, once; the
  // feedback's stats count two SQP iterations).
  bool prepare(const OcpInput& predicted, Eigen::Ref<Eigen::VectorXd> mu);
  // The feedback, once x0 is measured: that QP with its gradient moved to the
  // measured x0 (first order) and (14b,c)'s bounds for it, its iterations
  // bounded; mu (the prepared point) receives mu + d. Ends the preparation.
  const SolveStats& feedback(const OcpInput& measured, Eigen::Ref<Eigen::VectorXd> mu);
  bool prepared() const { return prepared_; }

  // the clock every later solve, preparation and feedback reads
  void set_clock(Clock clock) { clock_ = clock; }

  const SolveStats& stats() const { return stats_; }
  const SolverOptions& options() const { return options_; }
  const Ocp& ocp() const { return *ocp_; }
  // the next solve starts without the QP's last active set (and the next
  // feedback without a prepared QP)
  void clear_warm_start() {
    qp_.clear_warm_start();
    prepared_ = false;
  }

 private:
  // segment_exit: as Algorithm 2's inner SQP, which ends early (and sets
  // left_for_segments_) when an accepted step changes the segment sequence
  SolveStatus sqp(const OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu, bool segment_exit);
  // the pieces of one SQP iteration (sqp_solver.cpp)
  // (by_deadline: the QP stops at the deadline, QpSolver::set_time_limit)
  QpStatus step_qp(const Eigen::Ref<const Eigen::VectorXd>& mu, QpReuse reuse,
                   bool by_deadline = false);
  bool step_negligible(double f);
  bool line_search(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu, double f,
                   bool feasible, double& alpha, double& f_trial);
  bool segments_changed(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu);
  bool posed_before(const Eigen::VectorXi& k_hat) const;
  // J at mu; its gradient into grad_ and, when hessian is non-null, its
  // Gauss-Newton Hessian
  double cost_and_gradient(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                           Eigen::MatrixXd* hessian);
  double kkt_residual(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu);
  bool out_of_time() const;    // past time_limit_s
  bool past_deadline() const;  // in deadline mode, past deadline_s
  // deadline mode, after an accepted step: whether another SQP iteration, as
  // long as budget_'s estimate, would end past the deadline (false in the
  // other modes)
  bool no_time_for_another();
  // rti's preparation (sqp_realtime.cpp): J's terms and the QP's factor at
  // mu for staged_'s segments; and whether the prepared QP's step for the
  // predicted x0 moves a stage onto another segment (then probe_ holds the
  // new sequence and trial_ the step's end)
  // (with_inverse: the factor's inverse too, QpSolver::prepare)
  bool prepare_qp(const Eigen::Ref<const Eigen::VectorXd>& mu, bool with_inverse);
  bool step_changes_segments(const Eigen::Ref<const Eigen::VectorXd>& mu);
  // options_.max_qp_iterations, or the bound of the real-time modes
  int qp_iteration_cap() const;
  SolveStatus qp_failure(QpStatus status) const;

  const Ocp* ocp_;  // never null
  SolverOptions options_;
  OcpWorkspace ws_;
  QpSolver qp_;
  SparseRows constraint_rows_;  // (14b,c)'s matrix, for A mu
  SolveStats stats_;
  Clock clock_ = &steady_clock_s;
  double start_time_s_ = 0.0;
  // grad_: the gradient at mu; step_: the QP's step d; h_step_: H d;
  // trial_: a point of the line search; analytic_gradient_: the analytic
  // gradient the finite-difference mode computes with the Hessian and drops
  Eigen::VectorXd grad_, step_, h_step_, trial_, analytic_gradient_, mu_prev_, lower_, upper_,
      shifted_lower_, shifted_upper_, constraint_values_, dual_residual_;
  Eigen::MatrixXd hessian_;
  // rti: the gradient's derivative by x0 (n h_p x 2n), the measured x0 minus
  // the predicted one, and the time the preparation took
  Eigen::MatrixXd state_hessian_;
  Eigen::VectorXd state_shift_;
  bool prepared_ = false;
  double preparation_time_s_ = 0.0;
  int preparation_qp_iterations_ = 0;  // the feedback's stats count them too
  OcpInput problem_;                   // solve()'s input and the segment sequence it is at
  OcpInput staged_;                    // rti: the input prepare() prepared for
  OcpInput probe_;                     // the segment sequence of an SQP iterate, when segment_exit
  // the segment sequences this solve's outer iterations posed, one per
  // column, the last one's last
  Eigen::MatrixXi k_posed_;
  int posed_count_ = 0;
  bool left_for_segments_ = false;
  // grad_ and f_at_mu_ are J's gradient and value at the SQP's current mu
  // (for the k_hat it used), so the end of solve() need not evaluate them again
  bool at_mu_ = false;
  double f_at_mu_ = 0.0;
  // deadline mode: f_at_mu_ holds J at mu (but grad_ is not at mu); the
  // estimate of an iteration's time, from the recent solves
  bool cost_at_mu_ = false;
  IterationBudget budget_;
  // rti: whether the preparation took its QP's step to new segments
  bool refreshed_ = false;
};

}  // namespace ppfc
