// Dual active-set method of Goldfarb and Idnani (1983) for
//
//   min 0.5 x^T H x + g^T x   s.t.   lower <= A x <= upper.
//
// Why this method for the SQP's subproblem:
// - the QP is small and dense (56 variables, 112 rows, 224 one-sided
//   inequalities), so dense factorisations beat sparse or first-order solvers;
// - an active-set method ends on a vertex of its active set: every inequality
//   holds to rounding on exit, which the caller needs (joint limits to 1e-9),
//   where an ADMM or interior-point iterate is only feasible to a tolerance;
// - the dual method starts from the unconstrained minimum -H^{-1} g, so it
//   needs no feasible starting point (no phase one) and detects infeasibility;
// - warm start is cheap: re-adding the previous active set costs one
//   rank-one QR update each, and no drops are needed when it is still right;
// - each active-set change is O(n^2) (Givens rotations on J = L^{-T} Q and R),
//   one Cholesky of H per solve is O(n^3 / 3), and all of it works in buffers
//   sized in the constructor, so solve() never allocates.
//
// Conventions. Row i of A is divided by its norm (rows of the application are
// joint predictions with coefficients from 5e-5 to 1e-2), so "most violated"
// and the feasibility tolerance compare distances in x. Each row gives two
// one-sided constraints side * a_i^T x >= side * bound, side = +1 for the lower
// bound, -1 for the upper one. A row with lower == upper acts as an equality:
// once one side is active the other one is satisfied to rounding, so at most
// one side of a row is ever in the active set. A row of zeros is checked once
// (lower <= 0 <= upper) and otherwise ignored; lower > upper, lower = +inf and
// upper = -inf are infeasible.
//
// Warm start: an optimal solve keeps its active set (row, side, in the order
// of R's columns); the next solve adds those first, each only if it is
// violated at the current iterate (so each is a plain GI step), then goes on
// with the most violated constraint. A solve that is not optimal keeps the
// warm start it had.

#include "ppfc/qp_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dense_kernels.hpp"

namespace ppfc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// feasibility tolerance, relative to max(1, |bound|, ||x||) in normalised rows
constexpr double kFeasibilityTol = 1e-12;
// a new normal is dependent on the active ones when ||d2|| <= this * ||d||
// (rounding in d grows like sqrt(cond(H)); 1e-10 was seen to be too tight)
constexpr double kDependenceTol = 1e-8;
// an entry of the dual direction r below this * max |r| counts as zero
constexpr double kDualZeroTol = 1e-10;

}  // namespace

SparseRows::SparseRows(int m, int n) : start_(m + 1), column_(m * n), value_(m * n) {}

void SparseRows::set(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  eigen_assert(A.rows() + 1 == start_.size() && A.size() <= value_.size());
  int k = 0;
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    start_[i] = k;
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
      if (A(i, j) != 0.0) {
        column_[k] = static_cast<int>(j);
        value_[k++] = A(i, j);
      }
    }
  }
  start_[A.rows()] = k;
}

double SparseRows::row_dot(int row, const Eigen::Ref<const Eigen::VectorXd>& x) const {
  double sum = 0.0;
  for (int k = start_[row]; k < start_[row + 1]; ++k) sum += value_[k] * x[column_[k]];
  return sum;
}

void SparseRows::multiply(const Eigen::Ref<const Eigen::VectorXd>& x,
                          Eigen::Ref<Eigen::VectorXd> out) const {
  for (Eigen::Index i = 0; i + 1 < start_.size(); ++i) out[i] = row_dot(static_cast<int>(i), x);
}

void SparseRows::subtract_transposed(const Eigen::Ref<const Eigen::VectorXd>& y,
                                     Eigen::Ref<Eigen::VectorXd> out) const {
  for (Eigen::Index i = 0; i + 1 < start_.size(); ++i) {
    if (y[i] == 0.0) continue;
    for (int k = start_[i]; k < start_[i + 1]; ++k) out[column_[k]] -= value_[k] * y[i];
  }
}

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::optimal:
      return "optimal";
    case QpStatus::infeasible:
      return "infeasible";
    case QpStatus::iteration_limit:
      return "iteration_limit";
    case QpStatus::not_convex:
      return "not_convex";
    case QpStatus::time_limit:
      return "time_limit";
  }
  return "unknown";
}

QpSolver::QpSolver(int n, int m)
    : n_(n),
      m_(m),
      x_(Eigen::VectorXd::Zero(n)),
      y_(Eigen::VectorXd::Zero(m)),
      L_(n, n),
      J_(n, n),
      J0_(n, n),
      R_(n, n),
      sparse_(m, n),
      inv_norm_(m),
      lower_s_(m),
      upper_s_(m),
      row_norm_(m),
      ax_(m),
      np_(n),
      d_(n),
      z_(n),
      r_(n),
      u_(n),
      grad_(n),
      row_state_(m),
      active_row_(n),
      active_side_(n),
      warm_row_(n),
      warm_side_(n) {}

