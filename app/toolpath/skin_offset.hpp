#pragma once

// Curves moved along the skin: each point of a curve on the skin walks a
// geodesic of the given length, leaving the curve at a right angle on the
// skin (along n x t, n the skin's normal and t the curve's tangent: to the
// curve's left seen from outside), in steps of at most `step` whose chords
// are put back on the skin and whose direction is carried from step to step
// in the skin's tangent plane. The curves stay in the skin frame's x-y plane
// (m); the skin over them is the chart's.
//
// For closed loops this is Clipper's offset done on the skin: where the
// loop turns away from its left side, a fan of geodesics in steps of at most
// fan_step fills the corner (a round join); where it turns towards it, the
// raw offset loops back on itself, and the loops' union where their winding
// number is positive (Chen and McMains, 2005) keeps the true offset, as it
// separates loops that pinch off and removes holes that close. Spikes of no
// width that the union leaves are opened away, and so are loops that are not
// part of the true offset (a loop that shrank past its own width turns inside
// out, and slivers of it can keep a positive winding): each point of a loop
// kept lies inside the area and at least 0.9 of the distance from its edge.

#include "toolpath/polygons.hpp"
#include "toolpath/skin_chart.hpp"

namespace ppfc::app {

struct SkinOffsetSettings {
  double sample_spacing = 0.1e-3;        // points on the curve before it moves, m (in the plane)
  double step = 0.25e-3;                 // a geodesic's longest step, m
  double fan_step = 5.0 * M_PI / 180.0;  // rad, between a corner's fan of geodesics
};

// The area on the loops' left (an outer edge counter-clockwise, holes
// clockwise) shrunk by `distance` along the skin: its edge moved that far
// inwards. Throws ppfc::Error naming the point whose geodesic leaves the skin.
Polygons shrink_along_skin(const Polygons& loops, double distance, const SkinChart& chart,
                           const SkinOffsetSettings& settings);

// An open line moved `distance` along the skin to its left, point by point
// (the line must bend gently enough not to fold over; the caller cuts it to
// where it is used). Points whose geodesic leaves the skin are left out.
Polyline2 line_along_skin(const Polyline2& line, double distance, const SkinChart& chart,
                          const SkinOffsetSettings& settings);

// the end of the geodesic of `length` from the skin point p along the unit
// tangent direction d (both skin frame), or nothing if it leaves the skin
std::optional<ChartPoint> walk_along_skin(const ChartPoint& p, const Eigen::Vector3d& d,
                                          double length, const SkinChart& chart, double step);

}  // namespace ppfc::app
