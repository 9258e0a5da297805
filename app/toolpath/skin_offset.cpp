#include "toolpath/skin_offset.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "metrics/polyline_distance.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

// the unit part of v in the tangent plane of normal n
Eigen::Vector3d tangential(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  const Eigen::Vector3d t = v - v.dot(n) * n;
  const double norm = t.norm();
  return norm > 0.0 ? Eigen::Vector3d(t / norm) : t;
}

// the skin point one chord of length h from p along d (the chord's plane
// step scaled until the chord is h long)
std::optional<ChartPoint> chord_step(const ChartPoint& p, const Eigen::Vector3d& d, double h,
                                     const SkinChart& chart) {
  const Eigen::Vector2d step = h * d.head<2>();
  if (step.norm() <= 0.0) return std::nullopt;  // d along the frame's z: not a skin direction
  double scale = 1.0;
  std::optional<ChartPoint> q;
  for (int i = 0; i < 3; ++i) {
    q = chart.at(p.point.head<2>() + scale * step);
    if (!q) return std::nullopt;
    const double chord = (q->point - p.point).norm();
    if (chord <= 0.0) return std::nullopt;
    scale *= h / chord;
  }
  return q;
}

struct CurvePoint {
  ChartPoint at;
  Eigen::Vector3d tangent_in, tangent_out;  // unit, skin frame
};

// the curve's points on the skin with their incoming and outgoing tangents
std::vector<CurvePoint> on_skin(const Polyline2& line, bool closed, const SkinChart& chart,
                                int loop) {
  std::vector<CurvePoint> out;
  const Eigen::Index n = line.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::optional<ChartPoint> p = chart.at(line.col(i));
    if (!p) {
      if (!closed) continue;
      std::ostringstream s;
      s.precision(5);
      s << "offset along the skin: loop " << loop << " at (" << 1e3 * line(0, i) << ", "
        << 1e3 * line(1, i) << ") mm lies off the skin";
      throw Error(s.str());
    }
    out.push_back({*p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  }
  const std::size_t m = out.size();
  for (std::size_t i = 0; i < m; ++i) {
    const bool first = i == 0 && !closed, last = i + 1 == m && !closed;
    const CurvePoint& prev = out[first ? i : (i + m - 1) % m];
    const CurvePoint& next = out[last ? i : (i + 1) % m];
    const Eigen::Vector3d in = out[i].at.point - prev.at.point;
    const Eigen::Vector3d fwd = next.at.point - out[i].at.point;
    out[i].tangent_in = tangential(first ? fwd : in, out[i].at.normal);
    out[i].tangent_out = tangential(last ? in : fwd, out[i].at.normal);
  }
  return out;
}

}  // namespace

std::optional<ChartPoint> walk_along_skin(const ChartPoint& p, const Eigen::Vector3d& d,
                                          double length, const SkinChart& chart, double step) {
  ChartPoint at = p;
  Eigen::Vector3d dir = tangential(d, p.normal);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / step)));
  for (int k = 0; k < steps; ++k) {
    const std::optional<ChartPoint> q = chord_step(at, dir, length / steps, chart);
    if (!q) return std::nullopt;
    // the direction carried into the next tangent plane
    dir = tangential(dir, q->normal);
    at = *q;
  }
  return at;
}

namespace {

// A loop of the union that is a true part of the offset: each of its points
// inside the area and (in space, on the skin) at least kTrueOffset of the
// distance from the area's edge. A loop that shrank past its own width turns
// inside out, and the winding number can leave slivers of it that are not.
constexpr double kTrueOffset = 0.9;

bool true_offset(const Polyline2& loop, const Polygons& area,
                 const std::vector<PolylineDistance>& edges, double distance,
                 const SkinChart& chart) {
  const AreaTest within(area);
  for (Eigen::Index i = 0; i < loop.cols(); ++i) {
    if (!within.contains(loop.col(i))) return false;
    const std::optional<ChartPoint> p = chart.at(loop.col(i));
    if (!p) return false;
    for (const PolylineDistance& e : edges) {
      if (e.closest(p->point).distance < kTrueOffset * distance) return false;
    }
  }
  return true;
}

}  // namespace

