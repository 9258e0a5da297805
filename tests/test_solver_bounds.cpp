// What bounds a real-time solve's work: the prepared factor's inverse formed
// only when a QP needs it (and then the same solution, bit for bit), and a
// QP cut by a time limit before an active-set iteration it has no time for,
// which the deadline mode uses to keep its feasible iterate.

#include <gtest/gtest.h>

#include "ppfc/sqp_solver.hpp"
#include "qp_instances.hpp"
#include "random_instances.hpp"

namespace ppfc {
namespace {

using namespace ppfc::test::qp;

// a clock that advances 1 us at every read: work in units of clock reads
struct CountingClock {
  static inline double now_s = 0.0;
  static inline long reads = 0;
  static double read() {
    ++reads;
    return now_s += 1e-6;
  }
};

// an instance of the application's shape with at least `active` active rows
Qp qp_with_active_rows(Rng& rng, int active) {
  for (;;) {
    const Qp qp = constructed_qp(rng, RowKind::application, 0.5);
    QpSolver probe(static_cast<int>(qp.A.cols()), static_cast<int>(qp.A.rows()));
    if (solve(probe, qp) == QpStatus::optimal && probe.active_count() >= active) return qp;
  }
}

// a real-time iteration's pattern: the factor prepared ahead, with L^{-T}
// (eager) or without it (lazy: the first QP that makes a row active forms
// it and keeps it for the next QPs on that factor); both the same x and
// multipliers, bit for bit, as a solver that computes everything again
TEST(SolverBounds, PreparedFactorsWithAndWithoutTheInverseGiveTheSameSolution) {
  int active = 0;
  for (std::uint64_t seed = 4100; seed < 4110; ++seed) {
    Rng rng(seed);
    const Qp base = constructed_qp_of_size(rng, RowKind::application, 0.3, 56);
    QpSolver fresh(56, 112), eager(56, 112), lazy(56, 112);
    for (int factor = 0; factor < 3; ++factor) {
      Qp qp = perturbed(base, rng, 1e-3);
      ASSERT_TRUE(eager.prepare(qp.H, qp.A, true));
      ASSERT_TRUE(lazy.prepare(qp.H, qp.A, false));
      for (int step = 0; step < 3; ++step) {
        const Qp next = perturbed(base, rng, 1e-3);
        qp.g = next.g;
        qp.lower = next.lower;
        qp.upper = next.upper;
        ASSERT_EQ(solve(fresh, qp), QpStatus::optimal) << seed;
        for (QpSolver* s : {&eager, &lazy}) {
          ASSERT_EQ(
              s->solve(qp.H, qp.g, qp.A, qp.lower, qp.upper, 500, ppfc::QpReuse::factor_and_rows),
              QpStatus::optimal);
          for (int i = 0; i < 56; ++i) ASSERT_EQ(s->x()(i), fresh.x()(i)) << seed;
          for (int i = 0; i < 112; ++i) {
            ASSERT_EQ(s->multipliers()(i), fresh.multipliers()(i)) << seed;
          }
        }
        active += lazy.active_count() > 0;
      }
    }
  }
  EXPECT_GT(active, 45);  // of 90 QPs: most need L^{-T}
}

TEST(SolverBounds, ATimeLimitCutsTheQpBeforeTheIterationPastIt) {
  for (std::uint64_t seed = 4200; seed < 4220; ++seed) {
    Rng rng(seed);
    const Qp qp = qp_with_active_rows(rng, 4);
    const int n = static_cast<int>(qp.A.cols()), m = static_cast<int>(qp.A.rows());
    QpSolver full(n, m), cut(n, m);
    ASSERT_EQ(solve(full, qp), QpStatus::optimal);
    ASSERT_GE(full.iterations(), 4);
    // the limit 2.5 reads ahead: two iterations start before it, the third does not
    cut.set_time_limit(&CountingClock::read, CountingClock::now_s + 2.5e-6);
    const long before = CountingClock::reads;
    EXPECT_EQ(solve(cut, qp), QpStatus::time_limit) << "seed " << seed;
    EXPECT_EQ(cut.iterations(), 2) << "seed " << seed;
    EXPECT_EQ(CountingClock::reads - before, 3) << "seed " << seed;
    // without the limit, the same solver solves it as before
    cut.set_time_limit(nullptr, 0.0);
    cut.clear_warm_start();
    ASSERT_EQ(solve(cut, qp), QpStatus::optimal) << "seed " << seed;
    EXPECT_TRUE(cut.x() == full.x()) << "seed " << seed;
  }
}

TEST(SolverBounds, AnExpiredTimeLimitLeavesAQpWithoutActiveRowsOptimal) {
  // the unconstrained minimum satisfies every row: no iteration to cut
  Rng rng(4300);
  Qp qp = constructed_qp(rng, RowKind::application, 0.0);
  const int n = static_cast<int>(qp.A.cols()), m = static_cast<int>(qp.A.rows());
  QpSolver solver(n, m), reference(n, m);
  ASSERT_EQ(solve(reference, qp), QpStatus::optimal);
  ASSERT_EQ(reference.active_count(), 0);
  solver.set_time_limit(&CountingClock::read, -1.0);
  EXPECT_EQ(solve(solver, qp), QpStatus::optimal);
  EXPECT_TRUE(solver.x() == reference.x());
}

// the deadline mode from a feasible guess whose first QP makes limits
// active, the deadline passing inside that QP: the solve ends at once with
// the guess, feasible, and fewer QP iterations than the QP needed
TEST(SolverBounds, TheDeadlineCutsTheFirstQpAndKeepsTheFeasibleGuess) {
  int cut = 0;
  for (unsigned seed = 1; seed <= 60 && cut < 5; ++seed) {
    test::InstanceOptions io;
    io.limits = seed % 2 ? test::LimitScenario::position : test::LimitScenario::velocity;
    const test::RandomInstance t = test::random_instance(seed, io);
    SolverOptions o;
    o.time_limit_s = std::numeric_limits<double>::infinity();
    o.mode = SolveMode::deadline;
    // the first QP alone: one SQP iteration of one outer iteration, with no
    // deadline (it reads the real clock, which a sanitizer build slows)
    SolverOptions first = o;
    first.max_sqp_iterations = first.max_outer_iterations = 1;
    first.deadline_s = std::numeric_limits<double>::infinity();
    SqpSolver whole(t.ocp, first);
    // the guess: the random one moved into (14b,c)
    Eigen::VectorXd guess = t.mu;
    if (whole.project_feasible(t.input, guess) != QpStatus::optimal) continue;
    if (whole.constraint_violation(t.input, guess) > 1e-12) continue;
    Eigen::VectorXd mu = guess;
    const SolveStats all = whole.solve(t.input, mu);
    if (!usable(all.status) || all.qp_iterations < 3) continue;
    // reads before the first QP's first iteration: the solve's start and
    // the loop's two checks; the deadline 1.5 reads into the QP
    o.deadline_s = 4.5e-6;
    SqpSolver solver(t.ocp, o);
    solver.set_clock(&CountingClock::read);
    mu = guess;
    const SolveStats& st = solver.solve(t.input, mu);
    EXPECT_EQ(st.status, SolveStatus::time_limit) << "seed " << seed;
    EXPECT_EQ(st.sqp_iterations, 1) << "seed " << seed;
    EXPECT_LT(st.qp_iterations, all.qp_iterations) << "seed " << seed;
    EXPECT_TRUE(mu == guess) << "seed " << seed;
    EXPECT_LE(solver.constraint_violation(t.input, mu), 1e-12) << "seed " << seed;
    ++cut;
  }
  EXPECT_EQ(cut, 5);
}

}  // namespace
}  // namespace ppfc
