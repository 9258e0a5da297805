#pragma once

// A regular grid of nodes over a plane of the skin's own frame, for fields
// of heights over the skin (the skin itself, the bead on it, a reference
// surface, a wound's depth).
//
// Coordinates: "rest" is the robot base frame's coordinates of the skin at
// its rest place (the frame of deposit.csv and of the truth metrics, which
// moves with the patient); "local" is the grid's frame in it, its x and y
// spanning the grid and its z up, out of the skin. A height is a local z.
// Node (i, j) lies at local xy origin + spacing (i, j), its value at index
// j nx + i; between nodes a field is bilinear in its cell's four corners.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

namespace ppfc::app {

// where a local xy falls: cell (i, j) (its corner nodes (i..i+1, j..j+1))
// and the coordinates (u, v) in [0, 1] inside it
struct GridCell {
  int i = 0, j = 0;
  double u = 0.0, v = 0.0;
};

struct GridGeometry {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // local -> rest
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();         // m: node (0, 0), local xy
  double spacing = 1e-4;                                    // m between neighbouring nodes
  int nx = 0, ny = 0;                                       // nodes along x and y (>= 2 each)

  std::size_t size() const { return static_cast<std::size_t>(nx) * ny; }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }
  Eigen::Vector2d node(int i, int j) const { return origin + spacing * Eigen::Vector2d(i, j); }
  // the area a node stands for, m^2 (its cell's share)
  double node_area() const { return spacing * spacing; }

  Eigen::Vector3d to_local(const Eigen::Vector3d& rest) const { return frame.inverse() * rest; }
  Eigen::Vector3d direction_to_local(const Eigen::Vector3d& rest) const {
    return frame.linear().transpose() * rest;
  }
  Eigen::Vector3d to_rest(const Eigen::Vector3d& local) const { return frame * local; }

  // the cell holding local xy; false outside the grid (the last row and
  // column of nodes belong to the cells before them)
  bool locate(const Eigen::Vector2d& xy, GridCell& cell) const;
};

// The grid of `spacing` whose nodes cover local xy [lo, hi] (the first node
// at lo, the last at or beyond hi). Throws ppfc::Error for a spacing that is
// not positive, a box that is empty or not finite, or more than max_nodes.
GridGeometry grid_over(const Eigen::Isometry3d& frame, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi, double spacing,
                       std::size_t max_nodes = 50'000'000);

// the bilinear value of node values at local xy; NaN outside the grid or
// where a corner is NaN
double interpolate(const GridGeometry& grid, const std::vector<double>& values,
                   const Eigen::Vector2d& xy);
// the same in a cell already located
double interpolate_cell(const GridGeometry& grid, const std::vector<double>& values,
                        const GridCell& cell);

// the slope of node values at node (i, j) along x (di = 1) or y (dj = 1):
// central differences, one-sided at the grid's edge or beside a NaN, 0
// with neither neighbour
double node_slope(const GridGeometry& grid, const std::vector<double>& values, int i, int j, int di,
                  int dj);

// f(local xy) at every node, in index order
std::vector<double> sample_nodes(const GridGeometry& grid,
                                 const std::function<double(const Eigen::Vector2d&)>& f);

// a set of nodes (1: in), one byte per node in index order
using NodeMask = std::vector<std::uint8_t>;

}  // namespace ppfc::app
