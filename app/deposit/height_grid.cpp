#include "deposit/height_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc::app {

bool GridGeometry::locate(const Eigen::Vector2d& xy, GridCell& cell) const {
  const double gx = (xy.x() - origin.x()) / spacing, gy = (xy.y() - origin.y()) / spacing;
  if (!(gx >= 0.0 && gy >= 0.0 && gx <= nx - 1 && gy <= ny - 1)) return false;
  cell.i = std::min(static_cast<int>(gx), nx - 2);
  cell.j = std::min(static_cast<int>(gy), ny - 2);
  cell.u = gx - cell.i;
  cell.v = gy - cell.j;
  return true;
}

GridGeometry grid_over(const Eigen::Isometry3d& frame, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi, double spacing, std::size_t max_nodes) {
  if (!std::isfinite(spacing) || spacing <= 0.0) {
    std::ostringstream s;
    s << "deposit grid: the spacing must be positive and finite, got " << spacing << " m";
    throw Error(s.str());
  }
  if (!lo.allFinite() || !hi.allFinite() || !(hi.x() > lo.x()) || !(hi.y() > lo.y())) {
    std::ostringstream s;
    s << "deposit grid: the box [" << lo.transpose() << "] to [" << hi.transpose()
      << "] m is empty or not finite";
    throw Error(s.str());
  }
  GridGeometry g;
  g.frame = frame;
  g.origin = lo;
  g.spacing = spacing;
  const Eigen::Vector2d cells = ((hi - lo) / spacing).array().ceil();
  if (cells.maxCoeff() * cells.minCoeff() > static_cast<double>(max_nodes)) {
    std::ostringstream s;
    s << "deposit grid: " << cells.x() + 1 << " x " << cells.y() + 1 << " nodes of " << spacing
      << " m is more than " << max_nodes;
    throw Error(s.str());
  }
  g.nx = static_cast<int>(cells.x()) + 1;
  g.ny = static_cast<int>(cells.y()) + 1;
  return g;
}

double interpolate_cell(const GridGeometry& grid, const std::vector<double>& values,
                        const GridCell& c) {
  const std::size_t k = grid.index(c.i, c.j);
  const double f00 = values[k], f10 = values[k + 1];
  const double f01 = values[k + grid.nx], f11 = values[k + grid.nx + 1];
  return (1.0 - c.v) * ((1.0 - c.u) * f00 + c.u * f10) + c.v * ((1.0 - c.u) * f01 + c.u * f11);
}

double interpolate(const GridGeometry& grid, const std::vector<double>& values,
                   const Eigen::Vector2d& xy) {
  GridCell c;
  if (!grid.locate(xy, c)) return std::numeric_limits<double>::quiet_NaN();
  return interpolate_cell(grid, values, c);
}

double node_slope(const GridGeometry& g, const std::vector<double>& f, int i, int j, int di,
                  int dj) {
  const auto at = [&](int step) {
    const int a = i + step * di, b = j + step * dj;
    if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) return std::numeric_limits<double>::quiet_NaN();
    return f[g.index(a, b)];
  };
  const double here = at(0), ahead = at(1), behind = at(-1);
  if (std::isfinite(ahead) && std::isfinite(behind)) return (ahead - behind) / (2.0 * g.spacing);
  if (std::isfinite(ahead)) return (ahead - here) / g.spacing;
  if (std::isfinite(behind)) return (here - behind) / g.spacing;
  return 0.0;
}

std::vector<double> sample_nodes(const GridGeometry& grid,
                                 const std::function<double(const Eigen::Vector2d&)>& f) {
  std::vector<double> out(grid.size());
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) out[grid.index(i, j)] = f(grid.node(i, j));
  }
  return out;
}

}  // namespace ppfc::app
