// ppfc._core._sweep, _compare and _budget: ppfc-sim sweep, compare and budget,
// the same study engine on all cores, the GIL released while it runs

#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "bindings.hpp"
#include "budget/budget.hpp"
#include "common/data_dir.hpp"
#include "compare/compare.hpp"
#include "folder/csv_file.hpp"
#include "run_tables.hpp"
#include "scenario/sweep_spec.hpp"
#include "sweep/sweep.hpp"

namespace py = pybind11;

namespace ppfc::python {

namespace {

// what a study call ran, and its journal (trials.csv, compare.csv, budget.csv)
// read back by the folder's CSV reader as numpy columns
py::dict study_dict(const app::StudyOutcome& r, const std::string& journal) {
  std::optional<app::CsvFile> file;
  {
    py::gil_scoped_release release;
    file.emplace(journal);
  }
  return py::dict(py::arg("runs") = r.runs, py::arg("skipped") = r.skipped,
                  py::arg("failures") = r.failures, py::arg("wall_time_s") = r.wall_time_s,
                  py::arg("summary") = r.summary, py::arg("table") = csv_table(*file));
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
  return study_dict(r, out + "/trials.csv");
}

// what compare and budget take alike (cli/study_cli.cpp's prepare_controller_study)
void controller_study(app::ControllerStudyOptions& o, const std::vector<std::string>& scenarios,
                      const std::vector<std::string>& controllers, int seeds,
                      const std::string& out, int jobs, bool resume, bool restart,
                      const std::vector<std::string>& overlays,
                      const std::vector<std::string>& sets) {
  o.scenarios = scenarios;
  o.controllers = controllers;
  o.seeds = seeds;
  o.out_dir = out;
  o.jobs = jobs;
  o.resume = resume;
  o.restart = restart;
  o.overlays = overlays;
  o.sets = sets;
  o.data_dir = app::data_dir();
}

// ppfc-sim compare SCENARIO... --controllers C,... --seeds N --out DIR
py::dict compare(const std::vector<std::string>& scenarios,
                 const std::vector<std::string>& controllers, int seeds, const std::string& out,
                 int jobs, bool resume, bool restart, const std::vector<std::string>& overlays,
                 const std::vector<std::string>& sets) {
  app::StudyOutcome r;
  {
    py::gil_scoped_release release;
    app::CompareOptions o;
    controller_study(o, scenarios, controllers, seeds, out, jobs, resume, restart, overlays, sets);
    r = app::run_compare(o);
  }
  return study_dict(r, out + "/" + app::kCompareCsv);
}

// ppfc-sim budget SCENARIO... --preset P --controllers C,... --seeds N --out DIR
py::dict budget(const std::vector<std::string>& scenarios, const std::string& preset,
                const std::vector<std::string>& controllers, int seeds, const std::string& out,
                int jobs, bool resume, bool restart, const std::vector<std::string>& overlays,
                const std::vector<std::string>& sets) {
  app::StudyOutcome r;
  {
    py::gil_scoped_release release;
    app::BudgetOptions o;
    controller_study(o, scenarios, controllers, seeds, out, jobs, resume, restart, overlays, sets);
    o.preset = preset;
    r = app::run_budget(o);
  }
  return study_dict(r, out + "/" + app::kBudgetCsv);
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("_sweep", &sweep, py::arg("file"), py::arg("out"), py::arg("trials"), py::arg("seed"),
        py::arg("jobs"), py::arg("shard"), py::arg("overlays"), py::arg("sets"), py::arg("resume"),
        py::arg("restart"), py::arg("keep_runs"), py::arg("quiet"));
  m.def("_compare", &compare, py::arg("scenarios"), py::arg("controllers"), py::arg("seeds"),
        py::arg("out"), py::arg("jobs"), py::arg("resume"), py::arg("restart"), py::arg("overlays"),
        py::arg("sets"));
  m.def("_budget", &budget, py::arg("scenarios"), py::arg("preset"), py::arg("controllers"),
        py::arg("seeds"), py::arg("out"), py::arg("jobs"), py::arg("resume"), py::arg("restart"),
        py::arg("overlays"), py::arg("sets"));
  m.def(
      "_read_csv", [](const std::string& file) { return csv_table(app::CsvFile(file)); },
      py::arg("file"));
}

}  // namespace ppfc::python
