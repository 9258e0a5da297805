#include "sweep/sweep_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ppfc::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the quantile of sorted values
double sorted_quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return kNaN;
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(pos), hi = std::min(lo + 1, v.size() - 1);
  const double f = pos - static_cast<double>(lo);
  // an infinite neighbour counts only when the position reaches into it
  if (f == 0.0 || v[hi] == v[lo]) return v[lo];
  return v[lo] + f * (v[hi] - v[lo]);
}

// the indices of x in increasing order (ties in their order)
std::vector<std::size_t> order_of(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  return order;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : kNaN;
}

// each trial's bin: equal counts by the rank of x, a tie of x in its first member's bin
std::vector<int> equal_count_bins(const std::vector<double>& x, int bins) {
  const std::vector<std::size_t> order = order_of(x);
  std::vector<int> bin(x.size());
  const std::size_t n = x.size();
  for (std::size_t r = 0; r < n; ++r) {
    const bool tie = r > 0 && x[order[r]] == x[order[r - 1]];
    bin[order[r]] = tie ? bin[order[r - 1]] : static_cast<int>(r * bins / n);
  }
  return bin;
}

}  // namespace

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return sorted_quantile(values, q);
}

std::vector<double> average_ranks(const std::vector<double>& v) {
  const std::vector<std::size_t> order = order_of(v);
  std::vector<double> ranks(v.size());
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first;
    while (last + 1 < order.size() && v[order[last + 1]] == v[order[first]]) ++last;
    // ranks first+1 .. last+1 shared
    const double mean_rank = 0.5 * static_cast<double>(first + last) + 1.0;
    for (std::size_t k = first; k <= last; ++k) ranks[order[k]] = mean_rank;
    first = last + 1;
  }
  return ranks;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 3) return kNaN;
  return pearson(average_ranks(x), average_ranks(y));
}

int first_order_bins(std::size_t n) {
  if (n < 40) return 0;
  return static_cast<int>(std::min<std::size_t>(10, n / 20));
}

double first_order_index(const std::vector<double>& x, const std::vector<double>& y, int bins) {
  const std::size_t n = y.size();
  if (bins < 2 || x.size() != n || n < 2 * static_cast<std::size_t>(bins)) return kNaN;
  const std::vector<int> bin = equal_count_bins(x, bins);
  std::vector<double> sum(bins, 0.0);
  std::vector<int> count(bins, 0);
  for (std::size_t i = 0; i < n; ++i) {
    sum[bin[i]] += y[i];
    ++count[bin[i]];
  }
  const double mean = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(n);
  double total = 0, within = 0, between = 0;
  int used = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double bin_mean = sum[bin[i]] / count[bin[i]];
    total += (y[i] - mean) * (y[i] - mean);
    within += (y[i] - bin_mean) * (y[i] - bin_mean);
  }
  for (int b = 0; b < bins; ++b) {
    if (count[b] == 0) continue;
    if (count[b] < 2) return kNaN;
    ++used;
    between += count[b] * (sum[b] / count[b] - mean) * (sum[b] / count[b] - mean);
  }
  if (!(total > 0) || used < 2) return kNaN;
  // the between-bin sum less what noise alone puts there: (used - 1) times the within variance
  const double noise = (used - 1) * within / static_cast<double>(n - used);
  return std::clamp((between - noise) / total, 0.0, 1.0);
}

int trend_window(std::size_t n) {
  return static_cast<int>(std::min<std::size_t>(n, std::clamp<std::size_t>(n / 10, 20, 100)));
}

RunningQuantiles running_quantiles(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& qs, int window, int stride) {
  RunningQuantiles out;
  out.q.resize(qs.size());
  const std::size_t n = std::min(x.size(), y.size());
  const std::size_t w = static_cast<std::size_t>(std::max(1, window));
  if (n < w || n == 0) return out;
  const std::vector<std::size_t> order = order_of(x);
  const std::size_t step = static_cast<std::size_t>(std::max(1, stride));
  std::vector<double> buffer(w);
  for (std::size_t start = 0;; start = std::min(start + step, n - w)) {
    for (std::size_t k = 0; k < w; ++k) buffer[k] = y[order[start + k]];
    std::sort(buffer.begin(), buffer.end());
    // the middle trial's x (the mean of the two middle ones for an even window)
    out.x.push_back(0.5 * (x[order[start + (w - 1) / 2]] + x[order[start + w / 2]]));
    for (std::size_t k = 0; k < qs.size(); ++k) out.q[k].push_back(sorted_quantile(buffer, qs[k]));
    if (start == n - w) break;
  }
  return out;
}

}  // namespace ppfc::app
