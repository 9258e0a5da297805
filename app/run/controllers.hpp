#pragma once

// The scenario's controller settings in the controller library's own terms:
// where ControllerSection, ClikSection and LayerHeightSection (mm, ms) meet
// ControllerConfig, ClikGains and LayerHeightGains (SI), for the run model
// (run/run_config.hpp).

#include "ppfc/clik_controller.hpp"
#include "ppfc/controller.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/path_following_controller.hpp"
#include "scenario/scenario.hpp"

namespace ppfc::app {

// Table I and the solver's caps as the scenario sets them, at path.speed_mm_s
ControllerConfig controller_config(const Scenario& s);

// the layer-height law (22) as the scenario sets it
LayerHeightGains layer_height_gains(const Scenario& s);

// the baseline's gains as the scenario sets them, at path.speed_mm_s
ClikGains clik_gains(const Scenario& s);

// the controller of kind, for the model along the path, with the layer-height law (22)
std::unique_ptr<Controller> path_controller(ControllerKind kind, const ControllerConfig& ppfc,
                                            const ClikGains& clik,
                                            const LayerHeightGains& layer_height,
                                            const RobotModel& model, const Path& path);

}  // namespace ppfc::app
