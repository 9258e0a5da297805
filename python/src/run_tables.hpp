#pragma once

// A run folder as Python values: the metrics a dict generated from the
// metric list (metrics/metric_list.hpp), the record's fields (outcome, seed,
// scenario, hash) and each CSV file a dict of numpy columns, named and
// ordered as its header, read through the folder's one CSV reader
// (folder/csv_file.hpp). ppfc.Run (python/ppfc/__init__.py) turns the tables
// into structured arrays. A run from Python is written to a folder and read
// back like any other, so Run.trace is trace.csv, row for row.

#include <pybind11/pybind11.h>

#include <filesystem>

#include "folder/csv_file.hpp"
#include "folder/run_folder.hpp"
#include "metrics/metrics.hpp"

namespace ppfc::python {

// every metric by its name, of the list's type
pybind11::dict metrics_dict(const app::RunMetrics& m);

// a CSV file of the folder's dialect as {column: numpy array}: a column of
// numbers float64 (every cell reads back as the double the run wrote), one
// with any other text a str array
pybind11::dict csv_table(const app::CsvFile& csv);

// a finished run folder (app::load_run checks every file): {metrics, outcome,
// seed, scenario, scenario_hash, dof, target_height, path_speed, registration,
// trace, printed, path, deposit, scenario_yaml}
pybind11::dict folder_dict(const std::filesystem::path& dir);

}  // namespace ppfc::python
