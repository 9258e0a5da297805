#pragma once

// The axes of the pictures: ticks that read and ranges from what a value
// means.
//
// nice_axis chooses the tick step from the range (1, 2, 2.5 or 5 times a
// power of ten, the finest that gives at most max_ticks ticks), extends the
// range to the ticks round it, and prints every tick with the decimals the
// step needs, so that no two ticks read alike (a coverage over 0.9861 to
// 0.9868 reads 0.9861, 0.9862, ..., never "0.986 0.986 0.986").
//
// metric_range is a metric's axis over its values (and its limits): a
// fraction on [0, 1] when its values spread over a quarter of it, else their
// range clipped to [0, 1]; a non-negative metric's range never below 0, and
// from 0 when its values start below a third of their largest; a metric of
// any sign, its values' range with a margin.

#include <array>
#include <string>
#include <vector>

#include "metrics/metric_facts.hpp"

namespace ppfc::app {

struct Axis {
  double lo = 0, hi = 1;  // the first and the last tick
  double step = 0.25;
  int ticks = 5;
  int decimals = 2;
};

// the axis over [lo, hi] (lo > hi swapped; lo == hi widened round it)
Axis nice_axis(double lo, double hi, int max_ticks = 8);

// the range out to its round ticks, as a chart draws it (nice_axis' lo and
// hi; a second call leaves it as it is)
inline std::array<double, 2> tick_range(const std::array<double, 2>& range) {
  const Axis a = nice_axis(range[0], range[1]);
  return {a.lo, a.hi};
}

// tick i's label: "%.*f" with the axis' decimals ("0", never "-0")
std::string tick_label(const Axis& axis, int i);
std::vector<std::string> tick_labels(const Axis& axis);

// the printf format mjr_figure prints the ticks with: "%.4f"
std::string tick_format(const Axis& axis);

// the range an axis of values of that scale shows them in (non-finite ones
// left out), before nice_axis rounds it to ticks
// (margin: of their span on each side)
std::array<double, 2> value_range(MetricScale scale, const std::vector<double>& values,
                                  double margin = 0.05);

// the range a metric's axis shows its values (non-finite ones left out) in,
// before nice_axis rounds it to ticks
inline std::array<double, 2> metric_range(const MetricFacts& metric,
                                          const std::vector<double>& values) {
  return value_range(metric_scale(metric), values);
}

}  // namespace ppfc::app
