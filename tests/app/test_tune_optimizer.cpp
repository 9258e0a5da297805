// ppfc-sim tune's optimiser (tune/optimizer.hpp) on a toy objective: it
// finds the known minimum with every algorithm, is deterministic, and an
// interrupted run resumes to the very same history.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "ppfc/error.hpp"
#include "tune/optimizer.hpp"
#include "tune/tune_spec.hpp"
#include "tune_test_support.hpp"

namespace ppfc::app {
namespace {

using test::kMinimum;
using test::toy;
using test::toy_bounds;

TuneOptions toy_options(int evaluations, Algorithm a = Algorithm::bobyqa) {
  TuneOptions o;
  o.algorithm = a;
  o.max_evaluations = evaluations;
  o.seed = 3;
  o.names = {"p0", "p1", "p2"};
  return o;
}

// every bit of every point and objective
bool same_history(const std::vector<HistoryRecord>& a, const std::vector<HistoryRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].x.size() != b[i].x.size() ||
        std::memcmp(a[i].x.data(), b[i].x.data(), a[i].x.size() * sizeof(double)) != 0 ||
        std::memcmp(&a[i].evaluation.objective, &b[i].evaluation.objective, sizeof(double)) != 0 ||
        a[i].evaluation.feasible != b[i].evaluation.feasible) {
      return false;
    }
  }
  return true;
}

TEST(TuneOptimizer, ToyObjectiveImprovesByAThousandAndReachesTheMinimum) {
  const TuneResult r = minimize(toy, toy_bounds(), toy_options(80));
  ASSERT_GE(r.best, 0);
  const double start = toy({1.0, 1.0, 1.0}).objective;  // 1 + 4 + 0.27
  ASSERT_GT(start, 5.0);
  // the first point is the start, exactly
  for (double x : r.history[0].x) EXPECT_EQ(x, 1.0);
  const HistoryRecord& best = r.history[r.best];
  EXPECT_TRUE(best.evaluation.feasible);
  EXPECT_LT(best.evaluation.objective, start / 1000);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(std::log10(best.x[i]), std::log10(kMinimum[i]), 0.02) << "parameter " << i;
  // the infeasible region was visited, recorded as such, and penalised above every feasible point
  int infeasible = 0;
  for (const HistoryRecord& h : r.history) {
    EXPECT_EQ(h.evaluation.feasible, h.x[0] >= 0.5);
    if (!h.evaluation.feasible) {
      ++infeasible;
      EXPECT_GT(h.evaluation.objective, kInfeasiblePenalty);
    } else {
      EXPECT_LT(h.evaluation.objective, 100.0);
    }
  }
  EXPECT_GE(infeasible, 1);
  EXPECT_LE(static_cast<int>(r.history.size()), 80);
}

TEST(TuneOptimizer, EveryAlgorithmImprovesTheToyByAHundred) {
  const double start = toy({1.0, 1.0, 1.0}).objective;
  for (Algorithm a :
       {Algorithm::bobyqa, Algorithm::sbplx, Algorithm::neldermead, Algorithm::cobyla}) {
    const TuneResult r = minimize(toy, toy_bounds(), toy_options(200, a));
    ASSERT_GE(r.best, 0) << algorithm_name(a);
    EXPECT_TRUE(r.history[r.best].evaluation.feasible) << algorithm_name(a);
    EXPECT_LT(r.history[r.best].evaluation.objective, start / 100) << algorithm_name(a);
  }
}

TEST(TuneOptimizer, InfeasiblePenaltyGrowsWithTheViolation) {
  EXPECT_GT(infeasible_objective(0.0), 1e5);
  EXPECT_LT(infeasible_objective(0.1), infeasible_objective(0.2));
}

TEST(TuneOptimizer, NormalisedCoordinatesMapOntoTheBoundsAndBack) {
  const ParameterBound log{1e-2, 1e4, true, 0};
  EXPECT_NEAR(to_unit(log, 1.0), 1.0 / 3.0, 1e-15);  // two of six decades
  EXPECT_NEAR(from_unit(log, 0.5), 10.0, 1e-12);
  EXPECT_EQ(from_unit(log, 1.0), 1e4);  // never outside the bounds
  EXPECT_EQ(to_unit(log, 1e9), 1.0);    // clipped
  const ParameterBound lin{2, 6, false, 0};
  EXPECT_DOUBLE_EQ(from_unit(lin, 0.25), 3.0);
  EXPECT_DOUBLE_EQ(to_unit(lin, 5.0), 0.75);
}

TEST(TuneOptimizer, TwoRunsGiveTheSameHistoryBitForBit) {
  const TuneResult a = minimize(toy, toy_bounds(), toy_options(40));
  const TuneResult b = minimize(toy, toy_bounds(), toy_options(40));
  ASSERT_EQ(a.history.size(), 40u);
  EXPECT_TRUE(same_history(a.history, b.history));
}

TEST(TuneOptimizer, AnInterruptedRunResumesToTheUninterruptedHistory) {
  const TuneResult whole = minimize(toy, toy_bounds(), toy_options(20));
  ASSERT_EQ(whole.history.size(), 20u);

  const TuneResult first = minimize(toy, toy_bounds(), toy_options(10));
  ASSERT_EQ(first.history.size(), 10u);
  HistoryCache cache{first.history};
  int calls = 0;
  const auto counted = [&](const std::vector<double>& x) {
    ++calls;
    return toy(x);
  };
  const TuneResult resumed = minimize(counted, toy_bounds(), toy_options(20), &cache);
  EXPECT_EQ(resumed.replayed, 10);
  EXPECT_EQ(calls, 10);  // the first ten came from the cache
  EXPECT_TRUE(same_history(resumed.history, whole.history));
  EXPECT_EQ(resumed.best, whole.best);
}

TEST(TuneOptimizer, AHistoryOfOtherPointsIsRefusedNamingTheEvaluation) {
  HistoryCache cache{minimize(toy, toy_bounds(), toy_options(10)).history};
  cache.records[4].x[1] *= 1.0000001;
  try {
    minimize(toy, toy_bounds(), toy_options(20), &cache);
    FAIL() << "a history of other points was replayed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("evaluation 4, p1"), std::string::npos) << e.what();
  }
}

TEST(TuneOptimizer, AnExceptionOfTheObjectiveIsRethrown) {
  int calls = 0;
  const auto failing = [&](const std::vector<double>& x) {
    if (++calls == 3) throw Error("the third evaluation broke");
    return toy(x);
  };
  EXPECT_THROW(minimize(failing, toy_bounds(), toy_options(20)), Error);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace ppfc::app
