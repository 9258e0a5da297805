#include "toolpath/region_metrics.hpp"

#include <cmath>
#include <limits>

#include "metrics/polyline_distance.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

// the winding number of the loops around p (crossings of a ray to +x)
int winding(const Polygons& loops, const Eigen::Vector2d& p) {
  int w = 0;
  for (const Polyline2& l : loops) {
    for (Eigen::Index i = 0; i < l.cols(); ++i) {
      const Eigen::Vector2d a = l.col(i), b = l.col((i + 1) % l.cols());
      const double side = (b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y());
      if (a.y() <= p.y() && b.y() > p.y() && side > 0.0) ++w;
      if (a.y() > p.y() && b.y() <= p.y() && side < 0.0) --w;
    }
  }
  return w;
}

bool covered(const std::vector<PolylineDistance>& beads, const Eigen::Vector3d& p, double half) {
  for (const PolylineDistance& b : beads) {
    if (b.closest(p).distance <= half) return true;
  }
  return false;
}

}  // namespace

Coverage bead_coverage(const PrintRegion& region, const std::vector<Eigen::Matrix3Xd>& beads,
                       const SkinChart& skin, double bead_width, double h) {
  if (!(bead_width > 0.0) || !(h > 0.0))
    throw Error("coverage: bead width and spacing must be > 0");
  std::vector<PolylineDistance> lines;
  for (const Eigen::Matrix3Xd& b : beads) {
    if (b.cols() >= 2) lines.emplace_back(b);
  }
  // the grid over the region and the beads, a bead width around them, cell centres
  Eigen::Vector2d lo = region.loops[0].rowwise().minCoeff();
  Eigen::Vector2d hi = region.loops[0].rowwise().maxCoeff();
  for (const Eigen::Matrix3Xd& b : beads) {
    if (b.cols() == 0) continue;
    lo = lo.cwiseMin(b.topRows<2>().rowwise().minCoeff());
    hi = hi.cwiseMax(b.topRows<2>().rowwise().maxCoeff());
  }
  lo.array() -= bead_width;
  hi.array() += bead_width;
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h));
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h));
  Coverage c;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector2d xy = lo + h * Eigen::Vector2d(i + 0.5, j + 0.5);
      const std::optional<ChartPoint> p = skin.at(xy);
      if (!p || p->normal.z() <= 0.0) continue;
      const double area = h * h / p->normal.z();
      const bool in = winding(region.loops, xy) != 0;
      const bool bead = covered(lines, p->point, 0.5 * bead_width);
      if (in) c.region_area += area;
      if (in && bead) c.covered_area += area;
      if (!in && bead) c.overfill_area += area;
    }
  }
  if (c.region_area > 0.0) {
    c.coverage = c.covered_area / c.region_area;
    c.overfill_fraction = c.overfill_area / c.region_area;
  }
  return c;
}

LineSpacing line_spacing(const std::vector<std::vector<Eigen::Matrix3Xd>>& levels,
                         const SkinChart& skin, double target, double end_margin) {
  LineSpacing out;
  double sum = 0.0, sum_error2 = 0.0;
  for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
    std::vector<PolylineDistance> next;
    for (const Eigen::Matrix3Xd& l : levels[k + 1]) {
      if (l.cols() >= 2) next.emplace_back(l);
    }
    for (const Eigen::Matrix3Xd& line : levels[k]) {
      double s = 0.0;
      const double total = [&] {
        double t = 0.0;
        for (Eigen::Index i = 1; i < line.cols(); ++i) t += (line.col(i) - line.col(i - 1)).norm();
        return t;
      }();
      for (Eigen::Index i = 0; i < line.cols(); ++i) {
        if (i > 0) s += (line.col(i) - line.col(i - 1)).norm();
        if (s < end_margin || total - s < end_margin) continue;
        // the foot on the neighbouring line, not one of its ends
        PolylinePoint best{Eigen::Vector3d::Zero(), 0, 0.0};
        best.distance = std::numeric_limits<double>::infinity();
        const PolylineDistance* owner = nullptr;
        for (const PolylineDistance& n : next) {
          const PolylinePoint q = n.closest(line.col(i));
          if (q.distance < best.distance) {
            best = q;
            owner = &n;
          }
        }
        if (!owner) continue;
        const Eigen::Matrix3Xd& v = owner->vertices();
        const bool at_end = (best.point - v.col(0)).norm() < 1e-12 ||
                            (best.point - v.col(v.cols() - 1)).norm() < 1e-12;
        if (at_end) continue;
        const std::optional<ChartPoint> a = skin.at(line.col(i).head<2>());
        const std::optional<ChartPoint> b = skin.at(best.point.head<2>());
        if (!a || !b) continue;
        const double angle =
            std::atan2(a->normal.cross(b->normal).norm(), a->normal.dot(b->normal));
        const double arc =
            angle > 1e-9 ? best.distance * (0.5 * angle) / std::sin(0.5 * angle) : best.distance;
        sum += arc;
        sum_error2 += (arc - target) * (arc - target);
        ++out.samples;
      }
    }
  }
  if (out.samples > 0) {
    out.mean = sum / out.samples;
    out.rms_error = std::sqrt(sum_error2 / out.samples);
  }
  return out;
}

}  // namespace ppfc::app
