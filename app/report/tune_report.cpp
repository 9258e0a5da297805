#include "report/tune_report.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

namespace fs = std::filesystem;

namespace {

bool feasible(const Table& h, std::size_t row) { return h.rows[row][h.column("feasible")] == "1"; }

double number_at(const Table& h, std::size_t row, const std::string& column) {
  double v = std::nan("");
  cell_number(h.rows[row][h.column(column)], v);
  return v;
}

// the parameters: the columns between evaluation and objective
std::vector<std::string> parameters(const Table& h) {
  return {h.header.begin() + 1, h.header.begin() + h.column("objective")};
}

std::vector<std::size_t> feasible_rows(const Table& h) {
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < h.rows.size(); ++r) {
    if (feasible(h, r)) out.push_back(r);
  }
  return out;
}

// the objective of each feasible evaluation and the best so far
Panel objective_panel(const Table& h) {
  Panel p;
  p.title = "objective";
  p.xlabel = "evaluation";
  Line each{"each feasible evaluation", series_colour(0), {}};
  Line best{"best so far", series_colour(3), {}};
  std::vector<double> values;
  double lowest = std::nan("");
  for (std::size_t r : feasible_rows(h)) {
    const double e = number_at(h, r, "evaluation"), v = number_at(h, r, "objective");
    each.points.push_back({e, v});
    lowest = std::isnan(lowest) ? v : std::min(lowest, v);
    if (!best.points.empty()) best.points.push_back({e, best.points.back()[1]});
    best.points.push_back({e, lowest});
    values.push_back(v);
  }
  p.x_range = {0, std::max(1.0, h.rows.size() - 1.0)};
  p.y_range = padded_range(values);
  p.lines = {best, each};
  const std::size_t infeasible = h.rows.size() - values.size();
  if (infeasible > 0) p.note = std::to_string(infeasible) + " infeasible evaluations not drawn";
  return p;
}

Panel parameter_panel(const Table& h, const std::string& key) {
  Panel p;
  p.title = key;
  p.xlabel = "evaluation";
  Line line{"", series_colour(0), {}};
  std::vector<double> values;
  for (std::size_t r = 0; r < h.rows.size(); ++r) {
    line.points.push_back({number_at(h, r, "evaluation"), number_at(h, r, key)});
    values.push_back(line.points.back()[1]);
  }
  p.x_range = {0, std::max(1.0, h.rows.size() - 1.0)};
  p.y_range = padded_range(values);
  p.lines = {line};
  const int best = best_feasible_row(h);
  if (best >= 0) p.note = "best: " + stat_text(number_at(h, best, key));
  return p;
}

}  // namespace

int best_feasible_row(const Table& h) {
  int best = -1;
  for (std::size_t r : feasible_rows(h)) {
    if (best < 0 || number_at(h, r, "objective") < number_at(h, best, "objective"))
      best = static_cast<int>(r);
  }
  return best;
}

Table tune_summary_table(const Table& h) {
  Table t{{"quantity", "first evaluation", "best feasible", "min feasible", "max feasible"}, {}};
  const int best = best_feasible_row(h);
  const std::vector<std::size_t> rows = feasible_rows(h);
  for (std::size_t c = 1; c < h.header.size(); ++c) {
    const std::string& name = h.header[c];
    if (name == "feasible") continue;
    const SampleStats s = column_stats(h, name, rows);
    t.rows.push_back({name, h.rows.empty() ? "-" : stat_text(number_at(h, 0, name)),
                      best < 0 ? "-" : stat_text(number_at(h, best, name)),
                      s.count ? stat_text(s.min) : "-", s.count ? stat_text(s.max) : "-"});
  }
  return t;
}

Chart tune_chart(const Table& h, const std::string& title) {
  Chart c;
  c.title = title;
  c.columns = 2;
  c.panel_width = 760;
  c.panel_height = 420;
  c.panels.push_back(objective_panel(h));
  for (const std::string& key : parameters(h)) c.panels.push_back(parameter_panel(h, key));
  return c;
}

void write_tune_report(const fs::path& dir, const std::string& name) {
  const Table h = read_csv_table(dir / "history.csv");
  const int best = best_feasible_row(h);
  const std::string counts =
      std::to_string(h.rows.size()) + " evaluations, " + std::to_string(feasible_rows(h).size()) +
      " feasible" +
      (best < 0 ? "" : ", the best evaluation " + h.rows[best][h.column("evaluation")]);
  write_summary_md(dir, "ppfc-sim tune " + name,
                   counts + ". Over the feasible evaluations: the first, the best, the range.",
                   markdown_table(tune_summary_table(h)));
  write_chart(tune_chart(h, "tune " + name + ": " + counts), dir / kTunePng);
}

}  // namespace ppfc::app
