// ppfc._core: the extension under the Python package ppfc (python/ppfc/__init__.py)

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "common/heap.hpp"
#include "sim/mujoco_handles.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "ppfc-testbed's C++ core; import the package ppfc, which wraps it";
  // as ppfc-sim's main does: MuJoCo's errors become ppfc::Error, and the
  // heap keeps what a plant's build frees
  ppfc::app::install_mujoco_error_handler();
  ppfc::app::keep_freed_memory();
  ppfc::python::bind_errors(m);
  ppfc::python::bind_registry(m);
  ppfc::python::bind_controller_types(m);
  ppfc::python::bind_controller(m);
  ppfc::python::bind_run(m);
  ppfc::python::bind_studies(m);
}
