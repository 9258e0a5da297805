#pragma once

// The dense Cholesky kernels of QpSolver (qp_solver.cpp, qp_active_set.cpp),
// inline so that each file's loops compile as they did in one. Internal to
// ppfc::controller: not installed.

#include <Eigen/Core>
#include <cmath>

namespace ppfc::detail {

// H = L L^T in place, on the lower triangle (the strict upper one is left
// as it was). Column by column, each a matrix-vector product on the columns
// already done: for n ~ 56 this is about twice as fast as Eigen's blocked LLT,
// whose panels are too small to pay for their packing. False when a pivot is
// not positive (H not positive definite to rounding).
inline bool cholesky_in_place(Eigen::MatrixXd& L) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    if (j > 0) {
      L.col(j).tail(n - j).noalias() -= L.block(j, 0, n - j, j) * L.row(j).head(j).transpose();
    }
    const double pivot = L(j, j);
    if (!(pivot > 0.0)) return false;
    const double d = std::sqrt(pivot);
    L(j, j) = d;
    L.col(j).tail(n - j - 1) /= d;
  }
  return true;
}

// x <- (L L^T)^{-1} x: forward then back substitution, both along L's columns
inline void cholesky_solve_in_place(const Eigen::MatrixXd& L, Eigen::Ref<Eigen::VectorXd> x) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    x(j) /= L(j, j);
    x.tail(n - j - 1).noalias() -= x(j) * L.col(j).tail(n - j - 1);
  }
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    x(j) = (x(j) - L.col(j).tail(n - j - 1).dot(x.tail(n - j - 1))) / L(j, j);
  }
}

}  // namespace ppfc::detail
