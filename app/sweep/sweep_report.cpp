#include "sweep/sweep_report.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

namespace fs = std::filesystem;

namespace {

constexpr int kBins = 20;

// the error metrics a sweep's histograms show after its limits'
const std::vector<MetricId>& metrics_of_interest() {
  using M = MetricId;
  static const std::vector<MetricId> m = {M::position_rms_mm,
                                          M::position_floor_rms_mm,
                                          M::tracking_rms_mm,
                                          M::angle_rms_deg,
                                          M::layer_height_rms_error_mm,
                                          M::layer_height_max_error_mm,
                                          M::speed_along_path_max_mm_s,
                                          M::backtrack_mm,
                                          M::path_coverage,
                                          M::bead_placement_rms_mm,
                                          M::bead_on_target,
                                          M::true_gap_rms_error_mm};
  return m;
}

const MetricLimit* limit_of(const std::vector<MetricLimit>& limits, MetricId metric) {
  const auto it = std::find_if(limits.begin(), limits.end(),
                               [&](const MetricLimit& l) { return l.metric == metric; });
  return it == limits.end() ? nullptr : &*it;
}

// "max 0.3", "min 0.95", "min 0.1, max 0.3"
std::string limit_text(const MetricLimit& l) {
  std::string out;
  if (l.has_min) out = "min " + stat_text(l.min);
  if (l.has_max) out += (out.empty() ? "max " : ", max ") + stat_text(l.max);
  return out;
}

// the limit's bounds, as lines across the histogram from 0 to top
std::vector<Line> limit_lines(const MetricLimit& l, double top) {
  std::vector<Line> out;
  if (l.has_min)
    out.push_back({"min " + stat_text(l.min), kLimitColour, {{l.min, 0}, {l.min, top}}});
  if (l.has_max)
    out.push_back({"max " + stat_text(l.max), kLimitColour, {{l.max, 0}, {l.max, top}}});
  return out;
}

Panel histogram_panel(const StudyRows& trials, MetricId id, const MetricLimit* limit,
                      bool any_limits) {
  Panel p;
  p.title = metric_title(metric(id));
  const std::vector<double> v = metric_values(trials.rows, id);
  std::vector<double> extent = v;
  if (limit && limit->has_min) extent.push_back(limit->min);
  if (limit && limit->has_max) extent.push_back(limit->max);
  p.x_range = padded_range(extent);
  int largest = 0;
  p.bars = histogram_bars(v, p.x_range[0], p.x_range[1], kBins, largest);
  // whole counts at the quarters
  p.y_range = {0, 4.0 * std::ceil(largest * 1.15 / 4.0)};
  p.xlabel = "the value; a bar: its bin's trials (" + std::to_string(v.size()) + " with a value)";
  if (limit) p.lines = limit_lines(*limit, p.y_range[1]);
  if (v.empty()) p.note = "no trial has a value";
  if (!limit)
    p.note += (p.note.empty() ? "" : "\n") +
              std::string(any_limits ? "no limit on this metric" : "no limits in the sweep file");
  return p;
}

}  // namespace

std::vector<MetricId> sweep_metrics(const std::vector<MetricLimit>& limits) {
  std::vector<MetricId> out;
  for (const MetricLimit& l : limits) out.push_back(l.metric);
  for (const MetricId m : metrics_of_interest()) {
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

Table sweep_summary_table(const StudyRows& trials, const std::vector<MetricLimit>& limits) {
  Table t{{"metric", "trials", "mean", "std", "p5", "p50", "p95", "max", "limit", "beyond it"}, {}};
  for (const MetricId id : sweep_metrics(limits)) {
    const std::vector<double> v = metric_values(trials.rows, id);
    const SampleStats s = sample_stats(v);
    const MetricLimit* l = limit_of(limits, id);
    const auto stat = [&](double x) { return s.count ? stat_text(x) : std::string("-"); };
    const long beyond =
        l ? std::count_if(v.begin(), v.end(), [&](double x) { return breaks(*l, x); }) : 0;
    t.rows.push_back({metric_title(metric(id)), std::to_string(s.count), stat(s.mean), stat(s.std),
                      stat(s.p5), stat(s.p50), stat(s.p95), stat(s.max), l ? limit_text(*l) : "-",
                      l ? std::to_string(beyond) : "-"});
  }
  return t;
}

Chart sweep_chart(const StudyRows& trials, const std::vector<MetricLimit>& limits,
                  const std::string& title) {
  Chart c;
  c.title = title;
  c.columns = 3;
  c.panel_width = 600;
  c.panel_height = 400;
  for (const MetricId m : sweep_metrics(limits)) {
    c.panels.push_back(histogram_panel(trials, m, limit_of(limits, m), !limits.empty()));
  }
  return c;
}

std::string write_sweep_report(const fs::path& dir, const StudyRows& trials,
                               const std::string& name, const std::vector<MetricLimit>& limits) {
  const std::string counts = std::to_string(trials.rows.size()) + " trials, " +
                             std::to_string(trials.failures()) + " not completed";
  const std::string text = counts +
                           ". Over the trials with a value: mean, std, percentiles and max; " +
                           (limits.empty() ? "the sweep file has no limits."
                                           : "the trials beyond each limit of the sweep file.");
  const std::string summary = write_summary_md(dir, "ppfc-sim sweep " + name, text,
                                               markdown_table(sweep_summary_table(trials, limits)));
  write_chart(sweep_chart(trials, limits, "sweep " + name + ": " + counts), dir / kSweepPng);
  return summary;
}

}  // namespace ppfc::app
