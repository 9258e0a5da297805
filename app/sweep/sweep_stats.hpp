#pragma once

// The statistics a sweep's report reads its trials with: a metric against a
// swept parameter, over trials whose parameters are drawn independently.
//
// - quantile: linear between the closest ranks (numpy's default, as
//   sample_stats), +inf allowed (a trial beyond every limit);
// - Spearman's rank correlation: Pearson's correlation of the ranks, tied
//   values taking their mean rank;
// - the first-order sensitivity index S_i = Var(E[Y | X_i]) / Var(Y), from
//   equal-count bins of X_i (the correlation ratio), less the share the bins'
//   noise alone gives (epsilon squared: (SS_between - (B - 1) MS_within) /
//   SS_total), so that a parameter of no influence reads about 0, not
//   (B - 1) / n;
// - running quantiles: the quantiles of Y over a window of the `window`
//   trials nearest in X (by rank), at each window's middle trial: the trend
//   a scatter draws (a limit is read otherwise: sweep/limit_reach.hpp).

#include <vector>

namespace ppfc::app {

// q in [0, 1] of values (an empty one: NaN)
double quantile(std::vector<double> values, double q);

// the ranks 1..n of v, a tie's values their mean rank
std::vector<double> average_ranks(const std::vector<double>& v);

// Spearman's rho of the pairs (x[i], y[i]); NaN for fewer than 3 pairs or a
// constant x or y
double spearman(const std::vector<double>& x, const std::vector<double>& y);

// the bins the first-order index uses for n trials: 0 (too few to say,
// fewer than 40) up to 10, at least 20 trials a bin
int first_order_bins(std::size_t n);

// S = Var(E[y | x]) / Var(y) from `bins` equal-count bins of x (ties of x
// kept in one bin), less the bins' noise share; clipped to [0, 1]. NaN for
// bins < 2, fewer than 2 trials a bin or a constant y.
double first_order_index(const std::vector<double>& x, const std::vector<double>& y, int bins);

// the window of the running quantiles for n trials: n / 10, within [20, 100]
// (all n when fewer)
int trend_window(std::size_t n);

// the running quantiles of y against x: x the middle trial's of each window
// (windows `stride` trials apart, the last one at the end), q[k] the
// quantile qs[k] of its y
struct RunningQuantiles {
  std::vector<double> x;
  std::vector<std::vector<double>> q;  // q[k][i]: quantile qs[k] of window i
};
RunningQuantiles running_quantiles(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& qs, int window, int stride);

}  // namespace ppfc::app
