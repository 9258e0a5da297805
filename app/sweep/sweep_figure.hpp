#pragma once

// sweep.png: each metric a sweep shows against each swept parameter (a
// ball's magnitude, a scalar's value), a row of panels per metric. A panel:
// the trials as points, the running median of the nearest trials
// (sweep/sweep_stats.hpp's trend window) as a line over their p5-p95 band,
// the metric's limits as horizontal lines, and, for a limit, the value up to
// which it holds at p95 (sweep/limit_reach.hpp) as a vertical line over the
// shaded 95 % interval; first, each limit's crossing zoomed onto the values
// up to about three times it. The axes follow the metric's meaning
// (report/axis.hpp). A sweep without a numeric parameter shows each metric's
// histogram instead, its limits drawn on it.

#include <limits>
#include <string>
#include <vector>

#include "report/chart.hpp"
#include "sweep/sweep_analysis.hpp"

namespace ppfc::app {

inline constexpr const char* kSweepPng = "sweep.png";
inline constexpr Rgb kBandColour = {0.80f, 0.87f, 0.95f};
inline constexpr Rgb kPointColour = {0.12f, 0.35f, 0.62f};
inline constexpr Rgb kReachColour = {0.95f, 0.55f, 0.55f};  // at half alpha

// one metric against one axis of the analysis; with x_max, zoomed onto the
// values up to it
Panel scatter_panel(const StudyRows& trials, const SweepAnalysis& analysis, MetricId metric,
                    std::size_t axis, const std::vector<MetricLimit>& limits,
                    double x_max = std::numeric_limits<double>::quiet_NaN());

Chart sweep_chart(const StudyRows& trials, const std::vector<MetricLimit>& limits,
                  const SweepAnalysis& analysis, const std::string& title);

}  // namespace ppfc::app
