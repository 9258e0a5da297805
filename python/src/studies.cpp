// ppfc._core._sweep: ppfc-sim sweep, the same engine on all cores, the GIL released

#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "bindings.hpp"
#include "common/csv.hpp"
#include "scenario/sweep_spec.hpp"
#include "sweep/sweep.hpp"

namespace py = pybind11;

namespace ppfc::python {

namespace {

// a study's CSV as {header, rows} of text cells (ppfc.Sweep types the columns)
py::dict csv_cells(const std::string& file) {
  const app::CsvTable t = app::read_csv(file);
  return py::dict(py::arg("header") = t.header, py::arg("rows") = t.rows);
}

// ppfc-sim sweep FILE --out DIR [--trials N] [--seed S] [--jobs J] [--shard I/N]
// [--resume | --restart] [--keep-runs] [--overlay F]... [--set K=V]...
py::dict sweep(const std::string& file, const std::string& out, std::optional<int> trials,
               std::optional<std::uint64_t> seed, int jobs, const std::string& shard,
               const std::vector<std::string>& overlays, const std::vector<std::string>& sets,
               bool resume, bool restart, bool keep_runs, bool quiet) {
  app::StudyOutcome r;
  {
    py::gil_scoped_release release;
    app::SweepSpec spec = app::load_sweep(file);
    spec.command_line_overlays = overlays;
    spec.command_line_sets = sets;
    app::SweepOptions o;
    o.out_dir = out;
    o.trials = trials;
    o.seed = seed;
    o.jobs = jobs;
    std::tie(o.shard_index, o.shard_count) = app::parse_shard(shard);
    o.resume = resume;
    o.restart = restart;
    o.keep_runs = keep_runs;
    o.quiet = quiet;
    r = app::run_sweep(spec, o);
  }
  return py::dict(py::arg("runs") = r.runs, py::arg("skipped") = r.skipped,
                  py::arg("failures") = r.failures, py::arg("wall_time_s") = r.wall_time_s,
                  py::arg("trials") = csv_cells(out + "/trials.csv"));
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("_sweep", &sweep, py::arg("file"), py::arg("out"), py::arg("trials"), py::arg("seed"),
        py::arg("jobs"), py::arg("shard"), py::arg("overlays"), py::arg("sets"), py::arg("resume"),
        py::arg("restart"), py::arg("keep_runs"), py::arg("quiet"));
  m.def("_read_csv", &csv_cells, py::arg("file"));
}

}  // namespace ppfc::python
