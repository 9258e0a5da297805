#include "check/check_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfc::app {

namespace fs = std::filesystem;

namespace {

constexpr double kShown = 2.0;  // fractions beyond +-2 are drawn at the edge

// the bars of one metric, one per entry in the order of `entries`
Panel metric_panel(const CheckResult& result, const std::string& metric,
                   const std::vector<std::string>& entries) {
  Panel p;
  p.title = metric_label(metric);
  p.x_range = {-0.5, entries.size() - 0.5};
  p.y_range = {-kShown, kShown};  // ticks at -2, -1, 0, 1, 2
  int beyond = 0;
  for (const CheckRow& r : result.rows) {
    if (r.metric != metric) continue;
    const std::size_t e = std::find(entries.begin(), entries.end(), r.scenario) - entries.begin();
    const double f = tolerance_fraction(r.baseline, r.now, r.tolerance);
    if (std::isnan(f)) continue;
    beyond += std::abs(f) > kShown;
    p.bars.push_back({e - 0.35, e + 0.35, 0, std::clamp(f, -kShown, kShown),
                      r.pass ? kBarColour : kLimitColour});
  }
  for (std::size_t e = 0; e < entries.size(); ++e)
    p.categories.push_back({1.0 * e, std::to_string(e + 1)});
  const double x0 = p.x_range[0], x1 = p.x_range[1];
  p.lines = {{"", kLimitColour, {{x0, 1}, {x1, 1}}}, {"", kLimitColour, {{x0, -1}, {x1, -1}}}};
  p.xlabel = "entry: (now - baseline) / tolerance, red: +-1";
  if (beyond > 0) p.note = std::to_string(beyond) + " beyond +-2, drawn at the edge";
  return p;
}

}  // namespace

double tolerance_fraction(double baseline, double now, double tolerance) {
  if (std::isnan(now) || std::isnan(baseline)) return std::nan("");
  const double change = now - baseline;
  if (change == 0) return 0;
  if (!(tolerance > 0)) return std::copysign(std::numeric_limits<double>::infinity(), change);
  return change / tolerance;
}

Chart check_chart(const CheckResult& result, const std::string& title) {
  std::vector<std::string> entries, metrics;
  for (const CheckRow& r : result.rows) {
    if (std::find(entries.begin(), entries.end(), r.scenario) == entries.end())
      entries.push_back(r.scenario);
    if (r.metric != "outcome" &&
        std::find(metrics.begin(), metrics.end(), r.metric) == metrics.end())
      metrics.push_back(r.metric);
  }
  Chart c;
  c.title = title;
  for (std::size_t e = 0; e < entries.size(); ++e)
    c.title += (e ? ", " : ": ") + std::to_string(e + 1) + " " + entries[e];
  c.columns = 4;
  c.panel_width = 520;
  c.panel_height = 340;
  for (const std::string& m : metrics) c.panels.push_back(metric_panel(result, m, entries));
  return c;
}

void write_check_report(const fs::path& dir, const CheckResult& result,
                        const std::string& table_text, const std::string& verdict) {
  write_summary_md(dir, "ppfc-sim check", verdict, "```\n" + table_text + "```\n");
  write_chart(check_chart(result, "check"), dir / kCheckPng);
}

}  // namespace ppfc::app
