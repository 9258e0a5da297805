#include "study/study_row.hpp"

#include <algorithm>
#include <cmath>

#include "metrics/metric_cells.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

constexpr const char* kErrorPrefix = "error: ";

std::size_t column_of(const std::string& name) {
  const std::vector<std::string>& c = metric_columns();
  return static_cast<std::size_t>(std::find(c.begin(), c.end(), name) - c.begin());
}

}  // namespace

std::size_t StudyRows::label_index(const std::string& column) const {
  const auto it = std::find(label_columns.begin(), label_columns.end(), column);
  if (it == label_columns.end()) throw Error("a study without the label column '" + column + "'");
  return static_cast<std::size_t>(it - label_columns.begin());
}

bool StudyRows::has_label(const std::string& column) const {
  return std::find(label_columns.begin(), label_columns.end(), column) != label_columns.end();
}

int StudyRows::failures() const {
  return static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](const StudyRow& r) { return !r.completed(); }));
}

std::vector<RowGroup> group_rows(const StudyRows& rows, const std::vector<std::string>& by) {
  std::vector<std::size_t> columns;
  for (const std::string& name : by) columns.push_back(rows.label_index(name));
  std::vector<RowGroup> groups;
  for (const StudyRow& r : rows.rows) {
    std::vector<std::string> labels;
    for (std::size_t c : columns) labels.push_back(r.labels.at(c));
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const RowGroup& g) { return g.labels == labels; });
    if (it == groups.end()) it = groups.insert(groups.end(), RowGroup{labels, {}});
    it->rows.push_back(&r);
  }
  return groups;
}

std::vector<double> metric_values(const std::vector<const StudyRow*>& rows, MetricId id) {
  std::vector<double> out;
  for (const StudyRow* r : rows) {
    if (!r->metrics) continue;
    const double v = metric_value(*r->metrics, id);
    if (std::isfinite(v)) out.push_back(v);
  }
  return out;
}

std::vector<double> metric_values(const std::vector<StudyRow>& rows, MetricId id) {
  std::vector<const StudyRow*> all;
  for (const StudyRow& r : rows) all.push_back(&r);
  return metric_values(all, id);
}

std::vector<std::string> study_header(const std::vector<std::string>& label_columns) {
  std::vector<std::string> header = label_columns;
  header.insert(header.end(), metric_columns().begin(), metric_columns().end());
  return header;
}

std::vector<std::string> row_cells(const StudyRow& row) {
  std::vector<std::string> cells = row.labels;
  if (row.metrics) {
    for (std::string& c : metric_cells(*row.metrics)) cells.push_back(std::move(c));
    return cells;
  }
  for (const std::string& column : metric_columns()) {
    cells.push_back(column == "outcome"         ? kErrorPrefix + row.error
                    : column == "scenario_hash" ? row.scenario_hash
                                                : "");
  }
  return cells;
}

StudyRow row_of_cells(const std::vector<std::string>& cells, std::size_t labels,
                      const std::string& where) {
  StudyRow r;
  r.labels.assign(cells.begin(), cells.begin() + std::min(labels, cells.size()));
  const std::string& outcome = cells.at(labels + column_of("outcome"));
  r.scenario_hash = cells.at(labels + column_of("scenario_hash"));
  if (outcome.rfind(kErrorPrefix, 0) == 0) {
    r.error = outcome.substr(std::string(kErrorPrefix).size());
    return r;
  }
  r.metrics = metrics_from_cells(cells, labels, where);
  return r;
}

StudyRows study_rows(const CsvTable& t, const std::filesystem::path& file) {
  const std::vector<std::string>& metrics = metric_columns();
  const bool ends_with_metrics =
      t.header.size() >= metrics.size() &&
      std::equal(metrics.begin(), metrics.end(), t.header.end() - metrics.size());
  if (!ends_with_metrics) {
    throw Error(file.string() +
                ":1: expected the labels, then this ppfc-sim's metric columns (ppfc-sim "
                "metrics); its columns are another version's: run the study again with this one");
  }
  StudyRows out;
  const std::size_t labels = t.header.size() - metrics.size();
  out.label_columns.assign(t.header.begin(), t.header.begin() + labels);
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    out.rows.push_back(
        row_of_cells(t.rows[k], labels, file.string() + ":" + std::to_string(k + 2)));
  }
  return out;
}

}  // namespace ppfc::app
