#include "run_tables.hpp"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "folder/csv_file.hpp"
#include "metrics/metric_list.hpp"
#include "metrics/outcome.hpp"
#include "ppfc/error.hpp"

namespace py = pybind11;

namespace ppfc::python {

namespace {

// a column of numbers, or nothing when a cell is other text (or the column
// holds a study's scenario_hash: 16 hex digits, some of them all decimal)
bool numbers(const app::CsvFile& file, int column, py::array_t<double>& out) {
  if (file.header()[column] == "scenario_hash") return false;
  auto v = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < file.rows(); ++i) {
    try {
      v(static_cast<py::ssize_t>(i)) = file.number(i, column);
    } catch (const Error&) {
      return false;
    }
  }
  return true;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// the folder's tables a Run holds, by their file's name (NAME.csv)
constexpr const char* kTables[] = {"trace", "printed", "path", "deposit"};

}  // namespace

py::dict metrics_dict(const app::RunMetrics& m) {
  py::dict d;
#define PPFC_PY_METRIC(owner, member, ...) d[#member] = m.member;
  PPFC_METRICS(PPFC_PY_METRIC)
#undef PPFC_PY_METRIC
  return d;
}

py::dict csv_table(const app::CsvFile& csv) {
  py::dict out;
  const auto rows = static_cast<py::ssize_t>(csv.rows());
  for (int c = 0; c < static_cast<int>(csv.header().size()); ++c) {
    py::array_t<double> column(rows);
    if (numbers(csv, c, column)) {
      out[csv.header()[c].c_str()] = column;
      continue;
    }
    std::vector<std::string> cells(csv.rows());
    for (std::size_t i = 0; i < csv.rows(); ++i) cells[i] = csv.text(i, c);
    out[csv.header()[c].c_str()] = py::module_::import("numpy").attr("array")(cells, "U");
  }
  return out;
}

py::dict folder_dict(const std::filesystem::path& dir) {
  std::optional<app::RunFolder> folder;
  std::vector<app::CsvFile> tables;
  std::string yaml;
  {
    // the files read without the GIL; the tables made with it
    py::gil_scoped_release release;
    folder = app::load_run(dir);
    for (const char* table : kTables) tables.emplace_back(dir / (std::string(table) + ".csv"));
    yaml = read_text(dir / "scenario.yaml");
  }
  const app::RunFolder& f = *folder;
  const app::RunMetrics& m = f.metrics;
  py::dict d;
  d["metrics"] = metrics_dict(m);
  d["outcome"] = std::string(app::outcome_text(m.outcome));
  d["seed"] = m.seed;
  d["scenario"] = m.scenario;
  d["scenario_hash"] = m.scenario_hash;
  d["dof"] = f.setup.dof;
  d["target_height"] = f.setup.target_height;
  d["path_speed"] = f.setup.path_speed;
  d["registration"] = f.record.registration;
  for (std::size_t i = 0; i < tables.size(); ++i) d[kTables[i]] = csv_table(tables[i]);
  d["scenario_yaml"] = yaml;
  return d;
}

}  // namespace ppfc::python
