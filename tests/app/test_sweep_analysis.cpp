// The statistics of a sweep's report against hand-computed and closed-form
// references: Spearman's rho with ties, the first-order index of a metric
// that depends on one of two parameters, where a limit's p95 is crossed in
// synthetic trials whose conditional p95 is known, and ticks that read.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "metrics/metric_facts.hpp"
#include "report/axis.hpp"
#include "sweep/limit_reach.hpp"
#include "sweep/sweep_stats.hpp"

namespace ppfc::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SweepStats, AverageRanksShareATiesMeanRank) {
  const std::vector<double> r = average_ranks({3, 1, 3, 2, 3});
  EXPECT_EQ(r, (std::vector<double>{4, 1, 4, 2, 4}));  // the 3s share ranks 3, 4, 5
}

TEST(SweepStats, SpearmanWithTiesIsPearsonOfTheMeanRanks) {
  // by hand: x ranks 1 2.5 2.5 4 5, y ranks 2 1 3.5 3.5 5; both have mean 3,
  // sum of products of deviations 7.25, sums of squares 9.5 and 9.5
  const std::vector<double> x = {1, 2, 2, 3, 4}, y = {2, 1, 3, 3, 5};
  EXPECT_NEAR(spearman(x, y), 7.25 / 9.5, 1e-15);
  // reversed: y ranks 5 4 3 2 1, products -9.5, sums of squares 9.5 and 10
  EXPECT_NEAR(spearman(x, {5, 4, 3, 2, 1}), -9.5 / std::sqrt(9.5 * 10.0), 1e-15);
  // a monotone map keeps rho at 1
  EXPECT_DOUBLE_EQ(spearman({0.1, 0.5, 0.7, 2.0}, {1, 25, 49, 400}), 1.0);
  EXPECT_TRUE(std::isnan(spearman({1, 2, 3}, {4, 4, 4})));  // a constant
  EXPECT_TRUE(std::isnan(spearman({1, 2}, {1, 2})));        // too few
}

// n points on a grid of [0, 1], and the same grid in another order (389 is
// prime to 1000): two parameters of a sweep, drawn independently
struct TwoParameters {
  std::vector<double> x1, x2;
};
TwoParameters two_parameters(int n) {
  TwoParameters p;
  for (int i = 0; i < n; ++i) {
    p.x1.push_back((i + 0.5) / n);
    p.x2.push_back(((i * 389) % n + 0.5) / n);
  }
  return p;
}

TEST(SweepStats, FirstOrderIndexOfTheOneParameterYDependsOn) {
  const int n = 1000, bins = 10, m = n / bins;
  const TwoParameters p = two_parameters(n);
  const std::vector<double>& y = p.x1;  // y = x1: x2 has no influence
  // closed form on the grid (spacing h): a run of k consecutive points has a
  // sum of squares h^2 k (k^2 - 1) / 12 about its mean
  const double h2 = 1.0 / (double(n) * n);
  const double total = h2 * n * (double(n) * n - 1) / 12;
  const double within = bins * h2 * m * (double(m) * m - 1) / 12;
  const double expected = (total - within - (bins - 1) * within / (n - bins)) / total;
  EXPECT_NEAR(first_order_index(p.x1, y, bins), expected, 1e-12);
  EXPECT_GT(expected, 0.98);
  EXPECT_LT(first_order_index(p.x2, y, bins), 0.01);
  EXPECT_LT(std::abs(spearman(p.x2, y)), 0.05);
}

TEST(SweepStats, FirstOrderIndexSeesAnEvenEffectThatRhoDoesNot) {
  const TwoParameters p = two_parameters(1000);
  std::vector<double> y;
  for (double x : p.x1) y.push_back((x - 0.5) * (x - 0.5));
  EXPECT_LT(std::abs(spearman(p.x1, y)), 0.01);
  EXPECT_GT(first_order_index(p.x1, y, 10), 0.9);
  EXPECT_LT(first_order_index(p.x2, y, 10), 0.01);
  // too few trials a bin, a constant y
  EXPECT_TRUE(std::isnan(first_order_index({1, 2, 3}, {1, 2, 3}, 2)));
  EXPECT_TRUE(std::isnan(first_order_index(p.x1, std::vector<double>(1000, 2.0), 10)));
  EXPECT_EQ(first_order_bins(39), 0);
  EXPECT_EQ(first_order_bins(100), 5);
  EXPECT_EQ(first_order_bins(5000), 10);
}

TEST(SweepStats, QuantileIsLinearBetweenRanksAndReachesIntoInfinity) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.95), 4.8);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, inf}, 0.75), 4.0);  // at rank 3 exactly
  EXPECT_EQ(quantile({1, 2, 3, 4, inf}, 0.8), inf);
}

