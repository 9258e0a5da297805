#pragma once

// What the print head does over a region: pieces, each one continuous
// extruding path on the skin, and a travel move between consecutive pieces.
//
// The representation: a path per piece, and the travel between them apart
// (not one path with extrusion flags). A piece is what the PPFC follows with
// the extruder on, as it follows today's single path; a travel move has the
// extruder off and deposits nothing: it lifts the nozzle from the end of one
// piece by the clearance along the skin's normal there, moves at that
// clearance above the skin (each point the skin point under the straight
// line in the skin frame's plane, moved out along its normal), and lowers
// along the normal onto the start of the next piece. Everything is in the
// skin frame, metres.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "toolpath/polygons.hpp"
#include "toolpath/skin_chart.hpp"

namespace ppfc::app {

enum class PieceKind { perimeter, infill, gcode };

struct ToolpathPiece {
  PieceKind kind = PieceKind::infill;
  int ring = -1;              // perimeter: 0 the outermost; -1 otherwise
  int layer = 0;              // gcode: the slicer's layer
  bool closed = false;        // a loop: its last point is its first
  Eigen::Matrix3Xd points;    // on the skin, about point_spacing apart along it
  Eigen::Matrix3Xd normals;   // unit, outward
  std::vector<double> speed;  // m/s at each point; empty: the path's speed

  double length() const;
};

struct TravelMove {
  Eigen::Matrix3Xd points;  // from the end of one piece to the start of the next
  double length() const;
};

// a piece shorter than the minimum: appended to a neighbour, or left out
struct ShortPiece {
  double length = 0.0;  // m
  bool merged = false;  // false: dropped
  int into = -1;        // merged: the piece (index in Toolpath::pieces) it became part of
};

struct Toolpath {
  std::vector<ToolpathPiece> pieces;
  std::vector<TravelMove> travel;  // travel[i] from pieces[i] to pieces[i + 1]
  std::vector<ShortPiece> short_pieces;
  double min_turn_radius = 0.0;  // the smallest corner radius used (in the plane), m

  double extruding_length() const;
  double travel_length() const;
};

// The curve over xy (skin frame plane, m) on the skin, with points spaced
// evenly about `spacing` along it between its ends and the vertices where it
// turns by more than 20 degrees, which are kept (a tight corner is not cut
// by the resampling). Throws ppfc::Error naming
// `what` and the point where the curve leaves the skin.
ToolpathPiece piece_on_skin(const Polyline2& xy, bool closed, const SkinChart& chart,
                            double spacing, const std::string& what);

// lift by clearance along the normal, move at the clearance, lower (m)
TravelMove travel_between(const ToolpathPiece& from, const ToolpathPiece& to,
                          const SkinChart& chart, double clearance, double spacing);

// travel between each consecutive pair
void add_travel(Toolpath& path, const SkinChart& chart, double clearance, double spacing);

}  // namespace ppfc::app
