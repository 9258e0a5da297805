#include "compare/group_report.hpp"

#include <algorithm>

namespace ppfc::app {

namespace fs = std::filesystem;

namespace {

// the distinct values of some columns joined by " ", in the order they first appear
std::vector<std::string> distinct(const StudyRows& rows, const std::vector<std::string>& columns) {
  std::vector<std::string> out;
  for (const RowGroup& g : group_rows(rows, columns)) {
    std::string name;
    for (const std::string& l : g.labels) name += (name.empty() ? "" : " ") + l;
    out.push_back(name);
  }
  return out;
}

std::string joined(const std::vector<std::string>& labels, const std::vector<std::string>& by,
                   const std::vector<std::string>& columns) {
  std::string name;
  for (const std::string& c : columns) {
    const std::size_t i = std::find(by.begin(), by.end(), c) - by.begin();
    name += (name.empty() ? "" : " ") + labels.at(i);
  }
  return name;
}

// the bars of one metric: a category's series side by side, a whisker of one std on each
Panel metric_panel(const StudyRows& rows, const GroupReport& r, MetricId id) {
  Panel p;
  p.title = metric_title(metric(id));
  const std::vector<std::string> categories = distinct(rows, r.categories);
  const std::vector<std::string> series = distinct(rows, r.series);
  const double width = 0.8 / series.size();
  std::vector<double> extent = {0};
  for (const RowGroup& g : group_rows(rows, r.by)) {
    const SampleStats s = sample_stats(metric_values(g.rows, id));
    if (s.count == 0) continue;
    const std::size_t c =
        std::find(categories.begin(), categories.end(), joined(g.labels, r.by, r.categories)) -
        categories.begin();
    const std::size_t k =
        std::find(series.begin(), series.end(), joined(g.labels, r.by, r.series)) - series.begin();
    const double x0 = c - 0.4 + k * width;
    p.bars.push_back({x0, x0 + width * 0.9, 0, s.mean, series_colour(k)});
    const double mid = x0 + width * 0.45;
    p.bars.push_back({mid - width * 0.015,
                      mid + width * 0.015,
                      s.mean - s.std,
                      s.mean + s.std,
                      {0.15f, 0.15f, 0.15f}});
    extent.push_back(s.mean + s.std);
    extent.push_back(s.mean - s.std);
  }
  p.x_range = {-0.5, categories.size() - 0.5};
  // from 0 to a round top, unless a value is below 0
  const double lowest = *std::min_element(extent.begin(), extent.end());
  const double highest = *std::max_element(extent.begin(), extent.end());
  p.y_range = padded_range(extent);
  // headroom for the legend at the top right
  if (lowest >= 0) p.y_range = {0, round_top(1.3 * highest)};
  for (std::size_t c = 0; c < categories.size(); ++c)
    p.categories.push_back({1.0 * c, categories[c]});
  for (std::size_t k = 0; k < series.size(); ++k)
    p.lines.push_back({series[k], series_colour(k), {}});
  p.xlabel = "mean over the seeds, whisker: 1 std";
  return p;
}

}  // namespace

std::vector<MetricId> shown_metrics(const StudyRows& rows, const GroupReport& r) {
  std::vector<MetricId> out;
  for (const MetricId id : r.metrics) {
    if (!metric_values(rows.rows, id).empty()) out.push_back(id);
  }
  return out;
}

Table group_summary_table(const StudyRows& rows, const GroupReport& r) {
  Table t{r.by, {}};
  t.header.push_back("runs");
  t.header.push_back("completed");
  const std::vector<MetricId> metrics = shown_metrics(rows, r);
  for (const MetricId m : metrics) t.header.push_back(metric_title(metric(m)));
  for (const RowGroup& g : group_rows(rows, r.by)) {
    std::vector<std::string> row = g.labels;
    const long completed = std::count_if(g.rows.begin(), g.rows.end(),
                                         [](const StudyRow* x) { return x->completed(); });
    row.push_back(std::to_string(g.rows.size()));
    row.push_back(std::to_string(completed));
    for (const MetricId m : metrics) {
      row.push_back(mean_spread_text(sample_stats(metric_values(g.rows, m))));
    }
    t.rows.push_back(row);
  }
  return t;
}

Chart group_chart(const StudyRows& rows, const GroupReport& r) {
  Chart c;
  c.title = r.title;
  // many categories (budget's sources): one wide panel a row, their names whole
  const bool many = distinct(rows, r.categories).size() > 4;
  c.columns = many ? 1 : 2;
  c.panel_width = many ? 1400 : 760;
  c.panel_height = 420;
  for (const MetricId m : shown_metrics(rows, r)) c.panels.push_back(metric_panel(rows, r, m));
  return c;
}

std::string write_group_report(const fs::path& dir, const StudyRows& rows, const GroupReport& r) {
  const std::string text = std::to_string(rows.rows.size()) +
                           " runs. Each cell: the mean over the group's runs with a value, ± "
                           "their standard deviation.";
  const std::string summary =
      write_summary_md(dir, r.title, text, markdown_table(group_summary_table(rows, r)));
  write_chart(group_chart(rows, r), dir / r.png);
  return summary;
}

}  // namespace ppfc::app
