#pragma once

// A G-code program placed on the skin: its X0 Y0 at `origin` in the skin
// frame's plane, its X and Y along the frame's x and y, each point put on
// the skin down the frame's z (Z is the slicer's layer and is not used).
// Each run of consecutive extruding moves of a layer is a piece; the
// preamble's moves and every move that does not extrude are travel, which
// becomes the toolpath's own travel between pieces (lift, move, lower).
// With use_feed_rate, each point of a piece carries the F of its move.

#include "toolpath/gcode.hpp"
#include "toolpath/toolpath.hpp"

namespace ppfc::app {

struct GcodePlacement {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // skin frame, m
  bool use_feed_rate = false;
  double point_spacing = 0.2e-3;   // m
  double travel_clearance = 3e-3;  // m
  int max_layers = 1;              // a program with more is refused
};

// Throws ScenarioError naming the line where a layer beyond max_layers
// starts, ppfc::Error when the program extrudes nothing in a layer or a
// piece leaves the skin.
Toolpath place_gcode(const GcodeProgram& program, const SkinChart& chart,
                     const GcodePlacement& placement);

// the pieces' polylines in the skin frame's plane (m), before they go onto the skin
std::vector<Polyline2> gcode_polylines(const GcodeProgram& program, const GcodePlacement& placement,
                                       std::vector<std::vector<double>>* feeds = nullptr);

}  // namespace ppfc::app
