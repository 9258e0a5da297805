// The controller library's value types as Python classes: each field under
// its C++ name (SI units), vectors as numpy arrays (copied in and out)

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "ppfc/clik_controller.hpp"
#include "ppfc/controller.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/path_following_controller.hpp"

namespace py = pybind11;

namespace ppfc::python {

namespace {

#define PPFC_PY_FIELD(cls, field) .def_readwrite(#field, &cls::field)

void bind_enums(py::module_& m) {
  py::enum_<StepStatus>(m, "StepStatus", "what a control step did (ppfc::StepStatus)")
      .value("ok", StepStatus::ok)
      .value("fallback", StepStatus::fallback)
      .value("stopped", StepStatus::stopped)
      .value("path_complete", StepStatus::path_complete);
  py::enum_<SolveStatus>(m, "SolveStatus", "how the OCP's solve ended (ppfc::SolveStatus)")
      .value("converged", SolveStatus::converged)
      .value("iteration_limit", SolveStatus::iteration_limit)
      .value("time_limit", SolveStatus::time_limit)
      .value("stalled", SolveStatus::stalled)
      .value("infeasible", SolveStatus::infeasible)
      .value("failed", SolveStatus::failed);
  py::enum_<IntegrationBase>(m, "IntegrationBase", "where block (b) integrates u_1 from")
      .value("measured_velocity", IntegrationBase::measured_velocity)
      .value("previous_command", IntegrationBase::previous_command);
  py::enum_<PreviousInput>(m, "PreviousInput", "the u_0 the next OCP's k_du term compares with")
      .value("applied", PreviousInput::applied)
      .value("optimizer", PreviousInput::optimizer)
      .value("commanded", PreviousInput::commanded);
  py::enum_<Projection>(m, "Projection", "how (c) removes the motion along the tool axis")
      .value("joint", Projection::joint)
      .value("task", Projection::task);
  py::enum_<AlignmentNormal>(m, "AlignmentNormal", "where (12) takes its desired normal")
      .value("predicted", AlignmentNormal::predicted)
      .value("reference", AlignmentNormal::reference);
}

void bind_config(py::module_& m) {
  py::class_<CostGains>(m, "CostGains", "Table I of the paper, SI units")
      .def(py::init<>()) PPFC_PY_FIELD(CostGains, k_u) PPFC_PY_FIELD(CostGains, k_du)
          PPFC_PY_FIELD(CostGains, k_qd) PPFC_PY_FIELD(CostGains, k_d) PPFC_PY_FIELD(CostGains, k_a)
              PPFC_PY_FIELD(CostGains, k_v) PPFC_PY_FIELD(CostGains, pd_dot);
  py::class_<OcpConfig>(m, "OcpConfig", "the OCP (3)-(14): horizon h_p, dt (s), gains")
      .def(py::init<>()) PPFC_PY_FIELD(OcpConfig, horizon) PPFC_PY_FIELD(OcpConfig, dt)
          PPFC_PY_FIELD(OcpConfig, gains) PPFC_PY_FIELD(OcpConfig, alignment)
              PPFC_PY_FIELD(OcpConfig, terminal_weight);
  py::class_<SolverOptions>(m, "SolverOptions", "Algorithm 2 and its SQP's caps and tolerances")
      .def(py::init<>()) PPFC_PY_FIELD(SolverOptions, max_outer_iterations)
          PPFC_PY_FIELD(SolverOptions, outer_tolerance)
              PPFC_PY_FIELD(SolverOptions, max_sqp_iterations)
                  PPFC_PY_FIELD(SolverOptions, step_tolerance)
                      PPFC_PY_FIELD(SolverOptions, decrease_tolerance)
                          PPFC_PY_FIELD(SolverOptions, max_qp_iterations)
                              PPFC_PY_FIELD(SolverOptions, max_line_search_steps)
                                  PPFC_PY_FIELD(SolverOptions, stall_tolerance)
                                      PPFC_PY_FIELD(SolverOptions, segments_each_step)
                                          PPFC_PY_FIELD(SolverOptions, armijo)
                                              PPFC_PY_FIELD(SolverOptions, time_limit_s);
  py::class_<ControllerConfig>(m, "ControllerConfig", "the PPFC's configuration (Fig. 4)")
      .def(py::init<>()) PPFC_PY_FIELD(ControllerConfig, ocp)
          PPFC_PY_FIELD(ControllerConfig, solver) PPFC_PY_FIELD(ControllerConfig, integration)
              PPFC_PY_FIELD(ControllerConfig, previous_input)
                  PPFC_PY_FIELD(ControllerConfig, projection);
  py::class_<LayerHeightGains>(m, "LayerHeightGains", "(22): target h_d (m), gain, max_speed")
      .def(py::init<>()) PPFC_PY_FIELD(LayerHeightGains, target)
          PPFC_PY_FIELD(LayerHeightGains, gain) PPFC_PY_FIELD(LayerHeightGains, max_speed);
  py::class_<ClikGains>(m, "ClikGains", "the CLIK baseline's gains")
      .def(py::init<>()) PPFC_PY_FIELD(ClikGains, k_p) PPFC_PY_FIELD(ClikGains, k_r)
          PPFC_PY_FIELD(ClikGains, k_c) PPFC_PY_FIELD(ClikGains, max_lag)
              PPFC_PY_FIELD(ClikGains, pd_dot) PPFC_PY_FIELD(ClikGains, dt);
}

void bind_step_types(py::module_& m) {
  py::class_<SegmentLocation>(m, "SegmentLocation", "Algorithm 1: segment k, lambda along it (m)")
      .def(py::init<>()) PPFC_PY_FIELD(SegmentLocation, k)
      .def_readwrite("lambda_", &SegmentLocation::lambda);
  py::class_<SolveStats>(m, "SolveStats", "the OCP's solve in a step")
      .def(py::init<>()) PPFC_PY_FIELD(SolveStats, status)
          PPFC_PY_FIELD(SolveStats, outer_iterations) PPFC_PY_FIELD(SolveStats, sqp_iterations)
              PPFC_PY_FIELD(SolveStats, qp_iterations) PPFC_PY_FIELD(SolveStats, cost)
                  PPFC_PY_FIELD(SolveStats, kkt_residual) PPFC_PY_FIELD(SolveStats, solve_time_s);
  py::class_<SensorReading>(m, "SensorReading", "the gap along the tool axis (m) and its validity")
      .def(py::init<double, bool>(), py::arg("value") = 0.0, py::arg("valid") = false)
          PPFC_PY_FIELD(SensorReading, value) PPFC_PY_FIELD(SensorReading, valid);
  py::class_<ControlInput>(m, "ControlInput",
                           "what the robot measured: q, qd (rad, rad/s), reading")
      .def(py::init<int>(), py::arg("dof")) PPFC_PY_FIELD(ControlInput, q)
          PPFC_PY_FIELD(ControlInput, qd) PPFC_PY_FIELD(ControlInput, reading);
  py::class_<ControlOutput>(m, "ControlOutput", "what a control period gives back")
      .def(py::init<int>(), py::arg("dof")) PPFC_PY_FIELD(ControlOutput, qd_command)
          PPFC_PY_FIELD(ControlOutput, qd_ppfc) PPFC_PY_FIELD(ControlOutput, qd_ec)
              PPFC_PY_FIELD(ControlOutput, u) PPFC_PY_FIELD(ControlOutput, status)
                  PPFC_PY_FIELD(ControlOutput, solve) PPFC_PY_FIELD(ControlOutput, location)
                      PPFC_PY_FIELD(ControlOutput, axial_speed)
                          PPFC_PY_FIELD(ControlOutput, command_limited);
}

#undef PPFC_PY_FIELD

}  // namespace

void bind_controller_types(py::module_& m) {
  bind_enums(m);
  bind_config(m);
  bind_step_types(m);
}

}  // namespace ppfc::python
