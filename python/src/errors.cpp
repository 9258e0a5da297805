#include <exception>

#include "bindings.hpp"
#include "ppfc/error.hpp"
#include "yaml/error.hpp"

namespace py = pybind11;

namespace ppfc::python {

// ppfc::Error is ppfc.Error (a RuntimeError); app::ScenarioError is
// ppfc.ScenarioError, its message the command line's ("nominal.yaml:12:12:
// key 'path.pattern': expected ...") and its parts as attributes
void bind_errors(py::module_& m) {
  static py::exception<ppfc::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<app::ScenarioError> scenario_error(m, "ScenarioError", error.ptr());
  error.doc() = "an error at the edges of ppfc (a file, a URDF, a path, a run folder)";
  scenario_error.doc() =
      "bad input, located: str(e) is ppfc-sim's message; e.file, e.line, e.column (1-based, 0 "
      "when unknown), e.key ('' for a syntax error) and e.detail (what was expected and found)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const app::ScenarioError& e) {
      py::object x = py::handle(scenario_error.ptr())(e.what());
      x.attr("file") = e.file();
      x.attr("line") = e.line();
      x.attr("column") = e.column();
      x.attr("key") = e.key();
      x.attr("detail") = e.detail();
      PyErr_SetObject(scenario_error.ptr(), x.ptr());
    } catch (const ppfc::Error& e) {
      error(e.what());
    }
  });
}

}  // namespace ppfc::python