Polygons shrink_along_skin(const Polygons& loops, double distance, const SkinChart& chart,
                           const SkinOffsetSettings& settings) {
  Polygons raw;
  std::vector<PolylineDistance> edges;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const std::vector<CurvePoint> curve = on_skin(
        densified(loops[l], settings.sample_spacing, true), true, chart, static_cast<int>(l));
    Eigen::Matrix3Xd edge(3, static_cast<Eigen::Index>(curve.size()) + 1);
    for (std::size_t i = 0; i < curve.size(); ++i)
      edge.col(static_cast<Eigen::Index>(i)) = curve[i].at.point;
    edge.col(edge.cols() - 1) = curve.front().at.point;
    edges.emplace_back(edge);
    std::vector<Eigen::Vector2d> moved;
    for (const CurvePoint& c : curve) {
      const Eigen::Vector3d& n = c.at.normal;
      const Eigen::Vector3d left_in = n.cross(c.tangent_in).normalized();
      const Eigen::Vector3d left_out = n.cross(c.tangent_out).normalized();
      // a fan from the incoming edge's left to the outgoing edge's
      const double turn = std::atan2(left_in.cross(left_out).dot(n), left_in.dot(left_out));
      const int fans = static_cast<int>(std::ceil(std::abs(turn) / settings.fan_step));
      for (int k = 0; k <= fans; ++k) {
        // a smooth point (no fan): the two edges' mean direction
        const double a = fans == 0 ? 0.5 * turn : turn * k / fans;
        const Eigen::Vector3d d = Eigen::AngleAxisd(a, n) * left_in;
        const std::optional<ChartPoint> q =
            walk_along_skin(c.at, d, distance, chart, settings.step);
        if (!q) {
          std::ostringstream s;
          s.precision(5);
          s << "offset along the skin: the geodesic from (" << 1e3 * c.at.point.x() << ", "
            << 1e3 * c.at.point.y() << ") mm leaves the skin";
          throw Error(s.str());
        }
        moved.push_back(q->point.head<2>());
        if (fans == 0) break;
      }
    }
    Polyline2 p(2, static_cast<Eigen::Index>(moved.size()));
    for (std::size_t i = 0; i < moved.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = moved[i];
    raw.push_back(p);
  }
  // the winding number keeps the true offset
  Polygons out;
  const double min_area = settings.sample_spacing * settings.sample_spacing;
  // spikes of no width (where the raw offset doubles back on itself) opened away
  const double spike = 0.01 * settings.sample_spacing;
  const Polygons merged =
      offset_planar(offset_planar(union_positive(raw), -spike, spike), spike, spike);
  for (const Polyline2& loop : merged) {
    if (std::abs(signed_area(loop)) > min_area && true_offset(loop, loops, edges, distance, chart))
      out.push_back(loop);
  }
  return out;
}

Polyline2 line_along_skin(const Polyline2& line, double distance, const SkinChart& chart,
                          const SkinOffsetSettings& settings) {
  const std::vector<CurvePoint> curve =
      on_skin(densified(line, settings.sample_spacing, false), false, chart, 0);
  std::vector<Eigen::Vector2d> moved;
  for (const CurvePoint& c : curve) {
    const Eigen::Vector3d t = (c.tangent_in + c.tangent_out).normalized();
    const std::optional<ChartPoint> q =
        walk_along_skin(c.at, c.at.normal.cross(t), distance, chart, settings.step);
    if (q) moved.push_back(q->point.head<2>());
  }
  Polyline2 p(2, static_cast<Eigen::Index>(moved.size()));
  for (std::size_t i = 0; i < moved.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = moved[i];
  return p;
}

}  // namespace ppfc::app
