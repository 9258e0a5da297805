#pragma once

// A study's results as typed rows: one per job (a sweep's
// trial, a compare's or a budget's run), its labels (the cells before the
// metrics in the study's table: trial, seed and the values drawn; scenario,
// controller, seed, source, run_dir), its run's metrics or why it has none,
// and its scenario's hash. Rows travel typed from the runs to the reports;
// their CSV (study/study.hpp) is a journal, read back only to resume a study
// or merge its shards.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/csv.hpp"
#include "metrics/metrics.hpp"

namespace ppfc::app {

struct StudyRow {
  std::vector<std::string> labels;
  std::optional<RunMetrics> metrics;  // none: the job did not run
  std::string error;                  // why not
  std::string scenario_hash;          // "" when the job had no scenario
  double seconds = 0;                 // the run's wall time (0: kept from an earlier call)

  // the run printed its path to the end
  bool completed() const { return metrics && metrics->outcome == Outcome::completed; }
};

// a study's rows and the names of their label columns
struct StudyRows {
  std::vector<std::string> label_columns;
  std::vector<StudyRow> rows;

  // the index of a label column; throws ppfc::Error naming it when it has none
  std::size_t label_index(const std::string& column) const;
  bool has_label(const std::string& column) const;
  // the rows that did not complete their path (or did not run)
  int failures() const;
};

// the rows with the same labels in the `by` columns, in the order they first appear
struct RowGroup {
  std::vector<std::string> labels;  // the labels of `by`
  std::vector<const StudyRow*> rows;
};
std::vector<RowGroup> group_rows(const StudyRows& rows, const std::vector<std::string>& by);

// the finite values of one metric over the rows that ran, in their order
std::vector<double> metric_values(const std::vector<const StudyRow*>& rows, MetricId id);
std::vector<double> metric_values(const std::vector<StudyRow>& rows, MetricId id);

// the table's header: the label columns, then metric_columns() (metrics/metric_cells.hpp)
std::vector<std::string> study_header(const std::vector<std::string>& label_columns);

// a row as its journal's cells: its labels, then its metrics' cells; a row
// that did not run has "error: <why>" as its outcome, its scenario's hash
// and nothing else
std::vector<std::string> row_cells(const StudyRow& row);

// the row that cells say, the first `labels` of them its labels (the inverse
// of row_cells: numbers written with 17 digits read back to the same double).
// Throws ppfc::Error naming `where` ("compare.csv:3") and the column.
StudyRow row_of_cells(const std::vector<std::string>& cells, std::size_t labels,
                      const std::string& where);

// the rows of a journal read whole (merge): its label columns are those
// before metric_columns(). Throws ppfc::Error naming the file: a header that
// does not end with this ppfc-sim's metric columns (a study of another
// version), a cell that is not what its column holds.
StudyRows study_rows(const CsvTable& table, const std::filesystem::path& file);

}  // namespace ppfc::app
