#include "sweep/sweep_figure.hpp"

#include <algorithm>
#include <cmath>

#include "report/axis.hpp"
#include "report/table.hpp"
#include "sweep/sweep_stats.hpp"

namespace ppfc::app {

namespace {

constexpr int kBins = 20;
constexpr Rgb kMedianColour = {0.05f, 0.05f, 0.05f};
constexpr Rgb kReachLineColour = {0.35f, 0.35f, 0.35f};

const LimitReachOf* reach_of(const SweepAnalysis& a, MetricId metric, std::size_t axis) {
  for (const LimitReachOf& r : a.reach) {
    if (r.limit.metric == metric && r.axis == axis) return &r;
  }
  return nullptr;
}

// the limit's bounds as horizontal lines across the panel
void add_limit_lines(Panel& p, const MetricLimit& l) {
  const double x0 = p.x_range[0], x1 = p.x_range[1];
  if (l.has_min) p.lines.push_back({"", kLimitColour, {{x0, l.min}, {x1, l.min}}});
  if (l.has_max) p.lines.push_back({"", kLimitColour, {{x0, l.max}, {x1, l.max}}});
}

// the reach as a vertical line over its interval, shaded over the band and under the trials
void add_reach(Panel& p, const LimitReach& r) {
  if (r.held != LimitReach::Held::up_to) return;
  const double y0 = p.y_range[0], y1 = p.y_range[1];
  p.bars.push_back({r.low, r.high, y0, y1, kReachColour, 0.5f});
  p.lines.push_back({"", kReachLineColour, {{r.x, y0}, {r.x, y1}}});
}

// the running p5-p95 band as bars between the windows' middles, the median a line over it
void add_trend(Panel& p, const std::vector<double>& x, const std::vector<double>& y) {
  const int window = trend_window(x.size());
  if (x.size() < 10) return;
  const RunningQuantiles t =
      running_quantiles(x, y, {0.05, 0.5, 0.95}, window, std::max(1, window / 20));
  Line median{"", kMedianColour, {}};
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    const double left = i == 0 ? t.x[i] : 0.5 * (t.x[i - 1] + t.x[i]);
    const double right = i + 1 == t.x.size() ? t.x[i] : 0.5 * (t.x[i] + t.x[i + 1]);
    if (right > left) p.bars.push_back({left, right, t.q[0][i], t.q[2][i], kBandColour});
    median.points.push_back({t.x[i], t.q[1][i]});
  }
  p.lines.push_back(std::move(median));
}

// the lines' points outside the x range left out (a zoomed panel)
void clip_lines(Panel& p) {
  for (Line& line : p.lines) {
    std::vector<std::array<double, 2>> kept;
    for (const auto& q : line.points) {
      if (q[0] >= p.x_range[0] && q[0] <= p.x_range[1]) kept.push_back(q);
    }
    line.points = std::move(kept);
  }
}

// the completed trials' (parameter, metric) where both have a value
struct Pairs {
  std::vector<double> x, y;
};
Pairs pairs_of(const StudyRows& trials, const SweepAxis& ax, MetricId id, double x_max) {
  Pairs out;
  const std::vector<double> values = completed_values(trials, id);
  for (std::size_t i = 0; i < values.size() && i < ax.values.size(); ++i) {
    if (!std::isfinite(values[i]) || !std::isfinite(ax.values[i]) || ax.values[i] > x_max) continue;
    out.x.push_back(ax.values[i]);
    out.y.push_back(values[i]);
  }
  return out;
}

// each trial a small square, its size a fraction of the ranges
void add_points(Panel& p, const std::vector<double>& x, const std::vector<double>& y) {
  const double dx = 0.005 * (p.x_range[1] - p.x_range[0]);
  const double dy = 0.0075 * (p.y_range[1] - p.y_range[0]);
  for (std::size_t i = 0; i < x.size(); ++i) {
    p.bars.push_back({x[i] - dx, x[i] + dx, y[i] - dy, y[i] + dy, kPointColour});
  }
}

// "bead placement rms (mm): p95 <= 0.3 up to 0.286 (0.202-0.325)"
std::string zoom_title(const LimitReachOf& r) {
  const MetricLimit& l = r.limit;
  const std::string bound = l.has_max ? "p95 <= " + stat_text(l.max) : "p5 >= " + stat_text(l.min);
  return metric_title(metric(l.metric)) + ": " + bound + " up to " + short_text(r.reach.x) + " (" +
         short_text(r.reach.low) + "-" + short_text(r.reach.high) + ")";
}

// ", max 0.3: p95 within up to 0.41 mm"
std::string reach_title(const LimitReachOf* r, const SweepAxis& axis) {
  if (!r) return "";
  const std::string unit = axis.unit.empty() ? "" : " " + axis.unit;
  switch (r->reach.held) {
    case LimitReach::Held::up_to:
      return ": p95 within up to " + short_text(r->reach.x) + unit;
    case LimitReach::Held::throughout:
      return ": p95 within throughout";
    case LimitReach::Held::not_at_all:
      return ": p95 beyond from the start";
  }
  return "";
}

Panel histogram_panel(const StudyRows& trials, MetricId id, const MetricLimit* limit) {
  Panel p;
  p.title = metric_title(metric(id));
  const std::vector<double> v = metric_values(trials.rows, id);
  std::vector<double> extent = v;
  if (limit && limit->has_min) extent.push_back(limit->min);
  if (limit && limit->has_max) extent.push_back(limit->max);
  p.x_range = tick_range(metric_range(metric(id), extent));
  int largest = 0;
  p.bars = histogram_bars(v, p.x_range[0], p.x_range[1], kBins, largest);
  p.y_range = tick_range({0, std::max(1.0, 1.15 * largest)});
  p.xlabel = "the value; a bar: its bin's trials (" + std::to_string(v.size()) + " with a value)";
  for (const double bound :
       {limit && limit->has_min ? limit->min : NAN, limit && limit->has_max ? limit->max : NAN}) {
    if (std::isfinite(bound))
      p.lines.push_back({"", kLimitColour, {{bound, 0}, {bound, p.y_range[1]}}});
  }
  if (v.empty()) p.note = "no trial has a value";
  return p;
}

}  // namespace

