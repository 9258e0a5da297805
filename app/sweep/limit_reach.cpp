#include "sweep/limit_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "sweep/sweep_stats.hpp"

namespace ppfc::app {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLevel = 0.95;
// the fewest trials that can tell 5 % beyond from none: a held range needs so many
constexpr double kFewest = 1 / (1 - kLevel) - 1e-9;

// a trial beyond the limit (no value counts as beyond)
bool beyond(const MetricLimit& l, double v) { return std::isnan(v) || breaks(l, v); }

// the isotonic (non-decreasing) fit of trial-is-beyond against x by pooling
// adjacent violators: blocks of trials in x order, each at its share beyond
struct Block {
  double beyond = 0, count = 0, x_first = 0, x_last = 0;
  double share() const { return beyond / count; }
};
std::vector<Block> isotonic_blocks(const std::vector<double>& x, const std::vector<bool>& z,
                                   const std::vector<std::size_t>& order) {
  std::vector<Block> blocks;
  for (const std::size_t i : order) {
    const bool tie = !blocks.empty() && x[i] == blocks.back().x_last;
    if (tie) {
      blocks.back().beyond += z[i];
      blocks.back().count += 1;
    } else {
      blocks.push_back({double(z[i]), 1, x[i], x[i]});
    }
    // pool while the fit would fall
    while (blocks.size() > 1 && blocks[blocks.size() - 2].share() > blocks.back().share()) {
      const Block last = blocks.back();
      blocks.pop_back();
      blocks.back().beyond += last.beyond;
      blocks.back().count += last.count;
      blocks.back().x_last = last.x_last;
    }
  }
  return blocks;
}

// the trials of the blocks [first, end)
double held_trials(std::vector<Block>::const_iterator first,
                   std::vector<Block>::const_iterator end) {
  double n = 0;
  for (; first != end; ++first) n += first->count;
  return n;
}

// the quantile a limit is read at over some trials: p95 for {max}, p5 for {min}
double limit_quantile(const MetricLimit& l, std::vector<double> y) {
  if (l.has_max && l.has_min) return kNaN;
  for (double& v : y) v = std::isnan(v) ? (l.has_max ? kInf : -kInf) : v;
  return quantile(std::move(y), l.has_max ? kLevel : 1 - kLevel);
}

// the reach of one set of trials, without its interval
LimitReach reach_of(const std::vector<double>& x, const std::vector<double>& y,
                    const MetricLimit& l, int window) {
  LimitReach r;
  r.trials = static_cast<int>(x.size());
  r.window = window;
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return x[a] < x[b]; });
  std::vector<bool> z(x.size());
  std::vector<double> first;
  for (std::size_t k = 0; k < order.size(); ++k) {
    z[order[k]] = beyond(l, y[order[k]]);
    if (k < static_cast<std::size_t>(window)) first.push_back(y[order[k]]);
  }
  r.first_x = x[order[first.size() - 1]];
  r.last_x = x[order.back()];
  r.first_value = limit_quantile(l, first);
  const std::vector<Block> blocks = isotonic_blocks(x, z, order);
  const auto over = std::find_if(blocks.begin(), blocks.end(),
                                 [](const Block& b) { return b.share() > 1 - kLevel; });
  if (over == blocks.end()) {
    r.held = LimitReach::Held::throughout;
    r.x = r.last_x;
  } else if (held_trials(blocks.begin(), over) < kFewest) {
    r.held = LimitReach::Held::not_at_all;
    r.x = blocks.front().x_first;
  } else {
    // between the last trial the fit holds and the first it does not
    r.held = LimitReach::Held::up_to;
    r.x = 0.5 * ((over - 1)->x_last + over->x_first);
  }
  return r;
}

}  // namespace

LimitReach limit_reach(const std::vector<double>& x_in, const std::vector<double>& y_in,
                       const MetricLimit& limit, const ReachOptions& o) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < std::min(x_in.size(), y_in.size()); ++i) {
    if (std::isnan(x_in[i])) continue;
    x.push_back(x_in[i]);
    y.push_back(y_in[i]);
  }
  if (x.size() < 10) {
    LimitReach none;
    none.trials = static_cast<int>(x.size());
    none.x = none.low = none.high = none.first_x = none.last_x = none.first_value = kNaN;
    return none;
  }
  const int window = o.window > 0 ? std::min<int>(o.window, x.size()) : trend_window(x.size());
  LimitReach r = reach_of(x, y, limit, window);

  // the interval: x* over resamples of the trials with replacement
  std::mt19937_64 rng(o.seed);
  std::vector<double> xs(x.size()), ys(y.size()), reached;
  for (int b = 0; b < o.resamples; ++b) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::size_t k = static_cast<std::size_t>(rng() % x.size());
      xs[i] = x[k];
      ys[i] = y[k];
    }
    reached.push_back(reach_of(xs, ys, limit, window).x);
  }
  r.resamples = o.resamples;
  r.low = reached.empty() ? r.x : quantile(reached, 0.025);
  r.high = reached.empty() ? r.x : quantile(reached, 0.975);
  return r;
}

}  // namespace ppfc::app
