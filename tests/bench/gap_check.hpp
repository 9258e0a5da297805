#pragma once

// ppfc-bench's check of a cost gap ("the IPOPT gap"): where our
// solution of the inner problem (14) for the fixed segment sequence in.k_hat
// ends above the best reference, is ours a different local minimum, or did
// our SQP stop short of one?
//
// Everything here is independent of SqpSolver and of the two references
// (IPOPT, SLSQP) it is compared with:
//   - the cost (3) evaluated again by independent_cost: its own prediction
//     (2), its own kinematics from the URDF chain (Eigen's AngleAxis
//     products) and its own path geometry (quaternion slerp for (6)-(7));
//   - the first-order conditions at a point: multipliers of the active rows
//     of (14b,c) by non-negative least squares on the analytic gradient
//     (signs included), the stationarity residual, the constraint
//     violation and the complementarity products; the analytic gradient
//     against central differences of independent_cost;
//   - the second-order condition: the Hessian by central differences of the
//     analytic gradient, reduced to the null space of the active rows; and
//     what a step on that exact Hessian, within the active rows, would still
//     gain (in cost units, to set against the gap);
//   - where a stage sits on a kink of (7) (lambda clamped at 0 or dp_k on a
//     curving segment, where J is continuous but its gradient jumps), both
//     conditions on every smooth piece that meets there, with the kinks as
//     bounds of the piece (a local minimum of J is one of each piece);
//   - a third local solver, NLopt's CCSAQ (conservative convex separable
//     quadratic approximations, a method unlike SQP, interior point or
//     SLSQP), started from each point: it stays at a local minimum and
//     moves downhill from a point that is not one.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ppfc/ocp.hpp"
#include "reference_solvers.hpp"

namespace ppfc::bench {

// (3) for the fixed in.k_hat, written again from the paper's definitions
double independent_cost(const Ocp& ocp, const OcpInput& in,
                        const Eigen::Ref<const Eigen::VectorXd>& mu);

// min ||B z - b||_2 s.t. z >= 0 (Lawson and Hanson's active-set method)
Eigen::VectorXd nonnegative_least_squares(const Eigen::MatrixXd& B, const Eigen::VectorXd& b,
                                          int max_iterations = 500);

// a stage whose lambda is within a tolerance of a clamp of (7) on a curving
// segment: J is continuous there, its gradient jumps
struct Kink {
  int stage = 0;        // 1-based
  bool at_end = false;  // the clamp at dp_k (else at 0)
  double clamp = 0.0, lambda = 0.0;
  Eigen::VectorXd w;  // d lambda / d mu
  // +1 where lambda grows into the piece (beyond dp_k, or inside from 0)
  double into(bool beyond) const { return at_end == beyond ? 1.0 : -1.0; }
};
std::vector<Kink> kinks_at(const Ocp& ocp, const OcpInput& in,
                           const Eigen::Ref<const Eigen::VectorXd>& mu, double tol);

// mu moved (least norm) so that each kink's lambda is `depth` m into the
// piece pattern names (bit k set: beyond kink k's clamp)
Eigen::VectorXd into_piece(const Eigen::Ref<const Eigen::VectorXd>& mu,
                           const std::vector<Kink>& kinks, int pattern, double depth);

struct KktOptions {
  double active_tol = 1e-8;         // a row whose slack is at most this is active (rad, rad/s)
  double kink_tol = 1e-7;           // m: a stage's lambda this close to a clamp of (7) is on a kink
  double hessian_step = 1e-5;       // relative step of the central differences
  double kink_hessian_step = 1e-7;  // the same on a kink, where a step must not cross it
};

struct KktCheck {
  double cost = 0.0;              // Ocp::cost
  double independent_cost = 0.0;  // independent_cost
  double gradient_norm = 0.0;     // ||grad J||_inf (analytic)
  // ||grad J - g_fd||_inf / max(1, ||grad J||_inf), g_fd by central
  // differences of independent_cost
  double gradient_error = 0.0;
  int active = 0;                // rows within active_tol of a bound
  std::vector<int> active_rows;  // +(r + 1) at a lower bound, -(r + 1) at an upper one
  // r = grad J - A_act^T y with y from NNLS (the signs of a minimum)
  // ||r||_inf / max(1, ||grad J||_inf) (as reference::check_local_minimum)
  double stationarity = 0.0;
  double stationarity_abs = 0.0;  // ||r||_inf
  // ||r - Z Z^T r||_inf: the part of r in the active rows' span, left where
  // a multiplier would need the wrong sign (a bound the cost pulls off)
  double sign_residual = 0.0;
  double multiplier_norm = 0.0;  // ||y||_inf
  double violation = 0.0;        // largest violation of (14b,c)
  double complementarity = 0.0;  // max_r |y_r slack_r|
  // Hessian H by central differences of the analytic gradient; Z spans the
  // active rows' null space
  double min_reduced_eigenvalue = 0.0;  // of Z^T H Z
  double max_reduced_eigenvalue = 0.0;
  int reduced_dimension = 0;
  // what the exact-Hessian step would still gain, in cost units: the
  // decrease of min g^T d + d^T H d / 2 s.t. the active rows and the kinks
  // stay satisfied (infinite where H is not positive definite); wrong-signed
  // multipliers count in it
  double newton_decrease = 0.0;
  Eigen::VectorXd newton_step;  // that step (of the piece that gains most, on a kink)
  double kink_distance = 0.0;   // m: smallest distance of a stage's lambda to a clamp of (7)
  int kink_stages = 0;          // stages within kink_tol of one
  // J is smooth on each side of a kink, not across: on kinks, the numbers
  // above are the worst over the 2^kinks pieces that meet there, each
  // checked as a KKT point with its kinks as bounds (gap_check.cpp)
  int pieces = 1;
  Eigen::VectorXd lambda;  // per stage, on its fixed segment
  // Algorithm 1 at this point: does it pick in.k_hat again, what it picks,
  // and the cost (3) with what it picks (Algorithm 2's objective there)
  bool segments_consistent = true;
  Eigen::VectorXi segments;
  double consistent_cost = 0.0;

