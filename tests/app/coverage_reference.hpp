#pragma once

// An independent reference for region_metrics.hpp's coverage: the skin
// chart rasterised on a fine grid of its plane, each cell's area on the skin
// from the two triangles of its corners' skin points (not the normal's tilt),
// the region tested by even-odd ray crossings (not a winding number), and
// the bead stamped segment by segment (each segment marks the cells whose
// skin point lies within half a bead width of it in space), with no search
// structure shared with the metric's.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "toolpath/polygons.hpp"
#include "toolpath/skin_chart.hpp"

namespace ppfc::test {

struct RasterCoverage {
  double region_area = 0.0, covered = 0.0, outside = 0.0;  // m^2
  double coverage() const { return covered / region_area; }
  double overfill() const { return outside / region_area; }
};

inline bool inside_even_odd(const std::vector<Eigen::Matrix2Xd>& loops, double x, double y) {
  bool in = false;
  for (const Eigen::Matrix2Xd& l : loops) {
    for (Eigen::Index i = 0, j = l.cols() - 1; i < l.cols(); j = i++) {
      const double xi = l(0, i), yi = l(1, i), xj = l(0, j), yj = l(1, j);
      if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
    }
  }
  return in;
}

inline RasterCoverage raster_coverage(const std::vector<Eigen::Matrix2Xd>& loops,
                                      const std::vector<Eigen::Matrix3Xd>& beads,
                                      const app::SkinChart& chart, double width, double h) {
  Eigen::Vector2d lo = loops[0].rowwise().minCoeff(), hi = loops[0].rowwise().maxCoeff();
  lo.array() -= 2.0 * width;
  hi.array() += 2.0 * width;
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h));
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h));
  // the skin under every cell corner and cell centre
  const auto skin = [&](double x, double y) {
    const std::optional<app::ChartPoint> p = chart.at(Eigen::Vector2d(x, y));
    return p ? p->point : Eigen::Vector3d(x, y, std::nan(""));
  };
  std::vector<Eigen::Vector3d> corner((nx + 1) * (ny + 1)), centre(nx * ny);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) corner[j * (nx + 1) + i] = skin(lo.x() + i * h, lo.y() + j * h);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      centre[j * nx + i] = skin(lo.x() + (i + 0.5) * h, lo.y() + (j + 0.5) * h);
  // the bead, segment by segment
  std::vector<char> bead(nx * ny, 0);
  const double r = 0.5 * width;
  for (const Eigen::Matrix3Xd& b : beads) {
    for (Eigen::Index k = 0; k + 1 < b.cols(); ++k) {
      const Eigen::Vector3d a = b.col(k), ab = b.col(k + 1) - a;
      const int i0 =
          std::max(0, static_cast<int>((std::min(a.x(), a.x() + ab.x()) - r - lo.x()) / h) - 1);
      const int i1 = std::min(
          nx - 1, static_cast<int>((std::max(a.x(), a.x() + ab.x()) + r - lo.x()) / h) + 1);
      const int j0 =
          std::max(0, static_cast<int>((std::min(a.y(), a.y() + ab.y()) - r - lo.y()) / h) - 1);
      const int j1 = std::min(
          ny - 1, static_cast<int>((std::max(a.y(), a.y() + ab.y()) + r - lo.y()) / h) + 1);
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          const Eigen::Vector3d& p = centre[j * nx + i];
          const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
          if ((a + u * ab - p).norm() <= r) bead[j * nx + i] = 1;
        }
      }
    }
  }
  RasterCoverage out;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector3d& c00 = corner[j * (nx + 1) + i];
      const Eigen::Vector3d& c10 = corner[j * (nx + 1) + i + 1];
      const Eigen::Vector3d& c01 = corner[(j + 1) * (nx + 1) + i];
      const Eigen::Vector3d& c11 = corner[(j + 1) * (nx + 1) + i + 1];
      const double area =
          0.5 * ((c10 - c00).cross(c11 - c00).norm() + (c11 - c00).cross(c01 - c00).norm());
      if (!std::isfinite(area)) continue;
      const bool in = inside_even_odd(loops, lo.x() + (i + 0.5) * h, lo.y() + (j + 0.5) * h);
      if (in) out.region_area += area;
      if (in && bead[j * nx + i]) out.covered += area;
      if (!in && bead[j * nx + i]) out.outside += area;
    }
  }
  return out;
}

}  // namespace ppfc::test
