#include "toolpath/region_metrics.hpp"

#include <algorithm>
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

// the grid of samples: each cell centre's skin point and its area on the skin
struct SampleGrid {
  Eigen::Vector2d lo;
  double h = 0.0;
  int nx = 0, ny = 0;
  std::vector<Eigen::Vector3d> point;
  std::vector<double> area;  // 0: no skin, or facing away
};

SampleGrid sample_grid(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double h,
                       const SkinChart& skin) {
  SampleGrid g{lo,
               h,
               static_cast<int>(std::ceil((hi.x() - lo.x()) / h)),
               static_cast<int>(std::ceil((hi.y() - lo.y()) / h)),
               {},
               {}};
  g.point.resize(static_cast<std::size_t>(g.nx) * g.ny, Eigen::Vector3d::Zero());
  g.area.resize(g.point.size(), 0.0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::optional<ChartPoint> p = skin.at(lo + h * Eigen::Vector2d(i + 0.5, j + 0.5));
      if (!p || p->normal.z() <= 0.0) continue;
      g.point[j * g.nx + i] = p->point;
      g.area[j * g.nx + i] = h * h / p->normal.z();
    }
  }
  return g;
}

// marks the samples within half the width of segment k of the bead
void stamp(const BeadLine& b, Eigen::Index k, const SampleGrid& g, std::vector<char>& bead) {
  const Eigen::Vector3d a = b.points.col(k);
  const Eigen::Index k1 = std::min<Eigen::Index>(k + 1, b.points.cols() - 1);
  const Eigen::Vector3d ab = b.points.col(k1) - a;
  const double wa = b.widths[k], wb = b.widths[k1];
  const double reach = 0.5 * std::max(wa, wb);
  if (reach <= 0.0) return;
  const auto cell = [&](double v, double lo) {
    return static_cast<int>(std::floor((v - lo) / g.h));
  };
  const int i0 = std::max(0, cell(std::min(a.x(), a.x() + ab.x()) - reach, g.lo.x()));
  const int i1 = std::min(g.nx - 1, cell(std::max(a.x(), a.x() + ab.x()) + reach, g.lo.x()));
  const int j0 = std::max(0, cell(std::min(a.y(), a.y() + ab.y()) - reach, g.lo.y()));
  const int j1 = std::min(g.ny - 1, cell(std::max(a.y(), a.y() + ab.y()) + reach, g.lo.y()));
  const double len2 = ab.squaredNorm();
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const int c = j * g.nx + i;
      if (bead[c] || g.area[c] <= 0.0) continue;
      const Eigen::Vector3d& p = g.point[c];
      const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      if ((a + u * ab - p).norm() <= 0.5 * (wa + u * (wb - wa))) bead[c] = 1;
    }
  }
}

}  // namespace

Coverage bead_coverage(const PrintRegion& region, const std::vector<BeadLine>& beads,
                       const SkinChart& skin, double h) {
  if (!(h > 0.0)) throw Error("coverage: the sample spacing must be > 0");
  // the grid over the region and the beads, the widest bead around them
  Eigen::Vector2d lo = region.loops[0].rowwise().minCoeff();
  Eigen::Vector2d hi = region.loops[0].rowwise().maxCoeff();
  double widest = 0.0;
  for (const BeadLine& b : beads) {
    if (static_cast<Eigen::Index>(b.widths.size()) != b.points.cols())
      throw Error("coverage: a bead needs one width per point");
    if (b.points.cols() == 0) continue;
    lo = lo.cwiseMin(b.points.topRows<2>().rowwise().minCoeff());
    hi = hi.cwiseMax(b.points.topRows<2>().rowwise().maxCoeff());
    for (double w : b.widths) widest = std::max(widest, w);
  }
  lo.array() -= widest + h;
  hi.array() += widest + h;
  const SampleGrid g = sample_grid(lo, hi, h, skin);
  std::vector<char> bead(g.point.size(), 0);
  for (const BeadLine& b : beads) {
    for (Eigen::Index k = 0; k < b.points.cols(); ++k) stamp(b, k, g, bead);
  }
  Coverage c;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const int n = j * g.nx + i;
      if (g.area[n] <= 0.0) continue;
      const bool in = winding(region.loops, lo + h * Eigen::Vector2d(i + 0.5, j + 0.5)) != 0;
      if (in) c.region_area += g.area[n];
      if (in && bead[n]) c.covered_area += g.area[n];
      if (!in && bead[n]) c.overfill_area += g.area[n];
    }
  }
  if (c.region_area > 0.0) {
    c.coverage = c.covered_area / c.region_area;
    c.overfill_fraction = c.overfill_area / c.region_area;
  }
  return c;
}

Coverage bead_coverage(const PrintRegion& region, const std::vector<Eigen::Matrix3Xd>& beads,
                       const SkinChart& skin, double bead_width, double h) {
  if (!(bead_width > 0.0)) throw Error("coverage: the bead width must be > 0");
  std::vector<BeadLine> lines;
  for (const Eigen::Matrix3Xd& b : beads) {
    lines.push_back({b, std::vector<double>(static_cast<std::size_t>(b.cols()), bead_width)});
  }
  return bead_coverage(region, lines, skin, h);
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
