#include "tune/tune_report.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

namespace fs = std::filesystem;

namespace {

// the quantities of an evaluation, by name: the parameters, the objective,
// the violation, the recorded metrics
std::vector<std::string> quantities(const TuneHistory& h) {
  std::vector<std::string> out = h.parameters;
  out.push_back("objective");
  out.push_back("violation");
  out.insert(out.end(), h.recorded.begin(), h.recorded.end());
  return out;
}

// quantity q (of quantities()) of one record; NaN where it has none
double quantity(const TuneHistory& h, const HistoryRecord& r, std::size_t q) {
  const std::size_t p = h.parameters.size();
  if (q < p) return q < r.x.size() ? r.x[q] : std::nan("");
  if (q == p) return r.evaluation.objective;
  if (q == p + 1) return r.evaluation.violation;
  const std::size_t m = q - p - 2;
  return m < r.evaluation.recorded.size() ? r.evaluation.recorded[m] : std::nan("");
}

std::vector<std::size_t> feasible_rows(const TuneHistory& h) {
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < h.records.size(); ++r) {
    if (h.records[r].evaluation.feasible) out.push_back(r);
  }
  return out;
}

// the objective of each feasible evaluation and the best so far
Panel objective_panel(const TuneHistory& h) {
  Panel p;
  p.title = "objective";
  p.xlabel = "evaluation";
  Line each{"each feasible evaluation", series_colour(0), {}};
  Line best{"best so far", series_colour(3), {}};
  std::vector<double> values;
  double lowest = std::nan("");
  for (std::size_t r : feasible_rows(h)) {
    const double e = static_cast<double>(r), v = h.records[r].evaluation.objective;
    each.points.push_back({e, v});
    lowest = std::isnan(lowest) ? v : std::min(lowest, v);
    if (!best.points.empty()) best.points.push_back({e, best.points.back()[1]});
    best.points.push_back({e, lowest});
    values.push_back(v);
  }
  p.x_range = {0, std::max(1.0, h.records.size() - 1.0)};
  p.y_range = padded_range(values);
  p.lines = {best, each};
  const std::size_t infeasible = h.records.size() - values.size();
  if (infeasible > 0) p.note = std::to_string(infeasible) + " infeasible evaluations not drawn";
  return p;
}

Panel parameter_panel(const TuneHistory& h, std::size_t i) {
  Panel p;
  p.title = h.parameters[i];
  p.xlabel = "evaluation";
  Line line{"", series_colour(0), {}};
  std::vector<double> values;
  for (std::size_t r = 0; r < h.records.size(); ++r) {
    line.points.push_back({static_cast<double>(r), quantity(h, h.records[r], i)});
    values.push_back(line.points.back()[1]);
  }
  p.x_range = {0, std::max(1.0, h.records.size() - 1.0)};
  p.y_range = padded_range(values);
  p.lines = {line};
  const int best = best_feasible_row(h);
  if (best >= 0) p.note = "best: " + stat_text(quantity(h, h.records[best], i));
  return p;
}

}  // namespace

int best_feasible_row(const TuneHistory& h) {
  int best = -1;
  for (std::size_t r : feasible_rows(h)) {
    if (best < 0 || h.records[r].evaluation.objective < h.records[best].evaluation.objective)
      best = static_cast<int>(r);
  }
  return best;
}

Table tune_summary_table(const TuneHistory& h) {
  Table t{{"quantity", "first evaluation", "best feasible", "min feasible", "max feasible"}, {}};
  const int best = best_feasible_row(h);
  const std::vector<std::size_t> rows = feasible_rows(h);
  const std::vector<std::string> names = quantities(h);
  for (std::size_t q = 0; q < names.size(); ++q) {
    std::vector<double> values;
    for (std::size_t r : rows) {
      const double v = quantity(h, h.records[r], q);
      if (std::isfinite(v)) values.push_back(v);
    }
    const SampleStats s = sample_stats(values);
    t.rows.push_back({names[q], h.records.empty() ? "-" : stat_text(quantity(h, h.records[0], q)),
                      best < 0 ? "-" : stat_text(quantity(h, h.records[best], q)),
                      s.count ? stat_text(s.min) : "-", s.count ? stat_text(s.max) : "-"});
  }
  return t;
}

Chart tune_chart(const TuneHistory& h, const std::string& title) {
  Chart c;
  c.title = title;
  c.columns = 2;
  c.panel_width = 760;
  c.panel_height = 420;
  c.panels.push_back(objective_panel(h));
  for (std::size_t i = 0; i < h.parameters.size(); ++i) c.panels.push_back(parameter_panel(h, i));
  return c;
}

std::string write_tune_report(const fs::path& dir, const std::string& name, const TuneHistory& h) {
  const int best = best_feasible_row(h);
  const std::string counts = std::to_string(h.records.size()) + " evaluations, " +
                             std::to_string(feasible_rows(h).size()) + " feasible" +
                             (best < 0 ? "" : ", the best evaluation " + std::to_string(best));
  const std::string summary =
      write_summary_md(dir, "ppfc-sim tune " + name,
                       counts + ". Over the feasible evaluations: the first, the best, the range.",
                       markdown_table(tune_summary_table(h)));
  write_chart(tune_chart(h, "tune " + name + ": " + counts), dir / kTunePng);
  return summary;
}

}  // namespace ppfc::app
