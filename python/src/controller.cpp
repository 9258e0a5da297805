// The controller library from Python: a robot model from its URDF, its
// kinematics, a path, and the controllers behind ppfc::Controller's
// update(input, output), so that a user's own plant can be driven from Python

#include "ppfc/controller.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "ppfc/clik_controller.hpp"
#include "ppfc/error.hpp"
#include "ppfc/path_following_controller.hpp"
#include "ppfc/robot_model.hpp"
#include "run/controllers.hpp"
#include "run/run_config.hpp"
#include "scenario/scenario_loader.hpp"

namespace py = pybind11;

namespace ppfc::python {

namespace {

// update() reads and writes the vectors unchecked (it never throws): the
// sizes are checked here, at the edge
StepStatus checked_update(Controller& c, const ControlInput& in, ControlOutput& out) {
  const Eigen::Index n = c.dof();
  if (in.q.size() != n || in.qd.size() != n)
    throw py::value_error("ControlInput: expected q and qd of " + std::to_string(n) +
                          " joints, found " + std::to_string(in.q.size()) + " and " +
                          std::to_string(in.qd.size()));
  if (out.qd_command.size() != n || out.qd_ppfc.size() != n || out.qd_ec.size() != n ||
      out.u.size() != n)
    throw py::value_error("ControlOutput: expected one made for " + std::to_string(n) +
                          " joints (ControlOutput(dof))");
  return c.update(in, out);
}

// the scenario's controller (controller.kind, PPFC+'s switches from an overlay
// such as scenarios/tuned/plus.yaml, the layer-height law) for model and path,
// as ppfc-sim run builds it (the run model, run/run_config.hpp, and
// run/controllers.hpp)
std::unique_ptr<Controller> from_scenario(const std::string& scenario, const RobotModel& model,
                                          const Path& path,
                                          const std::vector<std::string>& overlays,
                                          const std::vector<std::string>& sets) {
  const app::RunConfig c = app::run_config(app::compose_scenario(scenario, overlays, sets));
  return app::path_controller(c.kind, c.ppfc, c.clik, c.layer_height, model, path);
}

void bind_model(py::module_& m) {
  py::class_<LimitOverrides>(m, "LimitOverrides", "replacements for the URDF's limits")
      .def(py::init<>())
      .def_readwrite("q_min", &LimitOverrides::q_min)
      .def_readwrite("q_max", &LimitOverrides::q_max)
      .def_readwrite("qd_max", &LimitOverrides::qd_max)
      .def_readwrite("position_margin", &LimitOverrides::position_margin);
  py::class_<RobotModel>(m, "RobotModel", "a serial chain read once from a URDF (ppfc::RobotModel)")
      .def_static("from_urdf_file", &RobotModel::from_urdf_file, py::arg("path"),
                  py::arg("base_link") = "panda_link0", py::arg("tool_link") = "panda_tool",
                  py::arg("overrides") = LimitOverrides{},
                  "from_urdf_file(path, base_link='panda_link0', tool_link='panda_tool') -> "
                  "RobotModel; raises ppfc.Error naming the file and element")
      .def_property_readonly("dof", &RobotModel::dof)
      .def_property_readonly("joint_names", &RobotModel::joint_names)
      .def_property_readonly("q_min", &RobotModel::q_min)
      .def_property_readonly("q_max", &RobotModel::q_max)
      .def_property_readonly("qd_max", &RobotModel::qd_max);
  py::class_<Kinematics>(m, "Kinematics", "tool pose and Jacobian at q (base frame, m)")
      .def(py::init<int>(), py::arg("dof"))
      .def_readonly("p", &Kinematics::p)
      .def_readonly("R", &Kinematics::R)
      .def_readonly("n", &Kinematics::n)
      .def_readonly("J", &Kinematics::J);
  m.def(
      "forward_kinematics",
      [](const RobotModel& model, const Eigen::VectorXd& q) {
        if (q.size() != model.dof())
          throw py::value_error("forward_kinematics: expected " + std::to_string(model.dof()) +
                                " joint angles, found " + std::to_string(q.size()));
        Kinematics kin(model.dof());
        forward_kinematics(model, q, kin);
        return kin;
      },
      py::arg("model"), py::arg("q"),
      "forward_kinematics(model, q) -> Kinematics: p, R, n (R's z column) and J [J_p; J_r]");
}

void bind_path(py::module_& m) {
  py::class_<Path>(m, "Path", "the desired path {P_d, N_d} (ppfc::Path), metres")
      .def(py::init<const Eigen::Matrix3Xd&, const Eigen::Matrix3Xd&, double>(), py::arg("points"),
           py::arg("normals"), py::arg("min_segment_length") = Path::kDefaultMinSegmentLength,
           "Path(points, normals): 3 x N arrays, unit inward normals; raises ppfc.Error naming "
           "the offending index")
      .def_property_readonly("size", &Path::size)
      .def_property_readonly("points", &Path::points)
      .def_property_readonly("normals", &Path::normals)
      .def("total_length", &Path::total_length)
      .def("arc_length", &Path::arc_length, py::arg("k"))
      .def("closest_segment", &Path::closest_segment, py::arg("p"), py::arg("k0") = 0,
           "Algorithm 1 from segment k0 -> SegmentLocation")
      .def("plane_offset", &Path::plane_offset, py::arg("k"), py::arg("p"),
           "(10)-(11): the offset of p from segment k's plane; its norm is d_k")
      .def("interpolated_normal", &Path::interpolated_normal, py::arg("k"), py::arg("lambda_"),
           "(7): the desired normal at lambda along segment k");
}

void bind_controllers(py::module_& m) {
  py::class_<Controller>(m, "Controller",
                         "a path controller (ppfc::Controller): update(input, output) once per "
                         "control period, as in C++")
      .def("update", &checked_update, py::arg("input"), py::arg("output"),
           "update(input: ControlInput, output: ControlOutput) -> StepStatus: one control period "
           "from the measured state; fills every field of output")
      .def("reset", &Controller::reset, "start over at the path's start")
      .def_property_readonly("path", &Controller::path, py::return_value_policy::reference_internal)
      .def_property_readonly("dof", &Controller::dof)
      .def_static(
          "from_scenario", &from_scenario, py::arg("scenario"), py::arg("model"), py::arg("path"),
          py::arg("overlays") = std::vector<std::string>{},
          py::arg("sets") = std::vector<std::string>{},
          "from_scenario(scenario, model, path, overlays=[], sets=[]) -> Controller: the "
          "scenario's controller.kind (paper, or PPFC+ with overlays=[.../tuned/plus.yaml], "
          "or clik) with its layer-height law, as ppfc-sim run builds it");
  py::class_<PathFollowingController, Controller>(m, "PathFollowingController",
                                                  "the paper's PPFC with the layer-height law (22)")
      .def(py::init([](RobotModel model, Path path, ControllerConfig config, LayerHeightGains g) {
             return std::make_unique<PathFollowingController>(
                 std::move(model), std::move(path), config,
                 std::make_unique<LayerHeightController>(g));
           }),
           py::arg("model"), py::arg("path"), py::arg("config") = ControllerConfig{},
           py::arg("layer_height") = LayerHeightGains{})
      .def_property_readonly("config", &PathFollowingController::config)
      .def_property_readonly("next_u0", &PathFollowingController::next_u0)
      .def_property_readonly("solution", &PathFollowingController::solution);
  py::class_<ClikController, Controller>(m, "ClikController", "the CLIK baseline")
      .def(py::init([](RobotModel model, Path path, ClikGains gains, LayerHeightGains g) {
             return std::make_unique<ClikController>(std::move(model), std::move(path), gains,
                                                     std::make_unique<LayerHeightController>(g));
           }),
           py::arg("model"), py::arg("path"), py::arg("gains") = ClikGains{},
           py::arg("layer_height") = LayerHeightGains{})
      .def_property_readonly("gains", &ClikController::gains)
      .def_property_readonly("reference_arc", &ClikController::reference_arc);
}

}  // namespace

void bind_controller(py::module_& m) {
  bind_model(m);
  bind_path(m);
  bind_controllers(m);
}

}  // namespace ppfc::python