void QpSolver::clear_warm_start() { warm_count_ = 0; }

QpStatus QpSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                         const Eigen::Ref<const Eigen::VectorXd>& g,
                         const Eigen::Ref<const Eigen::MatrixXd>& A,
                         const Eigen::Ref<const Eigen::VectorXd>& lower,
                         const Eigen::Ref<const Eigen::VectorXd>& upper, int max_iterations,
                         QpReuse reuse) {
  eigen_assert(H.rows() == n_ && H.cols() == n_ && g.size() == n_);
  eigen_assert(A.rows() == m_ && A.cols() == n_ && lower.size() == m_ && upper.size() == m_);
  iterations_ = 0;
  active_count_ = 0;
  q_ = 0;
  y_.setZero();

  if (!factorise(H, A, reuse)) return QpStatus::not_convex;

  // unconstrained minimum x = -H^{-1} g
  x_ = -g;
  detail::cholesky_solve_in_place(L_, x_);
  // H positive definite to rounding only (x overflows): treat as not convex
  if (!x_.allFinite()) return QpStatus::not_convex;
  if (!normalise_rows(lower, upper)) return QpStatus::infeasible;
  return add_violated(H, g, A, max_iterations);
}

// H = L L^T; J = L^{-T} is formed only when a constraint is first added,
// since often none is (the unconstrained step already satisfies them all).
// Reused, L and the row norms are those of the last solve that made them.
// False when H is not positive definite.
bool QpSolver::factorise(const MatrixRef& H, const MatrixRef& A, QpReuse reuse) {
  if (reuse == QpReuse::none || !rows_ready_) {
    row_norm_.setZero();
    for (int j = 0; j < n_; ++j) row_norm_ += A.col(j).cwiseAbs2();
    row_norm_ = row_norm_.cwiseSqrt();
    sparse_.set(A);
    rows_ready_ = true;
  }
  if (reuse != QpReuse::factor_and_rows || !factored_) {
    factored_ = false;
    prepared_ = false;
    keep_inverse_ = false;
    L_ = H;
    if (!detail::cholesky_in_place(L_)) return false;
    factored_ = true;
  }
  factor_ready_ = false;
  return true;
}

bool QpSolver::prepare(const MatrixRef& H, const MatrixRef& A, bool with_inverse) {
  if (!factorise(H, A, QpReuse::rows)) return false;
  keep_inverse_ = true;
  if (with_inverse) {
    inverse_transposed_factor();
    J0_ = J_;
    prepared_ = true;
  }
  return true;
}

// the GI iterations from the unconstrained minimum: the previous active set
// first, in its order, then the most violated constraint, until none is
// violated after the polish; an optimal end keeps the active set for the
// next warm start
QpStatus QpSolver::add_violated(const MatrixRef& H, const VectorRef& g, const MatrixRef& A,
                                int max_iterations) {
  int next_warm = 0;
  int skipped = 0;
  bool polished = false;
  for (;;) {
    int row = -1;
    int side = 0;
    while (next_warm < warm_count_ && row < 0) {
      const int w = next_warm++;
      if (row_state_[warm_row_[w]] == 0 && violated(warm_row_[w], warm_side_[w])) {
        row = warm_row_[w];
        side = warm_side_[w];
      }
    }
    if (row < 0 && !most_violated(row, side)) {
      if (polished) break;
      polish(H, g);
      polished = true;
      continue;
    }
    const AddOutcome result = add_constraint(A, row, side, max_iterations);
    // a skip leaves the active constraints exact, so it cannot repeat for
    // long; it costs what an iteration costs, so it counts against the bound
    if (result == AddOutcome::skipped && ++skipped <= m_ &&
        iterations_ + skipped < max_iterations) {
      continue;
    }
    if (result != AddOutcome::added) {
      write_multipliers();
      if (result == AddOutcome::infeasible) return QpStatus::infeasible;
      return result == AddOutcome::time_limit ? QpStatus::time_limit : QpStatus::iteration_limit;
    }
  }

  write_multipliers();
  warm_count_ = q_;
  warm_row_.head(q_) = active_row_.head(q_);
  warm_side_.head(q_) = active_side_.head(q_);
  return QpStatus::optimal;
}

// J = L^{-T}: solve L X = I by blocks of columns, block j0 only on rows
// j0.. (X is lower triangular), then transpose
void QpSolver::inverse_transposed_factor() {
  constexpr int kBlock = 16;
  J_.setIdentity();
  for (int j0 = 0; j0 < n_; j0 += kBlock) {
    const int rows = n_ - j0;
    L_.bottomRightCorner(rows, rows)
        .triangularView<Eigen::Lower>()
        .solveInPlace(J_.block(j0, j0, rows, std::min(kBlock, rows)));
  }
  J_.transposeInPlace();
}

