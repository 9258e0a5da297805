#pragma once

// The print region: where on the skin the bead should go, as its edge in the
// skin frame's x-y plane (m). Loop 0 is the outer edge, counter-clockwise
// seen from +z; the others are holes, clockwise. The skin over the region is
// what a SkinChart sees there (the first surface from above).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "toolpath/polygons.hpp"
#include "toolpath/skin_chart.hpp"

namespace ppfc::app {

struct PrintRegion {
  Polygons loops;  // [0] the outer edge, then the holes

  bool contains(const Eigen::Vector2d& xy) const { return inside(loops, xy); }
};

// The region of loops[0] less the other loops (either orientation, any
// order). Throws ppfc::Error naming `source` when nothing is left, when the
// holes cut it into more than one part, or on a loop of fewer than 3 points.
PrintRegion make_region(const Polygons& loops, const std::string& source);

struct RegionMeasure {
  double area = 0.0;         // on the skin, m^2
  double perimeter = 0.0;    // of every loop, along the skin, m
  double planar_area = 0.0;  // in the skin frame's plane, m^2
};

// The area of the skin over the region, exact for the mesh: each triangle
// facing up and seen from above is clipped to the region in the plane, and
// its clipped planar area divided by the cosine of its tilt. The perimeter:
// the loops sampled every `spacing` (m) and put on the skin. Throws
// ppfc::Error when an edge point lies off the skin.
RegionMeasure measure_region(const PrintRegion& region, const SkinChart& chart, double spacing);

// Each loop's points on the skin (skin frame, m), no edge longer than
// spacing in the plane; throws ppfc::Error naming the loop and point off the skin.
std::vector<Eigen::Matrix3Xd> region_edge_on_skin(const PrintRegion& region, const SkinChart& chart,
                                                  double spacing);

// The rms distance in the plane between two regions' edges, both ways: each
// edge sampled every `spacing` (m), each sample's distance to the nearest
// segment of the other region's edge, over the samples of both.
double edge_rms_distance(const PrintRegion& a, const PrintRegion& b, double spacing);

}  // namespace ppfc::app
