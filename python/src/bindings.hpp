#pragma once

// The parts of the extension ppfc._core, one function per part, each adding
// its classes and functions to the module (module.cpp calls them in order).
// The binding is thin: every function calls the C++ API that ppfc-sim and the
// controller library's users call, and nothing is computed twice.

#include <pybind11/pybind11.h>

namespace ppfc::python {

// ppfc.Error (ppfc::Error) and ppfc.ScenarioError (file, line, column, key, detail)
void bind_errors(pybind11::module_& m);

// keys(), metrics(), metric_names(), outcomes(), data_dir()
void bind_registry(pybind11::module_& m);

// _run() and _load_run(): one closed-loop run, or a run folder, as plain tables
void bind_run(pybind11::module_& m);

// _sweep(): a Monte-Carlo study through the batch engine, the GIL released
void bind_studies(pybind11::module_& m);

// the controller library's value types: gains, options, inputs, outputs, enums
void bind_controller_types(pybind11::module_& m);

// RobotModel, Kinematics, Path and the controllers (PPFC, PPFC+, CLIK)
void bind_controller(pybind11::module_& m);

}  // namespace ppfc::python
