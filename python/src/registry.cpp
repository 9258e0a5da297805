#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "common/data_dir.hpp"
#include "metrics/metric_facts.hpp"
#include "metrics/metric_list.hpp"
#include "metrics/outcome.hpp"
#include "scenario/schema.hpp"

namespace py = pybind11;

namespace ppfc::python {

namespace {

// the metric list's type of each metric ("double", "int", "long"), for numpy
const char* metric_type(app::MetricId id) {
  switch (id) {
#define PPFC_PY_METRIC_TYPE(owner, member, type, ...) \
  case app::MetricId::member:                         \
    return #type;
    PPFC_METRICS(PPFC_PY_METRIC_TYPE)
#undef PPFC_PY_METRIC_TYPE
  }
  return "double";
}

// ppfc-sim keys, one dict per key in schema order
py::list keys() {
  const app::Scenario defaults;
  py::list out;
  for (const app::detail::Key& k : app::detail::schema()) {
    out.append(py::dict(py::arg("key") = k.path, py::arg("type") = k.type,
                        py::arg("range") = k.range, py::arg("unit") = k.unit,
                        py::arg("default") = k.write(defaults), py::arg("description") = k.doc));
  }
  return out;
}

// ppfc-sim metrics, one dict per metric in the list's order
py::list metrics() {
  py::list out;
  for (const app::MetricFacts& f : app::metric_facts()) {
    out.append(py::dict(py::arg("name") = f.name, py::arg("type") = metric_type(f.id),
                        py::arg("unit") = f.unit, py::arg("better") = app::better_text(f.better),
                        py::arg("machine_dependent") = f.machine_dependent,
                        py::arg("gate_relative") = f.gate.relative,
                        py::arg("gate_floor") = f.gate.floor, py::arg("label") = f.label,
                        py::arg("description") = f.description));
  }
  return out;
}

py::list outcomes() {
  py::list out;
#define PPFC_PY_OUTCOME(value, what) out.append(py::make_tuple(#value, what));
  PPFC_OUTCOMES(PPFC_PY_OUTCOME)
#undef PPFC_PY_OUTCOME
  return out;
}

}  // namespace

void bind_registry(py::module_& m) {
  m.def("keys", &keys,
        "keys() -> list of dict: every scenario key (key, type, range, unit, default, "
        "description), as `ppfc-sim keys` lists them");
  m.def("metrics", &metrics,
        "metrics() -> list of dict: the metric registry (name, type, unit, better, "
        "machine_dependent, gate_relative, gate_floor, label, description), as `ppfc-sim "
        "metrics` lists it");
  m.def("outcomes", &outcomes,
        "outcomes() -> list of (value, meaning): how a run can end (Run.outcome)");
  m.def(
      "data_dir", [] { return app::data_dir(); },
      "data_dir() -> str: the folder of scenes/, assets/ and scenarios/ ($PPFC_DATA_DIR, else "
      "the source tree the module was built from)");
}

}  // namespace ppfc::python
