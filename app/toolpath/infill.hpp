#pragma once

// The infill that covers a print region on the curved skin.
//
// - contour: loops parallel to the edge, the first half a bead width inside
//   it, each next one line spacing further in (along the skin:
//   skin_offset.hpp), until the region is full;
// - zigzag: lines at the infill angle, line spacing apart along the skin,
//   cut to the region shrunk by half a bead width, chained with U-turns
//   (zigzag.hpp);
// - contour_zigzag: `perimeters` loops, then the zigzag inside the last
//   one: its beads cover the inside of that loop's bead and `overlap` bead
//   widths into it, its lines run on or inside the loop (so that its beads
//   stay inside the region).
//
// Corners and U-turns are arcs of turn_radius where they fit, and of less
// where an arc of turn_radius would pass more than corner_deviation inside
// the corner and leave its outside bare (turns.hpp);
// pieces shorter than min_piece_length are appended to a piece whose end is
// a short link away, or dropped, and the toolpath says which. Perimeters
// print first, outermost first, then the zigzag; each next piece is the one
// whose start (or end: it is then reversed; or any point of a loop) is
// nearest the last piece's end.

#include "toolpath/region.hpp"
#include "toolpath/skin_offset.hpp"
#include "toolpath/toolpath.hpp"

namespace ppfc::app {

enum class InfillPattern { zigzag, contour, contour_zigzag };

struct InfillSettings {
  InfillPattern pattern = InfillPattern::contour_zigzag;
  int perimeters = 1;            // contour_zigzag: loops before the zigzag (>= 1)
  double angle = 0.0;            // the zigzag's direction from the skin frame's x, rad
  double line_spacing = 0.8e-3;  // between neighbouring lines, along the skin, m
  double bead_width = 0.8e-3;    // the outermost line is half of it inside the edge, m
  double overlap = 0.15;  // of a bead width, the zigzag's cover into the innermost loop's bead
  double turn_radius = 0.4e-3;                // corners and U-turns (less where it does not fit), m
  double corner_angle = 20.0 * M_PI / 180.0;  // a turn sharper than this is a corner, rad
  double corner_deviation = 0.1e-3;           // a corner's arc passes at most this far inside it, m
  double min_piece_length = 2e-3;             // m
  double point_spacing = 0.2e-3;              // between a piece's points along the skin, m
  double travel_clearance = 3e-3;             // the lift between pieces, along the normal, m
  SkinOffsetSettings offset;
};

// the lines as planned, for the line spacing metric: each level (a
// perimeter ring, or a zigzag line) as its pieces in the plane; levels in
// order, so that neighbouring levels are neighbouring lines
struct InfillLevels {
  std::vector<std::vector<Polyline2>> rings;
  std::vector<std::vector<Polyline2>> zigzag;
};

struct InfillPlan {
  Toolpath path;
  InfillLevels levels;
};

// Throws ppfc::Error on bad settings or where the infill leaves the skin.
InfillPlan plan_infill(const PrintRegion& region, const SkinChart& chart,
                       const InfillSettings& settings);

}  // namespace ppfc::app
