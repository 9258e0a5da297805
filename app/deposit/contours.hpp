#pragma once

// The outline of a region of a grid, { values > level }, as closed polygons
// (marching squares): each crossing of a cell's edge placed by linear
// interpolation between its two nodes, a cell with two opposite corners in
// (a saddle) resolved by the mean of its four. Nodes on the grid's border
// and NaN nodes count as out, so every loop closes. Loops run with the
// region on their left: outer edges counter-clockwise, holes clockwise
// (the sign of loop_area). For a layer's region (deposit/layers.hpp:
// the depth over LayerPlan::region_level) this is the outline an infill
// fills.

#include <Eigen/Core>
#include <vector>

#include "deposit/height_grid.hpp"

namespace ppfc::app {

// each loop's points in the grid's local xy (m), the first not repeated at the end
std::vector<Eigen::Matrix2Xd> contour_loops(const GridGeometry& grid,
                                            const std::vector<double>& values, double level);

// the signed area of a loop (m^2): positive counter-clockwise
double loop_area(const Eigen::Matrix2Xd& loop);

}  // namespace ppfc::app
