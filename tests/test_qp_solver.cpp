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

#include "allocation_counter.hpp"
#include "ppfc/qp_solver.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using ppfc::QpSolver;
using ppfc::QpStatus;
using ppfc::SparseRows;
using Rng = std::mt19937_64;

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Qp {
  MatrixXd H, A;
  VectorXd g, lower, upper;
  VectorXd x_star;  // known optimum, empty when unknown
};

enum class RowKind { application, dense, mixed };

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
double log_uniform(Rng& rng, double lo_exp, double hi_exp) {
  return std::pow(10.0, uniform(rng, lo_exp, hi_exp));
}
bool chance(Rng& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }
int uniform_int(Rng& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
VectorXd gaussian(Rng& rng, int n) {
  std::normal_distribution<double> normal;
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = normal(rng);
  return v;
}

// rows of the application: joint positions then velocities of a double
// integrator over the horizon, q_i = ... + dt^2 sum_j (i - j + 1/2) u_j
MatrixXd prediction_rows(int dof, int horizon, double dt) {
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
MatrixXd random_hessian(Rng& rng, int n) {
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
MatrixXd random_rows(Rng& rng, int n, int m) {
  MatrixXd A(m, n);
  for (int i = 0; i < m; ++i) A.row(i) = gaussian(rng, n).transpose() * log_uniform(rng, -3, 1);
  return A;
}

// application-like (dof x horizon variables, 2 n rows) or dense problem sizes
MatrixXd random_constraints(Rng& rng, RowKind kind, int& n) {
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
std::vector<int> independent_rows(Rng& rng, const MatrixXd& A, double fraction) {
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
Qp constructed_qp(Rng& rng, RowKind kind, double fraction) {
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
Qp plain_qp(Rng& rng, RowKind kind) {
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
void add_parallel_rows(Rng& rng, Qp& qp, int count) {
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
void add_infeasible_row(Rng& rng, Qp& qp) {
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

QpStatus solve(QpSolver& solver, const Qp& qp, int max_iterations = 500) {
  return solver.solve(qp.H, qp.g, qp.A, qp.lower, qp.upper, max_iterations);
}

struct KktTolerances {
  double primal = 1e-9;        // absolute, row units
  double stationarity = 1e-8;  // relative
  double complementarity = 1e-9;
  double solution = 1e-8;  // relative to max(1, |x*|)
};

// primal feasibility, stationarity, complementarity and dual sign
::testing::AssertionResult kkt_holds(const Qp& qp, const QpSolver& solver, std::uint64_t seed,
                                     const KktTolerances& tol = {}) {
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

}  // namespace

namespace ppfc {
// gtest prints the name in failures
void PrintTo(QpStatus status, std::ostream* os) { *os << to_string(status); }
}  // namespace ppfc

namespace {

TEST(QpSolver, StatusNames) {
  EXPECT_STREQ(ppfc::to_string(QpStatus::optimal), "optimal");
  EXPECT_STREQ(ppfc::to_string(QpStatus::infeasible), "infeasible");
  EXPECT_STREQ(ppfc::to_string(QpStatus::iteration_limit), "iteration_limit");
  EXPECT_STREQ(ppfc::to_string(QpStatus::not_convex), "not_convex");
}

TEST(QpSolver, ConstructedInstancesReachKnownOptimum) {
  const RowKind kinds[] = {RowKind::application, RowKind::dense, RowKind::mixed};
  int total_active = 0;
  for (std::uint64_t seed = 1000; seed < 1400; ++seed) {
    Rng rng(seed);
    const RowKind kind = kinds[seed % 3];
    const Qp qp = constructed_qp(rng, kind, uniform(rng, 0.0, 0.8));
    QpSolver solver(static_cast<int>(qp.A.cols()), static_cast<int>(qp.A.rows()));
    ASSERT_EQ(solve(solver, qp), QpStatus::optimal) << "seed " << seed;
    ASSERT_TRUE(kkt_holds(qp, solver, seed));
    total_active += solver.active_count();
  }
  std::printf("400 constructed instances, %.1f active constraints on average\n",
              total_active / 400.0);
}

TEST(QpSolver, PlainRandomInstancesSatisfyKkt) {
  const RowKind kinds[] = {RowKind::application, RowKind::dense, RowKind::mixed};
  for (std::uint64_t seed = 2000; seed < 2200; ++seed) {
    Rng rng(seed);
    const Qp qp = plain_qp(rng, kinds[seed % 3]);
    QpSolver solver(static_cast<int>(qp.A.cols()), static_cast<int>(qp.A.rows()));
    ASSERT_EQ(solve(solver, qp), QpStatus::optimal) << "seed " << seed;
    ASSERT_TRUE(kkt_holds(qp, solver, seed));
  }
}

TEST(QpSolver, ParallelAndDuplicatedRowsSatisfyKkt) {
  const RowKind kinds[] = {RowKind::application, RowKind::dense, RowKind::mixed};
  for (std::uint64_t seed = 2500; seed < 2700; ++seed) {
    Rng rng(seed);
    Qp qp = seed % 2 ? plain_qp(rng, kinds[seed % 3])
                     : constructed_qp(rng, kinds[seed % 3], uniform(rng, 0.0, 0.8));
    add_parallel_rows(rng, qp, uniform_int(rng, 1, 10));
    QpSolver solver(static_cast<int>(qp.A.cols()), static_cast<int>(qp.A.rows()));
    ASSERT_EQ(solve(solver, qp), QpStatus::optimal) << "seed " << seed;
    ASSERT_TRUE(kkt_holds(qp, solver, seed));
  }
}

TEST(QpSolver, RandomInfeasibleCombinationsAreInfeasible) {
  const RowKind kinds[] = {RowKind::application, RowKind::dense, RowKind::mixed};
  for (std::uint64_t seed = 2700; seed < 2800; ++seed) {
    Rng rng(seed);
    Qp qp = plain_qp(rng, kinds[seed % 3]);
    add_infeasible_row(rng, qp);
    QpSolver solver(static_cast<int>(qp.A.cols()), static_cast<int>(qp.A.rows()));
    EXPECT_EQ(solve(solver, qp), QpStatus::infeasible) << "seed " << seed;
  }
}

// x1 >= 1 and x1 <= 0 through two different rows
TEST(QpSolver, OppositeBoundsAreInfeasible) {
  Qp qp;
  qp.H = MatrixXd::Identity(3, 3);
  qp.g = VectorXd::Zero(3);
  qp.A = MatrixXd::Zero(2, 3);
  qp.A(0, 0) = 1.0;
  qp.A(1, 0) = 2.0;
  qp.lower = VectorXd::Constant(2, -kInf);
  qp.upper = VectorXd::Constant(2, kInf);
  qp.lower[0] = 1.0;
  qp.upper[1] = 0.0;
  QpSolver solver(3, 2);
  EXPECT_EQ(solve(solver, qp), QpStatus::infeasible);
}

// a x >= 1, b x >= 1, -(a + b) x >= 1 sum to 0 >= 3
TEST(QpSolver, DependentCombinationIsInfeasible) {
  Rng rng(7);
  const int n = 56;
  Qp qp;
  qp.H = random_hessian(rng, n);
  qp.g = gaussian(rng, n);
  qp.A = random_rows(rng, n, 112);
  qp.lower = VectorXd::Constant(112, -kInf);
  qp.upper = VectorXd::Constant(112, kInf);
  qp.A.row(40) = -(qp.A.row(10) + qp.A.row(20));
  qp.lower[10] = qp.lower[20] = qp.lower[40] = 1.0;
  QpSolver solver(n, 112);
  EXPECT_EQ(solve(solver, qp), QpStatus::infeasible);
}

TEST(QpSolver, LowerAboveUpperIsInfeasible) {
  QpSolver solver(2, 1);
  const MatrixXd A = MatrixXd::Ones(1, 2);
  EXPECT_EQ(solver.solve(MatrixXd::Identity(2, 2), VectorXd::Zero(2), A, VectorXd::Constant(1, 1.0),
                         VectorXd::Constant(1, 0.5)),
            QpStatus::infeasible);
}

TEST(QpSolver, ZeroRowsAreCheckedOnce) {
  QpSolver solver(2, 2);
  MatrixXd A = MatrixXd::Zero(2, 2);
  A(1, 1) = 1.0;
  const VectorXd g = -VectorXd::Ones(2);
  VectorXd lower(2), upper(2);
  lower << -1.0, -kInf;
  upper << 1.0, 0.5;
  ASSERT_EQ(solver.solve(MatrixXd::Identity(2, 2), g, A, lower, upper), QpStatus::optimal);
  EXPECT_NEAR(solver.x()[0], 1.0, 1e-15);
  EXPECT_NEAR(solver.x()[1], 0.5, 1e-15);
  lower[0] = 0.1;
  EXPECT_EQ(solver.solve(MatrixXd::Identity(2, 2), g, A, lower, upper), QpStatus::infeasible);
}

TEST(QpSolver, NonPositiveDefiniteHessianIsNotConvex) {
  Rng rng(3);
  Qp qp = plain_qp(rng, RowKind::application);
  const int n = static_cast<int>(qp.A.cols());
  QpSolver solver(n, static_cast<int>(qp.A.rows()));
  qp.H(n / 2, n / 2) = -1.0;
  EXPECT_EQ(solve(solver, qp), QpStatus::not_convex);
  qp.H.setZero();
  EXPECT_EQ(solve(solver, qp), QpStatus::not_convex);
}

// min 0.5 |x - c|^2 over one-sided and free rows: the clamp of c
TEST(QpSolver, UnboundedSidesAndFreeRows) {
  const int n = 4;
  Qp qp;
  qp.H = MatrixXd::Identity(n, n);
  VectorXd c(n);
  c << 2.0, -2.0, 0.3, 5.0;
  qp.g = -c;
  qp.A = MatrixXd::Identity(n, n);
  qp.lower.resize(n);
  qp.upper.resize(n);
  qp.lower << -kInf, -1.0, -kInf, -kInf;  // x0 <= 1, x1 >= -1, x2 free, x3 <= 4
  qp.upper << 1.0, kInf, kInf, 4.0;
  QpSolver solver(n, n);
  ASSERT_EQ(solve(solver, qp), QpStatus::optimal);
  VectorXd expected(n), y(n);
  expected << 1.0, -1.0, 0.3, 4.0;
  y << -1.0, 1.0, 0.0, -1.0;
  EXPECT_LE((solver.x() - expected).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_LE((solver.multipliers() - y).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_EQ(solver.active_count(), 3);
  EXPECT_TRUE(kkt_holds(qp, solver, 0));
}

// lower == upper: an equality whose multiplier may take either sign
TEST(QpSolver, EqualityRows) {
  const int n = 3;
  Qp qp;
  qp.H = MatrixXd::Identity(n, n);
  qp.g = VectorXd::Zero(n);
  qp.A = MatrixXd::Ones(2, n);
  qp.A(1, 2) = -1.0;
  qp.lower = VectorXd::Constant(2, 3.0);
  qp.upper = qp.lower;
  qp.lower[1] = qp.upper[1] = -1.0;
  QpSolver solver(n, 2);
  ASSERT_EQ(solve(solver, qp), QpStatus::optimal);
  EXPECT_LE((qp.A * solver.x() - qp.lower).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_TRUE(kkt_holds(qp, solver, 0));
  qp.g = -10.0 * VectorXd::Ones(n);
  ASSERT_EQ(solve(solver, qp), QpStatus::optimal);
  EXPECT_TRUE(kkt_holds(qp, solver, 0));
}

TEST(QpSolver, IterationLimit) {
  Rng rng(11);
  Qp qp = constructed_qp(rng, RowKind::application, 0.5);
  QpSolver solver(static_cast<int>(qp.A.cols()), static_cast<int>(qp.A.rows()));
  ASSERT_EQ(solve(solver, qp), QpStatus::optimal);
  ASSERT_GT(solver.iterations(), 2);
  const int needed = solver.iterations();
  solver.clear_warm_start();
  EXPECT_EQ(solve(solver, qp, 2), QpStatus::iteration_limit);
  EXPECT_EQ(solver.iterations(), 2);
  solver.clear_warm_start();
  EXPECT_EQ(solve(solver, qp, needed), QpStatus::optimal);
}

// a problem like the SQP's next one: H, g and the bounds moved a little
Qp perturbed(const Qp& base, Rng& rng, double size) {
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

TEST(QpSolver, WarmStartMatchesColdStartWithFewerIterations) {
  long cold_total = 0;
  long warm_total = 0;
  int solves = 0;
  for (std::uint64_t seed = 3000; seed < 3010; ++seed) {
    Rng rng(seed);
    Qp base;
    do {
      base = constructed_qp(rng, RowKind::application, 0.3);
    } while (base.A.cols() != 56);
    QpSolver cold(56, 112);
    QpSolver warm(56, 112);
    for (int step = 0; step < 30; ++step) {
      const Qp qp = perturbed(base, rng, 1e-3);
      cold.clear_warm_start();
      ASSERT_EQ(solve(cold, qp), QpStatus::optimal) << "seed " << seed << " step " << step;
      ASSERT_EQ(solve(warm, qp), QpStatus::optimal) << "seed " << seed << " step " << step;
      ASSERT_TRUE(kkt_holds(qp, warm, seed));
      const double scale = std::max(1.0, cold.x().lpNorm<Eigen::Infinity>());
      ASSERT_LE((warm.x() - cold.x()).lpNorm<Eigen::Infinity>(), 1e-9 * scale)
          << "seed " << seed << " step " << step;
      if (step > 0) {
        cold_total += cold.iterations();
        warm_total += warm.iterations();
        ++solves;
      }
    }
  }
  std::printf("iterations per solve over %d perturbed problems: cold %.2f, warm %.2f\n", solves,
              static_cast<double>(cold_total) / solves, static_cast<double>(warm_total) / solves);
  EXPECT_LT(warm_total, cold_total);
}

TEST(SparseRows, ProductsEqualTheDenseOnes) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const int m = 30, n = 12;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) {
      if (value(rng) > 0.4) A(i, j) = value(rng);
    }
  }
  A.row(3).setZero();  // an empty row
  SparseRows rows(m, n);
  rows.set(A);
  Eigen::VectorXd x(n), y = Eigen::VectorXd::Zero(m), ax(m), out(n);
  for (int j = 0; j < n; ++j) x(j) = value(rng);
  for (int i : {0, 3, 7, 8, 29}) y(i) = value(rng);  // multipliers of a few rows
  rows.multiply(x, ax);
  EXPECT_LT((ax - A * x).lpNorm<Eigen::Infinity>(), 1e-15);
  out = x;
  rows.subtract_transposed(y, out);
  EXPECT_LT((out - (x - A.transpose() * y)).lpNorm<Eigen::Infinity>(), 1e-15);
}

TEST(QpSolver, ReusedRowsAndFactorGiveTheSameSolution) {
  // the SQP's pattern: A fixed, H and g new at each QP (QpReuse::rows), and
  // H kept for one more (factor_and_rows): the same x and multipliers, bit
  // for bit, as a solver that computes everything again
  int checked = 0, active = 0;
  for (std::uint64_t seed = 4000; seed < 4005; ++seed) {
    Rng rng(seed);
    Qp base;
    do {
      base = constructed_qp(rng, RowKind::application, 0.3);
    } while (base.A.cols() != 56);
    QpSolver fresh(56, 112), reusing(56, 112);
    Qp qp = perturbed(base, rng, 1e-3);
    for (int step = 0; step < 20; ++step) {
      const bool same_h = step % 3 == 2;
      if (same_h) {
        // a new gradient and bounds on the last H
        const Qp next = perturbed(base, rng, 1e-3);
        qp.g = next.g;
        qp.lower = next.lower;
        qp.upper = next.upper;
      } else {
        qp = perturbed(base, rng, 1e-3);
      }
      const ppfc::QpReuse reuse =
          step == 0 ? ppfc::QpReuse::none
                    : (same_h ? ppfc::QpReuse::factor_and_rows : ppfc::QpReuse::rows);
      fresh.clear_warm_start();
      reusing.clear_warm_start();
      ASSERT_EQ(solve(fresh, qp), QpStatus::optimal) << "seed " << seed << " step " << step;
      ASSERT_EQ(reusing.solve(qp.H, qp.g, qp.A, qp.lower, qp.upper, 500, reuse), QpStatus::optimal)
          << "seed " << seed << " step " << step;
      EXPECT_TRUE(kkt_holds(qp, reusing, seed));
      for (int i = 0; i < 56; ++i) ASSERT_EQ(reusing.x()(i), fresh.x()(i)) << seed << " " << step;
      for (int i = 0; i < 112; ++i) {
        ASSERT_EQ(reusing.multipliers()(i), fresh.multipliers()(i)) << seed << " " << step;
      }
      active += reusing.active_count() > 0;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 100);
  EXPECT_GT(active, 50);  // the rows' norms matter only where a row becomes active
}

// the counter sees allocations at all, so a zero below means something
TEST(QpSolver, AllocationCounterSeesMallocAndNew) {
  if (!ppfc::test::kAllocationCounting) GTEST_SKIP() << "AddressSanitizer owns malloc here";
  long seen = 0;
  {
    ppfc::test::AllocationCounter counter;
    void* volatile p = std::malloc(64);
    std::free(p);
    auto* q = new std::vector<double>(100);
    delete q;
    Eigen::VectorXd* v = new Eigen::VectorXd(100);
    delete v;
    seen = counter.count();
  }
  EXPECT_GE(seen, 3);
}

TEST(QpSolver, SolveDoesNotAllocate) {
  Rng rng(4000);
  Qp base;
  do {
    base = constructed_qp(rng, RowKind::mixed, 0.4);
  } while (base.A.cols() != 56);
  std::vector<Qp> problems;
  for (int i = 0; i < 100; ++i) problems.push_back(perturbed(base, rng, 1e-2));
  problems[50].lower[3] = problems[50].upper[3] + 1.0;  // infeasible
  problems[60].H(0, 0) = -1.0;                          // not convex
  QpSolver solver(56, 112);
  ASSERT_EQ(solve(solver, base), QpStatus::optimal);
  int optimal = 0;
  long allocations = 0;
  {
    ppfc::test::AllocationCounter counter;
    for (int i = 0; i < 100; ++i) {
      if (i % 3 == 0) solver.clear_warm_start();
      optimal += solve(solver, problems[i]) == QpStatus::optimal;
    }
    allocations = counter.count();
  }
  if (ppfc::test::kAllocationCounting) {
    EXPECT_EQ(allocations, 0);
  }
  EXPECT_EQ(optimal, 98);
}

}  // namespace
