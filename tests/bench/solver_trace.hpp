#pragma once

// ppfc-bench --trace: what our solver does on one instance, step by step,
// through SqpSolver's public interface only (so it shows the solver as it
// is, without a copy of its loop):
//   - Algorithm 2 as SqpSolver::solve runs it (update_segments, then
//     solve_fixed_segments), each outer iteration's K_hat, SQP status and
//     iterations, cost and step;
//   - inside the last inner problem, the SQP iterate after 1, 2, ... SQP
//     iterations (solve_fixed_segments with max_sqp_iterations = 1, 2, ...
//     from the same start), with the step the QP proposed there (QpSolver on
//     the same Gauss-Newton model), the line search's alpha, the predicted
//     and actual decrease, the stationarity and the kink distance;
//   - the recorded K_hat from the warm start (what IPOPT and SLSQP solve)
//     by our SQP, with the options given and with tight ones;
//   - the change proposed for controller/ (kink_sqp below), on the last
//     inner problem and as Algorithm 2's inner solver.

#include <Eigen/Core>
#include <cstdio>

#include "ppfc/ocp.hpp"
#include "ppfc/sqp_solver.hpp"

namespace ppfc::bench {

// A prototype of the proposed solver change, not the solver: the SQP of
// SqpSolver::sqp (Gauss-Newton model, the limits (14b,c), Armijo
// backtracking, its tolerances; no stall test) where every stage within
// 1e-7 m of a clamp of (7) adds its kink to the QP as a linear row, lambda_k
// + w_k^T d on one side of the clamp, with the gradient of that side's
// piece; of the 2^kinks sides the QP step that predicts most wins. The step
// then slides along a kink instead of crossing it and backtracking. With
// end_as_bound, a kink at a segment's end dp_k is only a bound (lambda <=
// dp_k): past it the stage is the next segment's, Algorithm 1's business.
SolveStatus kink_sqp(const Ocp& ocp, const OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu,
                     const SolverOptions& options, int& iterations, bool end_as_bound);

// Algorithm 2 as SqpSolver::solve runs it, around kink_sqp; in.k_hat
// receives the last inner problem's K_hat
SolveStatus kink_solve(const Ocp& ocp, OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu,
                       const SolverOptions& options, bool end_as_bound, int& outer, int& sqp);

// prints the trace of instance `index` (input in, warm start mu0, the
// recorded K_hat k_hat) to out; options are ppfc-bench's SolverOptions
void trace_solve(std::FILE* out, const Ocp& ocp, const OcpInput& in,
                 const Eigen::Ref<const Eigen::VectorXd>& mu0,
                 const Eigen::Ref<const Eigen::VectorXi>& k_hat, const SolverOptions& options,
                 size_t index);

}  // namespace ppfc::bench
