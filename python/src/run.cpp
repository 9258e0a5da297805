// ppfc._core._run and _load_run: what ppfc-sim run does, and a run folder read back

#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "ppfc/error.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "run_tables.hpp"
#include "scenario/scenario_loader.hpp"

namespace py = pybind11;

namespace ppfc::python {

namespace {

// ppfc-sim run SCENARIO [--overlay F]... [--set K=V]... --out DIR: the
// scenario composed as the command line composes it, its world built and
// run into the folder out (ppfc.run passes a temporary one when the caller
// names none), the GIL released meanwhile (nothing here touches Python);
// then the folder read back by the one reader, as load_run reads it
py::dict run(const std::string& scenario, const std::vector<std::string>& overlays,
             std::vector<std::string> sets, std::optional<std::uint64_t> seed,
             const std::string& out, bool quiet) {
  if (out.empty()) throw Error("ppfc._core._run: out names no run folder");
  if (seed) sets.push_back("seed=" + std::to_string(*seed));
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;
    const app::Scenario s = app::compose_scenario(scenario, overlays, sets);
    const app::World w = app::build_world(s);
    warnings = w.warnings;
    app::run_world(w, app::RunOptions{out, quiet, false, {}});
  }
  py::dict d = folder_dict(out);
  d["warnings"] = warnings;
  return d;
}

py::dict load_run(const std::string& folder) {
  py::dict d = folder_dict(folder);
  d["warnings"] = std::vector<std::string>{};
  return d;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("_run", &run, py::arg("scenario"), py::arg("overlays"), py::arg("sets"), py::arg("seed"),
        py::arg("out"), py::arg("quiet"));
  m.def("_load_run", &load_run, py::arg("folder"));
}

}  // namespace ppfc::python
