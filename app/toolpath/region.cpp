#include "toolpath/region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

Polyline2 oriented(const Polyline2& loop, bool counter_clockwise) {
  if ((signed_area(loop) > 0.0) == counter_clockwise) return loop;
  return loop.rowwise().reverse();
}

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double distance_to_edges(const Eigen::Vector2d& p, const Polygons& loops) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polyline2& l : loops) {
    for (Eigen::Index i = 0; i < l.cols(); ++i) {
      best = std::min(best, point_segment_distance(p, l.col(i), l.col((i + 1) % l.cols())));
    }
  }
  return best;
}

}  // namespace

PrintRegion make_region(const Polygons& loops, const std::string& source) {
  if (loops.empty()) throw Error(source + ": no outer edge");
  Polygons parts;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (loops[i].cols() < 3) {
      std::ostringstream s;
      s << source << ": loop " << i << " has " << loops[i].cols() << " point(s), expected >= 3";
      throw Error(s.str());
    }
    // a loop that crosses itself has parts of either winding
    const double crossed = std::abs(polygons_area(union_nonzero({loops[i]})));
    // (the coordinates rounded to Clipper's nanometres move the area by about
    // a nanometre times the perimeter)
    const double rounding = 4e-9 * planar_length(loops[i], true);
    if (std::abs(crossed - std::abs(signed_area(loops[i]))) > rounding) {
      std::ostringstream s;
      s << source << ": loop " << i << " crosses itself";
      throw Error(s.str());
    }
    parts.push_back(oriented(loops[i], i == 0));
  }
  const Polygons area = union_positive(parts);
  PrintRegion region;
  for (const Polyline2& l : area) {
    if (signed_area(l) > 0.0) region.loops.insert(region.loops.begin(), l);
  }
  if (region.loops.empty()) throw Error(source + ": the region has no area");
  if (region.loops.size() > 1) {
    std::ostringstream s;
    s << source << ": the holes cut the region into " << region.loops.size()
      << " parts, expected one";
    throw Error(s.str());
  }
  for (const Polyline2& l : area) {
    if (signed_area(l) < 0.0) region.loops.push_back(l);
  }
  return region;
}

std::vector<Eigen::Matrix3Xd> region_edge_on_skin(const PrintRegion& region, const SkinChart& chart,
                                                  double spacing) {
  std::vector<Eigen::Matrix3Xd> out;
  for (std::size_t l = 0; l < region.loops.size(); ++l) {
    const Polyline2 dense = densified(region.loops[l], spacing, true);
    Eigen::Matrix3Xd points(3, dense.cols());
    for (Eigen::Index i = 0; i < dense.cols(); ++i) {
      const std::optional<ChartPoint> p = chart.at(dense.col(i));
      if (!p) {
        std::ostringstream s;
        s.precision(5);
        s << "region: loop " << l << " at (" << 1e3 * dense(0, i) << ", " << 1e3 * dense(1, i)
          << ") mm in the skin frame lies off the skin";
        throw Error(s.str());
      }
      points.col(i) = p->point;
    }
    out.push_back(points);
  }
  return out;
}

RegionMeasure measure_region(const PrintRegion& region, const SkinChart& chart, double spacing) {
  RegionMeasure m;
  m.planar_area = polygons_area(region.loops);
  for (const Eigen::Matrix3Xd& loop : region_edge_on_skin(region, chart, spacing)) {
    for (Eigen::Index i = 0; i < loop.cols(); ++i) {
      m.perimeter += (loop.col((i + 1) % loop.cols()) - loop.col(i)).norm();
    }
  }
  // the triangles over the region's box, facing up and seen from above
  const Eigen::Vector2d lo = region.loops[0].rowwise().minCoeff();
  const Eigen::Vector2d hi = region.loops[0].rowwise().maxCoeff();
  const TriangleMesh& mesh = chart.surface().mesh();
  const Eigen::Isometry3d to_skin = chart.frame().inverse();
  for (int f = 0; f < mesh.face_count(); ++f) {
    Eigen::Matrix3d corners;
    for (int j = 0; j < 3; ++j) corners.col(j) = to_skin * mesh.vertices.col(mesh.faces(j, f));
    const Eigen::Vector2d tlo = corners.topRows<2>().rowwise().minCoeff();
    const Eigen::Vector2d thi = corners.topRows<2>().rowwise().maxCoeff();
    if ((tlo.array() > hi.array()).any() || (thi.array() < lo.array()).any()) continue;
    const Eigen::Vector3d cross =
        (corners.col(1) - corners.col(0)).cross(corners.col(2) - corners.col(0));
    if (cross.z() <= 0.0) continue;
    const Eigen::Vector2d centroid = corners.topRows<2>().rowwise().mean();
    const std::optional<ChartPoint> seen = chart.at(centroid);
    if (!seen || seen->face != f) continue;
    const double inside_xy = intersection_area(region.loops, corners.topRows<2>());
    if (inside_xy > 0.0) m.area += inside_xy * cross.norm() / cross.z();
  }
  return m;
}

double edge_rms_distance(const PrintRegion& a, const PrintRegion& b, double spacing) {
  double sum = 0.0;
  long count = 0;
  for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    for (const Polyline2& loop : from->loops) {
      const Polyline2 dense = densified(loop, spacing, true);
      for (Eigen::Index i = 0; i < dense.cols(); ++i) {
        const double d = distance_to_edges(dense.col(i), to->loops);
        sum += d * d;
        ++count;
      }
    }
  }
  return count > 0 ? std::sqrt(sum / count) : 0.0;
}

}  // namespace ppfc::app
