// ppfc._core._run and _load_run: what ppfc-sim run does, and a run folder read back

#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "metrics/metrics.hpp"
#include "metrics/trace.hpp"
#include "ppfc/error.hpp"
#include "run/outputs.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "run_tables.hpp"
#include "scenario/scenario_loader.hpp"

namespace py = pybind11;

namespace ppfc::python {

namespace {

// ppfc-sim run SCENARIO [--overlay F]... [--set K=V]... [--out DIR]: the
// scenario composed as the command line composes it, its world built and
// run; the GIL released meanwhile (nothing here touches Python)
py::dict run(const std::string& scenario, const std::vector<std::string>& overlays,
             std::vector<std::string> sets, std::optional<std::uint64_t> seed,
             const std::string& out, bool quiet) {
  if (seed) sets.push_back("seed=" + std::to_string(*seed));
  app::RunResult result;
  Eigen::Matrix3Xd points, normals;
  std::vector<std::string> warnings;
  std::string yaml;
  int dof = 0;
  {
    py::gil_scoped_release release;
    const app::Scenario s = app::compose_scenario(scenario, overlays, sets);
    const app::World w = app::build_world(s);
    result = app::run_world(w, app::RunOptions{out, quiet, true, {}});
    points = w.path.points();
    normals = w.path.normals();
    warnings = w.warnings;
    yaml = app::to_yaml(w.scenario);
    dof = w.model.dof();
  }
  py::dict d = run_dict(result.metrics, result.trace, dof, points, normals, result.deposit);
  d["warnings"] = warnings;
  d["scenario_yaml"] = yaml;
  return d;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot read (not a finished run folder?)");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// a folder ppfc-sim run --out wrote: metrics.json (read strictly, as merge
// reads it), trace.csv, path.csv, deposit.csv and scenario.yaml
py::dict load_run(const std::string& folder) {
  const std::filesystem::path dir(folder);
  const std::filesystem::path metrics_file = dir / "metrics.json";
  app::RunMetrics m;
  try {
    m = app::metrics_from_json(nlohmann::json::parse(read_text(metrics_file)),
                               metrics_file.string());
  } catch (const nlohmann::json::exception& e) {
    throw Error(metrics_file.string() + ": not JSON: " + e.what());
  }
  const std::vector<app::TraceRow> trace = app::read_trace((dir / "trace.csv").string());
  Eigen::Matrix3Xd points, normals;
  app::read_path_csv((dir / "path.csv").string(), points, normals);
  const std::vector<app::DepositPoint> deposit =
      app::read_deposit_csv((dir / "deposit.csv").string());
  // the joints: trace.csv's header says how many (t, q, qd and 13 others), even without a row
  std::ifstream in(dir / "trace.csv");
  std::string header;
  std::getline(in, header);
  const int columns = static_cast<int>(std::count(header.begin(), header.end(), ',')) + 1;
  py::dict d = run_dict(m, trace, (columns - 1 - 13) / 2, points, normals, deposit);
  d["warnings"] = std::vector<std::string>{};
  d["scenario_yaml"] = read_text(dir / "scenario.yaml");
  return d;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("_run", &run, py::arg("scenario"), py::arg("overlays"), py::arg("sets"), py::arg("seed"),
        py::arg("out"), py::arg("quiet"));
  m.def("_load_run", &load_run, py::arg("folder"));
}

}  // namespace ppfc::python
