#pragma once

// The closed contours f = 0 of a field sampled on a regular grid (marching
// squares), each crossing placed by linear interpolation along its grid
// edge. Nodes with f > 0 are inside; the loops run with the inside on their
// left, so outer edges are counter-clockwise and holes clockwise. A cell
// whose diagonal corners are inside joins them when the mean of its four
// corners is positive.

#include <Eigen/Core>

#include "toolpath/polygons.hpp"

namespace ppfc::app {

struct Grid2 {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // node (0, 0), m
  double spacing = 1e-3;                             // m
  int nx = 0, ny = 0;

  Eigen::Vector2d node(int i, int j) const { return origin + spacing * Eigen::Vector2d(i, j); }
  int index(int i, int j) const { return j * nx + i; }
};

// f holds grid.nx * grid.ny values, node (i, j) at index(i, j); the nodes of
// the grid's border must not be inside (the loops would not close)
Polygons grid_contours(const Grid2& grid, const Eigen::VectorXd& f);

}  // namespace ppfc::app
