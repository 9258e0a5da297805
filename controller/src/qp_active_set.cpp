// QpSolver's active set (see qp_solver.cpp for the method): the step
// directions for a constraint to add, the QR updates that add and drop one,
// and the final polish and multipliers.

#include <cmath>

#include "dense_kernels.hpp"
#include "ppfc/qp_solver.hpp"

namespace ppfc {

namespace {

// plane rotation with [c s; -s c] [a; b] = [h; 0]; returns h
double givens(double a, double b, double& c, double& s) {
  if (b == 0.0) {
    c = 1.0;
    s = 0.0;
    return a;
  }
  if (std::abs(b) > std::abs(a)) {
    const double t = a / b;
    const double v = std::sqrt(1.0 + t * t);
    s = 1.0 / v;
    c = s * t;
    return b * v;
  }
  const double t = b / a;
  const double v = std::sqrt(1.0 + t * t);
  c = 1.0 / v;
  s = c * t;
  return a * v;
}

// columns (x, y) <- (c x + s y, c y - s x)
void rotate_columns(Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> y, double c,
                    double s) {
  double* px = x.data();
  double* py = y.data();
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double xi = px[i];
    const double yi = py[i];
    px[i] = c * xi + s * yi;
    py[i] = c * yi - s * xi;
  }
}

}  // namespace

// d = J^T n, primal direction z = J2 d2, dual direction r = R^{-1} d1
void QpSolver::step_directions(const MatrixRef& A, int row, int side) {
  if (!factor_ready_) {
    if (prepared_) {
      J_ = J0_;  // the active-set updates rotate J_: start again from L^{-T}
    } else {
      inverse_transposed_factor();
      if (keep_inverse_) {  // a prepared factor's: for the next QP on it
        J0_ = J_;
        prepared_ = true;
      }
    }
    factor_ready_ = true;
  }
  np_ = (side * inv_norm_[row]) * A.row(row).transpose();
  d_.noalias() = J_.transpose() * np_;
  const int free = n_ - q_;
  if (free > 0) {
    z_.noalias() = J_.rightCols(free) * d_.tail(free);
  } else {
    z_.setZero();
  }
  r_.head(q_) = d_.head(q_);
  R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
}

// add the constraint whose d = J^T n is in d_: rotate d2 onto its first entry
void QpSolver::append_active(int row, int side, double multiplier) {
  for (int j = n_ - 1; j > q_; --j) {
    if (d_[j] == 0.0) continue;
    double c, s;
    d_[j - 1] = givens(d_[j - 1], d_[j], c, s);
    d_[j] = 0.0;
    rotate_columns(J_.col(j - 1), J_.col(j), c, s);
  }
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  active_row_[q_] = row;
  active_side_[q_] = side;
  u_[q_] = multiplier;
  row_state_[row] = side;
  ++q_;
}

// drop active constraint k: delete R's column k, restore the triangle
void QpSolver::remove_active(int k) {
  row_state_[active_row_[k]] = 0;
  for (int j = k; j < q_ - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_row_[j] = active_row_[j + 1];
    active_side_[j] = active_side_[j + 1];
    u_[j] = u_[j + 1];
  }
  for (int j = k; j < q_ - 1; ++j) {
    double c, s;
    R_(j, j) = givens(R_(j, j), R_(j + 1, j), c, s);
    R_(j + 1, j) = 0.0;
    for (int l = j + 1; l < q_ - 1; ++l) {
      const double a = R_(j, l);
      const double b = R_(j + 1, l);
      R_(j, l) = c * a + s * b;
      R_(j + 1, l) = c * b - s * a;
    }
    rotate_columns(J_.col(j), J_.col(j + 1), c, s);
  }
  --q_;
}

// put x back on the active constraints (the steps leave rounding drift of the
// size of the largest iterate): N^T dx = -s, H-smallest dx = J1 R^{-T} (-s)
void QpSolver::restore_active() {
  for (int j = 0; j < q_; ++j) r_[j] = -slack(active_row_[j], active_side_[j]);
  R_.topLeftCorner(q_, q_).transpose().triangularView<Eigen::Lower>().solveInPlace(r_.head(q_));
  x_.noalias() += J_.leftCols(q_) * r_.head(q_);
}

// at the final active set: restore it, take one Newton step on its null
// space, dx = -J2 J2^T (H x + g), and solve H x + g = N u for the
// multipliers, u = R^{-1} J1^T (H x + g)
void QpSolver::polish(const MatrixRef& H, const VectorRef& g) {
  if (q_ == 0) {
    // no active constraint: one step of iterative refinement, dx = -H^{-1} (H x + g)
    grad_.noalias() = H * x_;
    grad_ += g;
    detail::cholesky_solve_in_place(L_, grad_);
    x_ -= grad_;
    return;
  }
  const int free = n_ - q_;
  restore_active();
  grad_.noalias() = H * x_;
  grad_ += g;
  if (free > 0) {
    r_.head(free).noalias() = J_.rightCols(free).transpose() * grad_;
    x_.noalias() -= J_.rightCols(free) * r_.head(free);
    grad_.noalias() = H * x_;
    grad_ += g;
  }
  u_.head(q_).noalias() = J_.leftCols(q_).transpose() * grad_;
  R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(u_.head(q_));
  u_.head(q_) = u_.head(q_).cwiseMax(0.0);
}

// y_i = side u / ||a_i||, so that H x + g = A^T y
void QpSolver::write_multipliers() {
  y_.setZero();
  for (int j = 0; j < q_; ++j) {
    y_[active_row_[j]] = active_side_[j] * u_[j] * inv_norm_[active_row_[j]];
  }
  active_count_ = q_;
}

}  // namespace ppfc
