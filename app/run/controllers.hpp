#pragma once

// The scenario's controller settings in the controller library's own terms:
// the one place where ControllerSection and LayerHeightSection (mm, ms) meet
// ControllerConfig and LayerHeightGains (SI).

#include <memory>

#include "ppfc/clik_controller.hpp"
#include "ppfc/controller.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/path_following_controller.hpp"
#include "scenario/scenario.hpp"

namespace ppfc::app {

// Table I and the solver's caps as the scenario sets them, at path.speed_mm_s
ControllerConfig controller_config(const Scenario& s);

// the layer-height law (22) as the scenario sets it
std::unique_ptr<LayerHeightController> layer_height_controller(const Scenario& s);

// the baseline's gains as the scenario sets them, at path.speed_mm_s
ClikGains clik_gains(const Scenario& s);

// controller.kind's controller for the model along the path, with its layer-height law
std::unique_ptr<Controller> path_controller(const Scenario& s, const RobotModel& model,
                                            const Path& path);

}  // namespace ppfc::app
