#pragma once

// Planar polygons and polylines in the skin frame's x-y plane (m), and the
// Clipper operations on them (libpolyclipping: integer coordinates, here
// nanometres). A polygon is a closed loop without its first point repeated;
// an outer loop runs counter-clockwise seen from +z (positive area), a hole
// clockwise.

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace ppfc::app {

using Polyline2 = Eigen::Matrix2Xd;  // xy columns, m
using Polygons = std::vector<Polyline2>;

// the shoelace area, positive counter-clockwise
double signed_area(const Polyline2& loop);
// the planar length; closed adds the last-to-first edge
double planar_length(const Polyline2& line, bool closed);

// the area where the winding number of the loops is positive, as outer
// loops and holes (Clipper's union, pftPositive)
Polygons union_positive(const Polygons& loops);
// the area where the winding number is not zero (pftNonZero)
Polygons union_nonzero(const Polygons& loops);
// planar offset by delta (positive grows), round joins within `tolerance`
Polygons offset_planar(const Polygons& area, double delta, double tolerance);
// the parts of the open lines inside the area (winding not zero), each in its
// line's own direction
std::vector<Polyline2> clip_lines(const std::vector<Polyline2>& lines, const Polygons& area);
// inside the area (winding not zero); points on the boundary count as inside
bool inside(const Polygons& area, const Eigen::Vector2d& p);
// the same test for many points of one area: its loops converted once
class AreaTest {
 public:
  explicit AreaTest(const Polygons& area);
  ~AreaTest();
  AreaTest(const AreaTest&) = delete;
  AreaTest& operator=(const AreaTest&) = delete;
  bool contains(const Eigen::Vector2d& p) const;

 private:
  struct Loops;
  std::unique_ptr<Loops> loops_;
};
// the area's total (outer loops minus holes), m^2
double polygons_area(const Polygons& area);
// the area inside both (winding not zero in each), as outer loops and holes
Polygons intersection(const Polygons& a, const Polygons& b);
// the planar area of the polygon (either orientation) inside the area
double intersection_area(const Polygons& area, const Polyline2& polygon);

// points inserted so that no edge is longer than max_edge
Polyline2 densified(const Polyline2& line, double max_edge, bool closed);
// points left out so that no edge is shorter than min_edge (a cluster of
// points closer than that becomes its first; an open line keeps its ends)
Polyline2 thinned(const Polyline2& line, double min_edge, bool closed);
// the point of the line at planar arc length s (clamped)
Eigen::Vector2d point_at_length(const Polyline2& line, double s);

}  // namespace ppfc::app
