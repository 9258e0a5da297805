#pragma once

// A run's metrics as cells of a study's CSV (trials.csv, compare.csv,
// budget.csv): one column per key of metrics.json but seed and scenario (a
// study's labels hold them), in metrics.json's (sorted) order; doubles with
// 17 significant digits, so that a cell reads back to the same double. The
// CSV is a journal: read back only to resume a study or merge its shards.

#include <string>
#include <vector>

#include "metrics/metrics.hpp"

namespace ppfc::app {

// the columns, sorted by name: every metric, outcome and scenario_hash
const std::vector<std::string>& metric_columns();

// the run's cells of metric_columns(), in order
std::vector<std::string> metric_cells(const RunMetrics& m);

// a double as its cell: 17 significant digits ("nan", "inf" as printed)
std::string metric_cell(double v);

// the metrics that cells[first ...] hold (cells of metric_columns(), in
// order; seed and scenario stay as RunMetrics{} has them). Throws
// ppfc::Error naming `where` ("trials.csv:4"), the column, what was expected
// and what was found: a cell that is not a number, or an outcome it does not
// know.
RunMetrics metrics_from_cells(const std::vector<std::string>& cells, std::size_t first,
                              const std::string& where);

}  // namespace ppfc::app
