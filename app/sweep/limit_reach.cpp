#include "sweep/limit_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "sweep/sweep_stats.hpp"

namespace ppfc::app {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLevel = 0.95;

// how far each window is beyond the limit (<= 0: it holds), at its middle x
struct Excess {
  std::vector<double> x, e;
};

Excess excess_curve(const std::vector<double>& x, const std::vector<double>& y,
                    const MetricLimit& l, int window) {
  const int stride = std::max(1, window / 20);
  Excess out;
  const auto side = [&](double beyond, double q) {
    std::vector<double> v(y);
    for (double& value : v) value = std::isnan(value) ? beyond : value;
    return running_quantiles(x, v, {q}, window, stride);
  };
  if (l.has_max) {
    const RunningQuantiles hi = side(kInf, kLevel);
    out.x = hi.x;
    for (double q : hi.q[0]) out.e.push_back(q - l.max);
  }
  if (l.has_min) {
    const RunningQuantiles lo = side(-kInf, 1 - kLevel);
    out.x = lo.x;
    out.e.resize(lo.x.size(), -kInf);
    for (std::size_t i = 0; i < lo.x.size(); ++i) out.e[i] = std::max(out.e[i], l.min - lo.q[0][i]);
  }
  return out;
}

// the reach of one set of trials, without its interval
LimitReach reach_of(const std::vector<double>& x, const std::vector<double>& y,
                    const MetricLimit& l, int window) {
  LimitReach r;
  r.trials = static_cast<int>(x.size());
  r.window = window;
  const Excess c = excess_curve(x, y, l, window);
  r.first_x = c.x.front();
  r.last_x = c.x.back();
  r.first_value = l.has_max && l.has_min ? kNaN
                  : l.has_max            ? l.max + c.e.front()
                                         : l.min - c.e.front();
  if (c.e.front() > 0) {
    r.held = LimitReach::Held::not_at_all;
    r.x = r.first_x;
    return r;
  }
  for (std::size_t i = 1; i < c.e.size(); ++i) {
    if (c.e[i] <= 0) continue;
    r.held = LimitReach::Held::up_to;
    // linear between the last window within (e <= 0) and the first beyond
    const double f = std::isfinite(c.e[i]) ? -c.e[i - 1] / (c.e[i] - c.e[i - 1]) : 0.0;
    r.x = c.x[i - 1] + f * (c.x[i] - c.x[i - 1]);
    return r;
  }
  r.held = LimitReach::Held::throughout;
  r.x = r.last_x;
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
