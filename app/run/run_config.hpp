#pragma once

// The run model: every part's settings in SI, built once from the scenario
// (run_config, at build_world) and const from then on. It is the one place
// where the scenario's units (the key names' mm, ms, deg; scenario/units.hpp)
// become the parts' SI. Each part's own struct sits beside the part:
// RangefinderConfig (rangefinder.hpp), RobotConfig (robot.hpp),
// EncoderConfig (encoders.hpp), PrintLimits (print_phase.hpp); the
// controllers take the library's own structs (controllers.hpp), the bead
// model its ExtruderSettings (metrics/bead.hpp).

#include "metrics/bead.hpp"
#include "ppfc/approach_controller.hpp"
#include "ppfc/clik_controller.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/path_following_controller.hpp"
#include "run/encoders.hpp"
#include "run/print_phase.hpp"
#include "run/rangefinder.hpp"
#include "run/robot.hpp"
#include "scenario/scenario.hpp"

namespace ppfc::app {

// a print in layers (layers.*; run/print_sequence.hpp, app/deposit)
struct LayersConfig {
  int count = 1;
  LayerFill fill = LayerFill::none;
  double height = 0.8e-3;  // m: each layer's thickness, h_d over the layer below
  bool rescan = false;
  // the bead is part of the world (a deposited surface fed by the nozzle):
  // more than one layer, or a flush fill
  bool on() const { return count > 1 || fill == LayerFill::flush; }
};

struct RunConfig {
  // the controllers: the PPFC (Table I) or the baseline, the layer-height
  // law (22) and the approach
  ControllerKind kind = ControllerKind::ppfc;
  ControllerConfig ppfc;
  ClikGains clik;
  LayerHeightGains layer_height;  // its target is h_d
  ApproachGains approach;
  PrintLimits print;
  // the robot, its encoders and its rangefinder
  RobotConfig robot;
  EncoderConfig encoders;
  RangefinderConfig rangefinder;
  // the bead: the head's flow, the intended bead's width (m)
  ExtruderSettings extruder;
  double bead_width = 0.0;
  // the run
  double control_period = 0.01;   // s
  double time_limit = 600.0;      // s of sim time
  double solve_time_limit = 0.0;  // s: a slower solve is an overrun
  double approach_clearance = 0;  // m above point 0 where the approach starts
  // a print in pieces (run/print_sequence.hpp): the nozzle lifts this far
  // over h_d between pieces (m)
  double travel_clearance = 3e-3;
  LayersConfig layers;
};

RunConfig run_config(const Scenario& s);

}  // namespace ppfc::app
