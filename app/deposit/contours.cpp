#include "deposit/contours.hpp"

#include <array>
#include <cmath>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// A cell's corners counter-clockwise from (i, j): 0 (i, j), 1 (i+1, j),
// 2 (i+1, j+1), 3 (i, j+1); its edges: 0 bottom (corners 0-1), 1 right
// (1-2), 2 top (3-2), 3 left (0-3). An edge's id over the grid: 2 k for the
// edge from node k along x, 2 k + 1 for the one along y.
struct Cell {
  const GridGeometry& g;
  const std::vector<double>& f;
  double level;

  // the node's value, a border node's or NaN's taken as far below any level
  double value(int i, int j) const {
    if (i <= 0 || j <= 0 || i >= g.nx - 1 || j >= g.ny - 1) return -INFINITY;
    const double v = f[g.index(i, j)];
    return std::isfinite(v) ? v : -INFINITY;
  }
  bool in(int i, int j) const { return value(i, j) > level; }
  // the value that decides a saddle: the cell's mean (NaN: out)
  bool centre_in(int i, int j) const {
    const double m = 0.25 * (f[g.index(i, j)] + f[g.index(i + 1, j)] + f[g.index(i, j + 1)] +
                             f[g.index(i + 1, j + 1)]);
    return std::isfinite(m) && m > level;
  }
  long edge_id(int i, int j, int edge) const {
    switch (edge) {
      case 0:
        return 2 * static_cast<long>(g.index(i, j));
      case 1:
        return 2 * static_cast<long>(g.index(i + 1, j)) + 1;
      case 2:
        return 2 * static_cast<long>(g.index(i, j + 1));
      default:
        return 2 * static_cast<long>(g.index(i, j)) + 1;
    }
  }
  // where the level crosses edge id e (a border or NaN node taken as far below the level)
  Eigen::Vector2d crossing(long e) const {
    const std::size_t k = static_cast<std::size_t>(e / 2);
    const int i = static_cast<int>(k % g.nx), j = static_cast<int>(k / g.nx);
    const int i1 = e % 2 == 0 ? i + 1 : i, j1 = e % 2 == 0 ? j : j + 1;
    const double a = value(i, j), b = value(i1, j1);
    double s = 0.5;
    if (std::isfinite(a) && std::isfinite(b)) {
      s = (level - a) / (b - a);
    } else if (std::isfinite(a)) {
      s = 1.0;
    } else if (std::isfinite(b)) {
      s = 0.0;
    }
    return (1.0 - s) * g.node(i, j) + s * g.node(i1, j1);
  }
};

constexpr std::array<std::array<int, 2>, 4> kEdgeCorners = {{{0, 1}, {1, 2}, {3, 2}, {0, 3}}};
constexpr std::array<std::array<int, 2>, 4> kCornerEdges = {{{0, 3}, {0, 1}, {1, 2}, {2, 3}}};

// The outline's segments in cell (i, j), each from the edge it enters by to
// the one it leaves by with the region on its left: next[from] = to. A
// segment cuts off one corner (joins its two edges) or splits the cell (two
// opposite edges); a saddle's centre decides which corners are cut off.
void cell_segments(const Cell& cell, int i, int j, std::vector<long>& next) {
  const std::array<bool, 4> in = {cell.in(i, j), cell.in(i + 1, j), cell.in(i + 1, j + 1),
                                  cell.in(i, j + 1)};
  const int count = in[0] + in[1] + in[2] + in[3];
  if (count == 0 || count == 4) return;
  std::array<std::array<int, 2>, 2> segments;
  int n = 0;
  if (count == 2 && in[0] == in[2]) {
    const bool cut_in = !cell.centre_in(i, j);  // the centre out: the in corners are cut off
    for (int c = 0; c < 4; ++c) {
      if (in[c] == cut_in) segments[n++] = kCornerEdges[c];
    }
  } else {
    std::array<int, 2> crossed{};
    int m = 0;
    for (int e = 0; e < 4; ++e) {
      if (in[kEdgeCorners[e][0]] != in[kEdgeCorners[e][1]]) crossed[m++] = e;
    }
    segments[n++] = crossed;
  }
  const auto corner_node = [&](int c) { return cell.g.node(i + (c == 1 || c == 2), j + (c >= 2)); };
  for (int s = 0; s < n; ++s) {
    long a = cell.edge_id(i, j, segments[s][0]), b = cell.edge_id(i, j, segments[s][1]);
    // orient it by the corner of edge a farther from its crossing (off the
    // segment's line, on the side its state says)
    const Eigen::Vector2d p = cell.crossing(a), q = cell.crossing(b);
    const std::array<int, 2>& ends = kEdgeCorners[segments[s][0]];
    const bool first =
        (corner_node(ends[0]) - p).squaredNorm() >= (corner_node(ends[1]) - p).squaredNorm();
    const int corner = first ? ends[0] : ends[1];
    const Eigen::Vector2d pq = q - p, px = corner_node(corner) - p;
    const bool left = pq.x() * px.y() - pq.y() * px.x() > 0.0;
    if (left != in[corner]) std::swap(a, b);
    next[a] = b;
  }
}

}  // namespace

std::vector<Eigen::Matrix2Xd> contour_loops(const GridGeometry& grid,
                                            const std::vector<double>& values, double level) {
  if (values.size() != grid.size()) {
    throw Error("contour_loops: " + std::to_string(values.size()) + " values for a grid of " +
                std::to_string(grid.size()) + " nodes");
  }
  const Cell cell{grid, values, level};
  // next[e]: the edge the outline goes to from edge e (-1: none)
  std::vector<long> next(2 * grid.size(), -1);
  for (int j = 0; j + 1 < grid.ny; ++j) {
    for (int i = 0; i + 1 < grid.nx; ++i) cell_segments(cell, i, j, next);
  }
  // each loop followed from its first edge until it closes
  std::vector<Eigen::Matrix2Xd> loops;
  std::vector<Eigen::Vector2d> points;
  for (long start = 0; start < static_cast<long>(next.size()); ++start) {
    if (next[start] < 0) continue;
    points.clear();
    for (long e = start; next[e] >= 0;) {
      points.push_back(cell.crossing(e));
      const long to = next[e];
      next[e] = -1;
      e = to;
    }
    Eigen::Matrix2Xd loop(2, points.size());
    for (std::size_t k = 0; k < points.size(); ++k) loop.col(k) = points[k];
    loops.push_back(std::move(loop));
  }
  return loops;
}

double loop_area(const Eigen::Matrix2Xd& loop) {
  double twice = 0.0;
  const Eigen::Index n = loop.cols();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector2d a = loop.col(k), b = loop.col((k + 1) % n);
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

}  // namespace ppfc::app
