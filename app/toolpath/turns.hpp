#pragma once

// Corners rounded so that the controller can follow them. A corner is a
// vertex where the curve (in the skin frame's plane) turns by more than
// corner_angle; it becomes a circular arc of `radius` tangent to both sides,
// cut back by radius tan(turn / 2) along each. Where two corners share a
// side too short for both cut-backs, both shrink in proportion, and so does
// their radius: the result reports the smallest radius used. A zigzag's
// U-turn between lines one spacing w apart fits exactly with radius w / 2
// (the two cut-backs add up to the link between the lines whatever its
// slant), and the path's curvature stays at or below 1 / radius. A corner's
// arc passes r (1 / cos(turn / 2) - 1) inside its vertex: where that would
// exceed max_deviation, the corner takes the radius that passes exactly
// max_deviation inside (a sharp turn gets a tight arc rather than cutting
// the corner and leaving its outside bare).

#include <limits>

#include "toolpath/polygons.hpp"

namespace ppfc::app {

struct RoundedCurve {
  Polyline2 curve;
  double min_radius = 0.0;  // the smallest arc radius used (+inf when no corner), m
  int corners = 0;
};

RoundedCurve round_corners(const Polyline2& curve, bool closed, double radius, double corner_angle,
                           double arc_step,
                           double max_deviation = std::numeric_limits<double>::infinity());

}  // namespace ppfc::app