// scaled bounds; false when a row can never hold
bool QpSolver::normalise_rows(const VectorRef& lower, const VectorRef& upper) {
  for (int i = 0; i < m_; ++i) {
    if (!(lower[i] <= upper[i]) || lower[i] == kInf || upper[i] == -kInf) return false;
    const double norm = row_norm_[i];
    if (norm == 0.0) {
      if (lower[i] > 0.0 || upper[i] < 0.0) return false;
      row_state_[i] = 2;
      inv_norm_[i] = 0.0;
      continue;
    }
    row_state_[i] = 0;
    inv_norm_[i] = 1.0 / norm;
    lower_s_[i] = lower[i] / norm;
    upper_s_[i] = upper[i] / norm;
  }
  return true;
}

// side * (a_i^T x - bound_i) / |a_i|, in units of x: negative when violated
double QpSolver::slack(int row, int side) const {
  const double ax = sparse_.row_dot(row, x_) * inv_norm_[row];
  return side > 0 ? ax - lower_s_[row] : upper_s_[row] - ax;
}

double QpSolver::tolerance(int row, int side, double x_norm) const {
  const double bound = side > 0 ? lower_s_[row] : upper_s_[row];
  return kFeasibilityTol * std::max({1.0, std::abs(bound), x_norm});
}

bool QpSolver::violated(int row, int side) const {
  const double s = slack(row, side);
  return s < 0.0 && -s > tolerance(row, side, x_.lpNorm<Eigen::Infinity>());
}

// the free row side with the largest violation beyond tolerance
bool QpSolver::most_violated(int& row, int& side) {
  sparse_.multiply(x_, ax_);
  const double x_norm = x_.lpNorm<Eigen::Infinity>();
  double worst = 0.0;
  row = -1;
  for (int i = 0; i < m_; ++i) {
    if (row_state_[i] != 0) continue;
    const double ax = ax_[i] * inv_norm_[i];
    const double below = lower_s_[i] - ax;
    const double above = ax - upper_s_[i];
    const int s = below >= above ? 1 : -1;
    const double violation = std::max(below, above);
    if (violation > worst && violation > tolerance(i, s, x_norm)) {
      worst = violation;
      row = i;
      side = s;
    }
  }
  return row >= 0;
}

// one GI major iteration: partial steps (each dropping a constraint) until
// the full step makes (row, side) active
QpSolver::AddOutcome QpSolver::add_constraint(const MatrixRef& A, int row, int side,
                                              int max_iterations) {
  double u_new = 0.0;
  for (bool first = true;; first = false) {
    if (iterations_ >= max_iterations) return AddOutcome::iteration_limit;
    if (clock_ && clock_() > end_s_) return AddOutcome::time_limit;
    step_directions(A, row, side);

    // dual step length: the first active multiplier to reach zero (entries of
    // r at rounding level, which a dependent n gives, are taken as zero)
    int k = -1;
    double t_dual = kInf;
    const double r_min = q_ > 0 ? kDualZeroTol * r_.head(q_).cwiseAbs().maxCoeff() : 0.0;
    for (int j = 0; j < q_; ++j) {
      if (r_[j] > r_min && u_[j] / r_[j] < t_dual) {
        t_dual = u_[j] / r_[j];
        k = j;
      }
    }
    // primal step length: the one that makes the constraint active; n^T z
    // equals |d2|^2 in exact arithmetic, n^T z lands on the constraint in floating point
    const double d2 = d_.tail(n_ - q_).squaredNorm();
    const double nz = np_.dot(z_);
    const bool dependent = d2 <= kDependenceTol * kDependenceTol * d_.squaredNorm() || nz <= 0.0;
    const double t_primal = dependent ? kInf : -slack(row, side) / nz;
    if (k < 0 && dependent) {
      // no step is possible: infeasible, unless the violation was rounding
      // drift of the active constraints (a parallel row of an equality)
      if (!first) return AddOutcome::infeasible;
      restore_active();
      return violated(row, side) ? AddOutcome::infeasible : AddOutcome::skipped;
    }

    // step in x (when z != 0) and in the multipliers (u, u_new) += t (-r, 1)
    const double t = std::min(t_dual, t_primal);
    if (!dependent) x_.noalias() += t * z_;
    u_.head(q_) = (u_.head(q_) - t * r_.head(q_)).cwiseMax(0.0);
    u_new += t;
    ++iterations_;
    if (t_primal <= t_dual) {
      append_active(row, side, u_new);
      return AddOutcome::added;
    }
    u_[k] = 0.0;
    remove_active(k);
  }
}

}  // namespace ppfc
