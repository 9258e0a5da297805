// QpSolver: known optima, KKT conditions on random and degenerate instances,
// infeasibility, warm starts, reuse of the factor and rows, and no allocation
// in solve() (the instances: tests/support/qp_instances.hpp).

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "qp_instances.hpp"

namespace {

using namespace ppfc::test::qp;

TEST(QpSolver, StatusNames) {
  EXPECT_STREQ(ppfc::to_string(QpStatus::optimal), "optimal");
  EXPECT_STREQ(ppfc::to_string(QpStatus::infeasible), "infeasible");
  EXPECT_STREQ(ppfc::to_string(QpStatus::iteration_limit), "iteration_limit");
  EXPECT_STREQ(ppfc::to_string(QpStatus::not_convex), "not_convex");
  EXPECT_STREQ(ppfc::to_string(QpStatus::time_limit), "time_limit");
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

TEST(QpSolver, WarmStartMatchesColdStartWithFewerIterations) {
  long cold_total = 0;
  long warm_total = 0;
  int solves = 0;
  for (std::uint64_t seed = 3000; seed < 3010; ++seed) {
    Rng rng(seed);
    const Qp base = constructed_qp_of_size(rng, RowKind::application, 0.3, 56);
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
    const Qp base = constructed_qp_of_size(rng, RowKind::application, 0.3, 56);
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
  const Qp base = constructed_qp_of_size(rng, RowKind::mixed, 0.4, 56);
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