  bool second_order(double tol = 1e-6) const {
    return min_reduced_eigenvalue >= -tol * std::max(1.0, std::abs(max_reduced_eigenvalue));
  }
};

KktCheck check_kkt(const Ocp& ocp, const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                   const KktOptions& options = {});

// NLopt's options for the third solver (reference::solve_with_nlopt runs
// CCSAQ with them): tighter tolerances than the SLSQP reference's, a shorter cap
inline reference::SlsqpOptions third_solver_options() {
  reference::SlsqpOptions o;
  o.ftol_rel = 1e-15;
  o.xtol_rel = 1e-13;
  o.constraint_tol = 1e-12;
  o.max_evaluations = 10000;
  o.max_time_s = 5.0;
  return o;
}

struct ThirdSolverResult {
  Eigen::VectorXd mu;
  double cost = 0.0;
  std::string status;
  int evaluations = 0;
  double moved = 0.0;      // ||mu - mu0||_inf
  double violation = 0.0;  // of the solver's own last point, before a projection
};

// NLopt's LD_CCSAQ on (14) from mu0; its last point is projected onto
// (14b,c) (least squares) where it is outside, and cost is taken there
ThirdSolverResult solve_with_ccsaq(const Ocp& ocp, const OcpInput& in,
                                   const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                   const reference::SlsqpOptions& options = third_solver_options());

// the exact-Hessian step of check_kkt (on a kink, that of the piece that
// gains most; the active rows and kinks as bounds), a feasible backtracking
// line search, repeated: a fourth method, one that also moves along a kink
ThirdSolverResult solve_with_exact_newton(const Ocp& ocp, const OcpInput& in,
                                          const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                          int max_iterations = 30, const KktOptions& options = {});

enum class GapVerdict {
  different_local_minimum,  // both points pass the checks; they differ
  ours_not_stationary,      // ours fails them or the third solver moves downhill: fixable
  reference_not_minimum,    // ours passes, the reference's point does not (yet is lower)
};
const char* to_string(GapVerdict v);

// one instance above the gap threshold, both solutions checked
struct GapCase {
  size_t instance = 0;
  std::string reference;  // "IPOPT" or "SLSQP": the lower of the two
  double scale = 1.0;     // |best cost|, what the gap is relative to
  double ours_cost = 0.0, ref_cost = 0.0;
  double gap = 0.0;  // (ours - ref) / scale
  // a point passes when it is feasible, the Newton step and the third
  // solver would gain less than a small fraction of the gap there, no bound
  // pulls the wrong way and the reduced Hessian is positive semidefinite
  bool ours_local_minimum = false, ref_local_minimum = false;
  KktCheck ours, ref;
  ThirdSolverResult third_from_ours, third_from_ref;    // CCSAQ
  ThirdSolverResult newton_from_ours, newton_from_ref;  // solve_with_exact_newton
  double max_du = 0.0;                                  // ||mu_ours - mu_ref||_inf, rad/s^2
  int active_differ = 0;     // rows active at one point and not at the other
  int segments_differ = 0;   // stages where Algorithm 1 picks different segments at the two points
  double max_dlambda = 0.0;  // m: largest difference of a stage's lambda
  GapVerdict verdict = GapVerdict::ours_not_stationary;
  std::string why;  // the numbers the verdict rests on, in words
};

struct GapOptions {
  KktOptions kkt;
  reference::SlsqpOptions third = third_solver_options();
  // a point is not a local minimum when the exact-Hessian step would lower
  // its cost by more than this fraction of the gap, or the third solver by
  // more than downhill_fraction of it (either floored at 1e-10 relative)
  double newton_fraction = 1e-3;
  double downhill_fraction = 0.01;
  int newton_iterations = 30;  // of solve_with_exact_newton
};

GapCase check_gap(const Ocp& ocp, const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& ours,
                  const Eigen::Ref<const Eigen::VectorXd>& ref, const std::string& reference_name,
                  double scale, const GapOptions& options = {});

}  // namespace ppfc::bench