// trials x uniform on [0, 3], y = x r with r spread evenly over 20 levels
// independent of x (the limits that hold throughout or fail from the start)
struct Crossing {
  std::vector<double> x, y;
};
Crossing spread_trials(int n) {
  Crossing c;
  for (int i = 0; i < n; ++i) {
    c.x.push_back(3.0 * (i + 0.5) / n);
    c.y.push_back(c.x.back() * (((i * 7) % 20) + 0.5) / 20);
  }
  return c;
}

// trials x uniform on [0, 3], trial i beyond y <= 1 (y = 2, else y = x / 6)
// when frac(i phi) < share(x): frac(i phi), phi the golden ratio's
// conjugate, spreads evenly over [0, 1) whatever run of i, so that the share
// of trials beyond near x is share(x)
template <class Share>
Crossing beyond_by_share(int n, Share share) {
  Crossing c;
  for (int i = 0; i < n; ++i) {
    const double x = 3.0 * (i + 0.5) / n, u = std::fmod(i * 0.6180339887498949, 1.0);
    c.x.push_back(x);
    c.y.push_back(u < share(x) ? 2.0 : x / 6);
  }
  return c;
}

MetricLimit at_most(double v) {
  MetricLimit l;
  l.metric = MetricId::bead_placement_rms_mm;
  l.has_max = true;
  l.max = v;
  return l;
}

TEST(LimitReach, FindsAStepFromNoneTo30PercentBeyond) {
  // none beyond up to x = 1.2, 30 % beyond past it: the limit holds at p95 up to 1.2
  const Crossing c = beyond_by_share(2000, [](double x) { return x > 1.2 ? 0.3 : 0.0; });
  const LimitReach r = limit_reach(c.x, c.y, at_most(1.0));
  ASSERT_EQ(r.held, LimitReach::Held::up_to);
  EXPECT_EQ(r.trials, 2000);
  EXPECT_NEAR(r.x, 1.2, 0.01);  // trials 0.0015 apart, 3 in 10 beyond
  EXPECT_LE(r.low, 1.2);
  EXPECT_GE(r.high, 1.2 - 0.01);
  EXPECT_LT(r.high - r.low, 0.1);
  // the same trials, the same interval
  const LimitReach again = limit_reach(c.x, c.y, at_most(1.0));
  EXPECT_EQ(again.low, r.low);
  EXPECT_EQ(again.high, r.high);
  // a {min} limit on -y is the same question
  std::vector<double> minus;
  for (double v : c.y) minus.push_back(-v);
  MetricLimit at_least;
  at_least.has_min = true;
  at_least.min = -1.0;
  EXPECT_EQ(limit_reach(c.x, minus, at_least).x, r.x);
}

TEST(LimitReach, FindsWhereARisingShareBeyondPasses5Percent) {
  // the share beyond x / 10: 5 % at x = 0.5
  const Crossing c = beyond_by_share(3000, [](double x) { return x / 10; });
  const LimitReach r = limit_reach(c.x, c.y, at_most(1.0));
  ASSERT_EQ(r.held, LimitReach::Held::up_to);
  EXPECT_NEAR(r.x, 0.5, 0.1);
  EXPECT_LE(r.low, 0.5);
  EXPECT_GE(r.high, 0.5);
}

TEST(LimitReach, HoldsThroughoutOrNotAtAllAndCountsATrialWithoutAValueBeyond) {
  const Crossing c = spread_trials(600);
  const LimitReach all = limit_reach(c.x, c.y, at_most(10.0));
  EXPECT_EQ(all.held, LimitReach::Held::throughout);
  EXPECT_DOUBLE_EQ(all.x, all.last_x);
  EXPECT_GT(all.last_x, 2.8);
  const LimitReach none = limit_reach(c.x, c.y, at_most(0.0));
  EXPECT_EQ(none.held, LimitReach::Held::not_at_all);
  EXPECT_DOUBLE_EQ(none.x, c.x.front());  // beyond from the smallest trial
  EXPECT_DOUBLE_EQ(none.first_x, c.x[59]);
  // the first window (the 60 trials of the smallest x) reads their p95: rank 0.95 * 59
  std::vector<double> first(c.y.begin(), c.y.begin() + 60);
  std::sort(first.begin(), first.end());
  EXPECT_NEAR(none.first_value, first[56] + 0.05 * (first[57] - first[56]), 1e-12);
  // one trial in ten without a value (not completed): beyond the limit in every window
  std::vector<double> failing = c.y;
  for (std::size_t i = 0; i < failing.size(); i += 10) failing[i] = kNaN;
  EXPECT_EQ(limit_reach(c.x, failing, at_most(10.0)).held, LimitReach::Held::not_at_all);
  // one in fifty: within the 5 % a p95 allows
  failing = c.y;
  for (std::size_t i = 0; i < failing.size(); i += 50) failing[i] = kNaN;
  EXPECT_EQ(limit_reach(c.x, failing, at_most(10.0)).held, LimitReach::Held::throughout);
  EXPECT_TRUE(std::isnan(limit_reach({1, 2, 3}, {1, 2, 3}, at_most(1)).x));  // too few
}

