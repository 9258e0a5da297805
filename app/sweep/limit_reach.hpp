#pragma once

// How far a swept parameter may go before a limit fails: the largest value
// x* (a ball's magnitude, a scalar's value) up to which the trials stay
// within the limit at p95, that is, up to which at most 5 % of the trials at
// that value break it. The share of trials beyond the limit against x is fit
// non-decreasing (isotonic regression: adjacent violators pooled, trials of
// one x kept together); x* lies midway between the last trial where the fit
// is at most 5 % and the first where it is above, if at least 20 trials
// (the fewest that can tell 5 % from none) lie below it; with fewer, the
// limit fails from the start. A trial without a value (not completed, not
// run) is beyond the limit.
//
// The reading is conditional, at x: what the trials near x do, whatever the
// other parameters drew, not the trials up to x. It assumes that a larger x
// does no better, as an error's magnitude; where the share falls with x, the
// fit pools those trials into one share, so the reading stops at the first
// rise past 5 % whatever follows.
//
// Its uncertainty: the 2.5th and 97.5th percentiles of x* over `resamples`
// bootstrap resamples of the trials (drawn with replacement by a generator
// seeded with `seed`: the same trials give the same interval). A resample
// that holds throughout counts its largest x, one that fails from the start
// its smallest.

#include <cstdint>
#include <vector>

#include "scenario/metric_limits.hpp"

namespace ppfc::app {

struct ReachOptions {
  int window = 0;  // the first window's trials (first_value); 0: trend_window(n)
  int resamples = 200;
  std::uint64_t seed = 29;
};

struct LimitReach {
  enum class Held { up_to, throughout, not_at_all };
  Held held = Held::not_at_all;
  // up_to: x*; throughout: the largest x; not_at_all: the smallest x
  double x = 0;
  double low = 0, high = 0;  // the bootstrap's 95 % interval of x
  // the first window (the `window` trials of the smallest x): its largest x,
  // and its p95 for a {max} limit, its p5 for a {min} one (NaN for both bounds)
  double first_x = 0, first_value = 0;
  double last_x = 0;  // the largest x
  int trials = 0, window = 0, resamples = 0;
};

// x[i], y[i]: trial i's parameter and metric (NaN: no value, beyond the
// limit); NaN x are left out. Fewer trials than a window of 10: not_at_all
// with NaN x.
LimitReach limit_reach(const std::vector<double>& x, const std::vector<double>& y,
                       const MetricLimit& limit, const ReachOptions& options = {});

}  // namespace ppfc::app
