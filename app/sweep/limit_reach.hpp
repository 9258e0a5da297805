#pragma once

// How far a swept parameter may go before a limit fails: the largest value
// x* (a ball's magnitude, a scalar's value) up to which the trials stay
// within the limit at p95. The trials sorted by x, a window of the `window`
// nearest (sweep/sweep_stats.hpp's running quantiles) holds a {max: M} limit
// when its 95th percentile is at most M, a {min: m} limit when its 5th is at
// least m; x* is where the windows' curve first leaves the limit, linear
// between the last window that holds and the first that does not. A trial
// without a value (not completed, not run) is beyond the limit.
//
// The reading is conditional, at x: what the trials near x do, whatever the
// other parameters drew, not the trials up to x. A window spans about
// window / n of the range drawn, and a rising metric's window is led by its
// upper end, so x* errs early by up to half a window.
//
// Its uncertainty: the 2.5th and 97.5th percentiles of x* over `resamples`
// bootstrap resamples of the trials (drawn with replacement by a generator
// seeded with `seed`: the same trials give the same interval). A resample
// that holds throughout counts its last window's x, one that fails from
// its first window that window's x.

#include <cstdint>
#include <vector>

#include "scenario/metric_limits.hpp"

namespace ppfc::app {

struct ReachOptions {
  int window = 0;  // 0: trend_window(n)
  int resamples = 200;
  std::uint64_t seed = 29;
};

struct LimitReach {
  enum class Held { up_to, throughout, not_at_all };
  Held held = Held::not_at_all;
  // up_to: x*; throughout: the last window's x; not_at_all: the first window's x
  double x = 0;
  double low = 0, high = 0;        // the bootstrap's 95 % interval of x
  double first_x = 0, last_x = 0;  // the middle x of the first and of the last window
  // the first window's p95 for a {max} limit, its p5 for a {min} one (NaN for both bounds)
  double first_value = 0;
  int trials = 0, window = 0, resamples = 0;
};

// x[i], y[i]: trial i's parameter and metric (NaN: no value, beyond the
// limit); NaN x are left out. Fewer trials than a window of 10: not_at_all
// with NaN x.
LimitReach limit_reach(const std::vector<double>& x, const std::vector<double>& y,
                       const MetricLimit& limit, const ReachOptions& options = {});

}  // namespace ppfc::app
