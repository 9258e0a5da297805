#pragma once

// The zigzag's lines: geodesic parallels on the skin, one line spacing
// apart along it, each as long as its band needs, and chained into pieces.
//
// The first line is the straight line in the skin frame's plane at the
// infill angle through the area's point furthest to its right (angle 0:
// lines along the skin frame's x); each next line is the previous one moved
// one spacing to its left along the skin (skin_offset.hpp), so that
// neighbouring lines are exactly one spacing apart on the skin wherever they
// are, however the skin curves. The lines are shifted by half of what is
// left over at the far side, so that both ends of the area get the same
// margin. Each line covers its band (half a spacing to either side of it,
// along the skin): it runs as far along itself as any part of the area
// within its band, so that where the area's edge runs slanted to the lines
// its bead still reaches that edge (a line cut where its centre meets the
// edge would leave a wedge of its band bare at every end), and is then cut
// to `keep`, where its centre may go. A chain runs along a line, links to the nearest end of an
// unused piece of the next line when the link is short (max_link) and stays in link_area, and runs
// back along it; where no piece of the next line qualifies (a notch, a hole, the area's end) the
// chain ends and another starts.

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

// area: what the lines' beads must cover; keep: where the lines may run
ZigzagLines zigzag_lines(const Polygons& area, const Polygons& keep, const SkinChart& chart,
                         double angle, double spacing, const SkinOffsetSettings& offset);

// the chains, each a polyline in the plane (lines and the links between them)
std::vector<Polyline2> chain_zigzag(const ZigzagLines& lines, const Polygons& link_area,
                                    double max_link);

}  // namespace ppfc::app
