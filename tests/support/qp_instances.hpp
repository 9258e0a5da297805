#pragma once

// QP instances for test_qp_solver.cpp: constructed ones with a known optimum,
// plain random ones, rows of the application's shape (joint predictions),
// parallel, duplicated and infeasible rows, and the KKT conditions a solution
// must meet.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <ostream>
#include <random>
#include <sstream>
#include <vector>

#include "ppfc/qp_solver.hpp"

namespace ppfc::test::qp {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using ppfc::QpSolver;
using ppfc::QpStatus;
using ppfc::SparseRows;
using Rng = std::mt19937_64;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Qp {
  MatrixXd H, A;
  VectorXd g, lower, upper;
  VectorXd x_star;  // known optimum, empty when unknown
};

enum class RowKind { application, dense, mixed };

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline double log_uniform(Rng& rng, double lo_exp, double hi_exp) {
  return std::pow(10.0, uniform(rng, lo_exp, hi_exp));
}
bool chance(Rng& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }
inline int uniform_int(Rng& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
inline VectorXd gaussian(Rng& rng, int n) {
  std::normal_distribution<double> normal;
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = normal(rng);
  return v;
}

// rows of the application: joint positions then velocities of a double
// integrator over the horizon, q_i = ... + dt^2 sum_j (i - j + 1/2) u_j
inline MatrixXd prediction_rows(int dof, int horizon, double dt) {
  const int n = dof * horizon;
  MatrixXd A = MatrixXd::Zero(2 * n, n);
  for (int i = 0; i < horizon; ++i) {
    for (int j = 0; j <= i; ++j) {
      for (int k = 0; k < dof; ++k) {
        A(i * dof + k, j * dof + k) = dt * dt * (i - j + 0.5);
        A(n + i * dof + k, j * dof + k) = dt;
      }
    }
  }
  return A;
}

// Gauss-Newton part plus positive diagonal, with a diagonal scaling that
// spreads the entries over ~1e-8 .. 1e2
inline MatrixXd random_hessian(Rng& rng, int n) {
  const int k = uniform_int(rng, 1, n);
  MatrixXd G(k, n);
  for (int i = 0; i < k; ++i) G.row(i) = gaussian(rng, n).transpose();
  MatrixXd M = G.transpose() * G / k;
  for (int i = 0; i < n; ++i) M(i, i) += log_uniform(rng, -2, 0);
  VectorXd D(n);
  for (int i = 0; i < n; ++i) D[i] = log_uniform(rng, -3, 1);
  return D.asDiagonal() * M * D.asDiagonal();
}

// dense rows of norms from ~1e-3 to ~1e2
inline MatrixXd random_rows(Rng& rng, int n, int m) {
  MatrixXd A(m, n);
  for (int i = 0; i < m; ++i) A.row(i) = gaussian(rng, n).transpose() * log_uniform(rng, -3, 1);
  return A;
}

// application-like (dof x horizon variables, 2 n rows) or dense problem sizes
inline MatrixXd random_constraints(Rng& rng, RowKind kind, int& n) {
  if (kind == RowKind::dense) {
    n = uniform_int(rng, 1, 56);
    return random_rows(rng, n, uniform_int(rng, 1, 112));
  }
  const bool full = chance(rng, 0.4);
  const int dof = full ? 7 : uniform_int(rng, 1, 7);
  const int horizon = full ? 8 : uniform_int(rng, 1, 8);
  n = dof * horizon;
  MatrixXd A = prediction_rows(dof, horizon, 0.01);
  if (kind == RowKind::mixed) {
    // replace a few rows by dense ones
    for (int i = 0; i < A.rows(); ++i) {
      if (chance(rng, 0.2)) A.row(i) = gaussian(rng, n).transpose() * log_uniform(rng, -3, 0);
    }
  }
  return A;
}

// rows picked at random that are well independent of each other
inline std::vector<int> independent_rows(Rng& rng, const MatrixXd& A, double fraction) {
  std::vector<int> order(A.rows());
  for (int i = 0; i < A.rows(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  MatrixXd basis(A.cols(), 0);
  std::vector<int> picked;
  for (int i : order) {
    if (!chance(rng, fraction) || basis.cols() == A.cols()) continue;
    VectorXd v = A.row(i).transpose().normalized();
    for (int pass = 0; pass < 2; ++pass) v -= basis * (basis.transpose() * v);
    if (v.norm() < 0.05) continue;
    basis.conservativeResize(Eigen::NoChange, basis.cols() + 1);
    basis.col(basis.cols() - 1) = v.normalized();
    picked.push_back(i);
  }
  return picked;
}

// choose x*, the active rows and their multipliers y*, then g = A^T y* - H x*
inline Qp constructed_qp(Rng& rng, RowKind kind, double fraction) {
  Qp qp;
  int n = 0;
  qp.A = random_constraints(rng, kind, n);
  const int m = static_cast<int>(qp.A.rows());
  qp.H = random_hessian(rng, n);
  qp.x_star = 3.0 * gaussian(rng, n);
  const VectorXd ax = qp.A * qp.x_star;
  VectorXd y = VectorXd::Zero(m);
  qp.lower.resize(m);
  qp.upper.resize(m);
  // inactive rows: strictly inside, or unbounded on a side
  for (int i = 0; i < m; ++i) {
    const double r = qp.A.row(i).norm();
    qp.lower[i] = chance(rng, 0.2) ? -kInf : ax[i] - r * log_uniform(rng, -3, 1);
    qp.upper[i] = chance(rng, 0.2) ? kInf : ax[i] + r * log_uniform(rng, -3, 1);
  }
  // active rows: at the bound, with a multiplier of the right sign (or zero)
  for (int i : independent_rows(rng, qp.A, fraction)) {
    const double r = qp.A.row(i).norm();
    const int side = chance(rng, 0.5) ? 1 : -1;
    const double magnitude = chance(rng, 0.1) ? 0.0 : log_uniform(rng, -2, 1);
    y[i] = side * magnitude / r;
    const double other = chance(rng, 0.15)  ? 0.0
                         : chance(rng, 0.3) ? kInf
                                            : r * log_uniform(rng, -2, 1);
    if (side > 0) {
      qp.lower[i] = ax[i];
      qp.upper[i] = ax[i] + other;
    } else {
      qp.upper[i] = ax[i];
      qp.lower[i] = ax[i] - other;
    }
  }
  qp.g = qp.A.transpose() * y - qp.H * qp.x_star;
  return qp;
}

// random unconstrained minimum and bounds around a random point (so
// feasible), optimum unknown
// constructed_qp drawn again until it has n variables (the application's
// 56: 7 joints, 8 stages)
inline Qp constructed_qp_of_size(Rng& rng, RowKind kind, double fraction, int n) {
  Qp qp;
  do {
    qp = constructed_qp(rng, kind, fraction);
  } while (qp.A.cols() != n);
  return qp;
}

inline Qp plain_qp(Rng& rng, RowKind kind) {
  Qp qp;
  int n = 0;
  qp.A = random_constraints(rng, kind, n);
  const int m = static_cast<int>(qp.A.rows());
  qp.H = random_hessian(rng, n);
  qp.g = -qp.H * gaussian(rng, n) * log_uniform(rng, 0, 1.5);
  const VectorXd ax = qp.A * (gaussian(rng, n) * 0.5);
  qp.lower.resize(m);
  qp.upper.resize(m);
  for (int i = 0; i < m; ++i) {
    const double r = qp.A.row(i).norm();
    qp.lower[i] = chance(rng, 0.2) ? -kInf : ax[i] - r * uniform(rng, 0.0, 1.0);
    qp.upper[i] = chance(rng, 0.2) ? kInf : ax[i] + r * uniform(rng, 0.0, 1.0);
  }
  return qp;
}

// append scaled copies of random rows (parallel normals, duplicated
// equalities, degenerate vertices); a copy keeps the bounds or loosens one
inline void add_parallel_rows(Rng& rng, Qp& qp, int count) {
  const int m = static_cast<int>(qp.A.rows());
  qp.A.conservativeResize(m + count, Eigen::NoChange);
  qp.lower.conservativeResize(m + count);
  qp.upper.conservativeResize(m + count);
  for (int e = m; e < m + count; ++e) {
    const int source = uniform_int(rng, 0, m - 1);
    const double f = chance(rng, 0.5) ? 1.0 : (chance(rng, 0.5) ? -1 : 1) * log_uniform(rng, -1, 1);
    qp.A.row(e) = f * qp.A.row(source);
    qp.lower[e] = f > 0 ? f * qp.lower[source] : f * qp.upper[source];
    qp.upper[e] = f > 0 ? f * qp.upper[source] : f * qp.lower[source];
    if (chance(rng, 0.5)) qp.lower[e] -= 1e-3 * std::abs(f);
  }
}

// rows a_1 .. a_k with lower bounds and c = -(a_1 + ... + a_k) with
// lower bound l_c: summing gives 0 >= l_1 + ... + l_k + l_c > 0
inline void add_infeasible_row(Rng& rng, Qp& qp) {
  const int m = static_cast<int>(qp.A.rows());
  const int n = static_cast<int>(qp.A.cols());
  qp.A.conservativeResize(m + 1, Eigen::NoChange);
  qp.lower.conservativeResize(m + 1);
  qp.upper.conservativeResize(m + 1);
  qp.A.row(m).setZero();
  double sum = 0.0;
  for (int k = uniform_int(rng, 1, std::min(5, m)); k > 0; --k) {
    const int i = uniform_int(rng, 0, m - 1);
    if (!std::isfinite(qp.lower[i])) {
      qp.lower[i] = std::isfinite(qp.upper[i]) ? qp.upper[i] - 1.0 : -1.0;
    }
    qp.A.row(m) -= qp.A.row(i);
    sum += qp.lower[i];
  }
  if (qp.A.row(m).norm() == 0.0) qp.A.row(m) = gaussian(rng, n).transpose();
  qp.lower[m] = -sum + 1e-3 * qp.A.row(m).norm();
  qp.upper[m] = kInf;
}

// a problem like the SQP's next one: H, g and the bounds moved a little
inline Qp perturbed(const Qp& base, Rng& rng, double size) {
  Qp qp = base;
  qp.x_star.resize(0);
  const int n = static_cast<int>(qp.H.rows());
  const VectorXd scaling = VectorXd::Ones(n) + size * gaussian(rng, n);
  qp.H = scaling.asDiagonal() * base.H * scaling.asDiagonal();
  qp.g += size * gaussian(rng, n).cwiseProduct(base.g.cwiseAbs());
  const VectorXd shift = size * qp.A * gaussian(rng, n);
  qp.lower += shift;
  qp.upper += shift;
  return qp;
}

inline QpStatus solve(QpSolver& solver, const Qp& qp, int max_iterations = 500) {
  return solver.solve(qp.H, qp.g, qp.A, qp.lower, qp.upper, max_iterations);
}

struct KktTolerances {
  double primal = 1e-9;        // absolute, row units
  double stationarity = 1e-8;  // relative
  double complementarity = 1e-9;
  double solution = 1e-8;  // relative to max(1, |x*|)
};

// primal feasibility, stationarity, complementarity and dual sign
inline ::testing::AssertionResult kkt_holds(const Qp& qp, const QpSolver& solver,
                                            std::uint64_t seed, const KktTolerances& tol = {}) {
  const VectorXd& x = solver.x();
  const VectorXd& y = solver.multipliers();
  const VectorXd ax = qp.A * x;
  std::ostringstream fail;
  fail << "seed " << seed << " (n " << qp.A.cols() << ", m " << qp.A.rows() << "): ";
  for (int i = 0; i < qp.A.rows(); ++i) {
    if (qp.lower[i] - ax[i] > tol.primal || ax[i] - qp.upper[i] > tol.primal) {
      fail << "row " << i << " infeasible: " << qp.lower[i] << " <= " << ax[i]
           << " <= " << qp.upper[i];
      return ::testing::AssertionFailure() << fail.str();
    }
    const double bound = y[i] > 0 ? qp.lower[i] : qp.upper[i];
    if (y[i] != 0.0 && !(std::abs(ax[i] - bound) <= tol.complementarity)) {
      fail << "row " << i << " has y " << y[i] << " but a x - bound = " << ax[i] - bound
           << " (lower " << qp.lower[i] << ", upper " << qp.upper[i] << ")";
      return ::testing::AssertionFailure() << fail.str();
    }
  }
  const VectorXd hx = qp.H * x;
  const VectorXd aty = qp.A.transpose() * y;
  const double scale = std::max({hx.lpNorm<Eigen::Infinity>(), qp.g.lpNorm<Eigen::Infinity>(),
                                 aty.lpNorm<Eigen::Infinity>(), 1e-300});
  const double stationarity = (hx + qp.g - aty).lpNorm<Eigen::Infinity>() / scale;
  if (!(stationarity <= tol.stationarity)) {
    fail << "relative stationarity residual " << stationarity;
    return ::testing::AssertionFailure() << fail.str();
  }
  if (qp.x_star.size() > 0) {
    const double error = (x - qp.x_star).lpNorm<Eigen::Infinity>() /
                         std::max(1.0, qp.x_star.lpNorm<Eigen::Infinity>());
    if (!(error <= tol.solution)) {
      fail << "relative distance to the known optimum " << error;
      return ::testing::AssertionFailure() << fail.str();
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace ppfc::test::qp

namespace ppfc {
// gtest prints the name in failures
inline void PrintTo(QpStatus status, std::ostream* os) { *os << to_string(status); }
}  // namespace ppfc