Panel scatter_panel(const StudyRows& trials, const SweepAnalysis& a, MetricId id, std::size_t axis,
                    const std::vector<MetricLimit>& limits, double x_max) {
  const SweepAxis& ax = a.axes[axis];
  const MetricLimit* limit = limit_of(limits, id);
  const LimitReachOf* reach = reach_of(a, id, axis);
  const bool zoom = std::isfinite(x_max);
  const Pairs all = pairs_of(trials, ax, id, INFINITY), shown = pairs_of(trials, ax, id, x_max);
  Panel p;
  p.title = zoom ? zoom_title(*reach)
                 : metric_title(metric(id)) + (limit ? ", " + limit_text(*limit) : "") +
                       reach_title(reach, ax);
  p.xlabel = ax.label;
  const bool from_zero = std::all_of(all.x.begin(), all.x.end(), [](double v) { return v >= 0; });
  // the parameter's range drawn, no margin: a sweep's ends are round as a rule
  const MetricScale x_scale = from_zero ? MetricScale::non_negative : MetricScale::any;
  std::vector<double> x_extent = shown.x;
  if (zoom) x_extent.push_back(x_max);
  p.x_range = tick_range(value_range(x_scale, x_extent, 0));
  std::vector<double> extent = shown.y;
  if (limit && limit->has_min) extent.push_back(limit->min);
  if (limit && limit->has_max) extent.push_back(limit->max);
  p.y_range = tick_range(metric_range(metric(id), extent));
  add_trend(p, all.x, all.y);
  if (reach) add_reach(p, reach->reach);
  add_points(p, shown.x, shown.y);
  if (limit) add_limit_lines(p, *limit);
  if (zoom) clip_lines(p);
  if (shown.x.empty()) p.note = "no completed trial has a value";
  return p;
}

Chart sweep_chart(const StudyRows& trials, const std::vector<MetricLimit>& limits,
                  const SweepAnalysis& a, const std::string& title) {
  Chart c;
  c.title = title;
  c.panel_width = 640;
  c.panel_height = 420;
  std::vector<std::size_t> drawn;
  for (std::size_t k = 0; k < a.axes.size(); ++k) {
    if (a.axes[k].component < 0) drawn.push_back(k);
  }
  c.columns = drawn.size() >= 2 ? static_cast<int>(drawn.size()) : 3;
  // first each limit's crossing, zoomed onto it
  std::size_t zoomed = 0;
  for (const LimitReachOf& r : a.reach) {
    if (r.reach.held != LimitReach::Held::up_to) continue;
    const double x_max = std::max(3 * r.reach.x, 2.5 * r.reach.high);
    c.panels.push_back(scatter_panel(trials, a, r.limit.metric, r.axis, limits, x_max));
    ++zoomed;
  }
  // the row of the zoomed panels filled, so that each metric's row starts a row
  while (zoomed % c.columns != 0) {
    c.panels.push_back(Panel{});
    c.panels.back().blank = true;
    ++zoomed;
  }
  for (const MetricId m : a.metrics) {
    for (const std::size_t k : drawn) c.panels.push_back(scatter_panel(trials, a, m, k, limits));
    if (drawn.empty()) c.panels.push_back(histogram_panel(trials, m, limit_of(limits, m)));
  }
  return c;
}

}  // namespace ppfc::app