TEST(Axis, TicksOfANarrowCoverageReadApart) {
  // the sweep.png of issue 29 read "0.986 0.986 0.986" on this range
  const Axis a = nice_axis(0.98612, 0.98668);
  const std::vector<std::string> labels = tick_labels(a);
  EXPECT_EQ(std::set<std::string>(labels.begin(), labels.end()).size(), labels.size());
  EXPECT_EQ(labels.front(), "0.9861");
  EXPECT_EQ(labels.back(), "0.9867");
  EXPECT_EQ(a.ticks, 7);
  EXPECT_NEAR(a.step, 1e-4, 1e-16);
  EXPECT_LE(a.lo, 0.98612);
  EXPECT_GE(a.hi, 0.98668);
}

TEST(Axis, StepsAreRoundAndTheirDecimalsJustEnough) {
  EXPECT_EQ(tick_labels(nice_axis(0, 2.9996)),
            (std::vector<std::string>{"0.0", "0.5", "1.0", "1.5", "2.0", "2.5", "3.0"}));
  EXPECT_EQ(tick_labels(nice_axis(0, 23)),
            (std::vector<std::string>{"0", "5", "10", "15", "20", "25"}));
  EXPECT_EQ(tick_labels(nice_axis(0, 0.9)),
            (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
  EXPECT_EQ(tick_labels(nice_axis(-0.031, 0.02)),
            (std::vector<std::string>{"-0.04", "-0.03", "-0.02", "-0.01", "0.00", "0.01", "0.02"}));
  EXPECT_EQ(
      tick_labels(nice_axis(1200, 4100)),
      (std::vector<std::string>{"1000", "1500", "2000", "2500", "3000", "3500", "4000", "4500"}));
  EXPECT_EQ(tick_labels(nice_axis(0, 0.06)),
            (std::vector<std::string>{"0.00", "0.01", "0.02", "0.03", "0.04", "0.05", "0.06"}));
  EXPECT_EQ(tick_labels(nice_axis(0, 0.5)).at(1), "0.1");
  EXPECT_EQ(tick_labels(nice_axis(0, 1.7)).at(1), "0.25");  // 2.5 needs a decimal more
  // one value: widened round it
  const Axis one = nice_axis(0.3, 0.3);
  EXPECT_LT(one.lo, 0.3);
  EXPECT_GT(one.hi, 0.3);
  EXPECT_LE(one.ticks, 8);
}

TEST(Axis, AMetricsRangeFollowsWhatItMeans) {
  const MetricFacts& placement = metric(MetricId::bead_placement_rms_mm);
  const MetricFacts& coverage = metric(MetricId::path_coverage);
  const MetricFacts& speed = metric(MetricId::speed_along_path_min_mm_s);
  EXPECT_EQ(metric_scale(placement), MetricScale::non_negative);
  EXPECT_EQ(metric_scale(coverage), MetricScale::fraction);
  EXPECT_EQ(metric_scale(speed), MetricScale::any);
  EXPECT_EQ(metric_scale(metric(MetricId::bead_volume_cv)), MetricScale::non_negative);
  // non-negative: from 0 when the values start low, never below it
  EXPECT_EQ(metric_range(placement, {0.15, 1.6})[0], 0.0);
  EXPECT_EQ(metric_range(placement, {0.0, 0.01})[0], 0.0);
  EXPECT_NEAR(metric_range(placement, {0.15, 0.21})[0], 0.147, 1e-12);
  // a fraction: [0, 1] when the values spread, clipped to it when they do not
  EXPECT_EQ(metric_range(coverage, {0.1, 0.9}), (std::array<double, 2>{0, 1}));
  const std::array<double, 2> narrow = metric_range(coverage, {0.9861, 0.99999});
  EXPECT_LE(narrow[1], 1.0);
  EXPECT_GT(narrow[0], 0.98);
  EXPECT_LE(tick_range(narrow)[1], 1.0);
  // a fraction at 1 to rounding (PPFC+'s coverage): within [0, 1], never above
  const std::array<double, 2> full = metric_range(coverage, {1 - 2.5e-14, 1 + 3e-14});
  EXPECT_EQ(full[1], 1.0);
  EXPECT_NEAR(full[0], 0.95, 1e-9);
  EXPECT_EQ(tick_range(full)[1], 1.0);
  // any sign: a margin both ways
  EXPECT_LT(metric_range(speed, {-1, 7})[0], -1);
}

}  // namespace
}  // namespace ppfc::app
