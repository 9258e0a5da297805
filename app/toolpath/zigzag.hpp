#pragma once

// The zigzag's lines: geodesic parallels on the skin, one line spacing
// apart along it, cut to the area they fill, and chained into pieces.
//
// The first line is the straight line in the skin frame's plane at the
// infill angle through the area's point furthest to its right (angle 0:
// lines along the skin frame's x); each next line is the previous one moved
// one spacing to its left along the skin (skin_offset.hpp), so that
// neighbouring lines are exactly one spacing apart on the skin wherever they
// are, however the skin curves. The lines are shifted by half of what is
// left over at the far side, so that both ends of the area get the same
// margin. A chain runs along a line, links to the nearest end of an unused
// piece of the next line when the link is short (max_link) and stays in
// link_area, and runs back along it; where no piece of the next line
// qualifies (a notch, a hole, the area's end) the chain ends and another
// starts.

#include <vector>

#include "toolpath/polygons.hpp"
#include "toolpath/skin_chart.hpp"
#include "toolpath/skin_offset.hpp"

namespace ppfc::app {

struct ZigzagLines {
  // each line's pieces inside the area, along the infill direction, in
  // order along it; lines in order from the first
  std::vector<std::vector<Polyline2>> lines;
  double first_offset = 0.0;  // the first line's distance from the area's right edge, m
};

ZigzagLines zigzag_lines(const Polygons& area, const SkinChart& chart, double angle, double spacing,
                         const SkinOffsetSettings& offset);

// the chains, each a polyline in the plane (lines and the links between them)
std::vector<Polyline2> chain_zigzag(const ZigzagLines& lines, const Polygons& link_area,
                                    double max_link);

}  // namespace ppfc::app
