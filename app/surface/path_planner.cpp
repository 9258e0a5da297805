#include "surface/path_planner.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "ppfc/error.hpp"
#include "surface/patterns.hpp"

namespace ppfc::app {
namespace {

constexpr double kMm = 1e-3;
constexpr long long kMaxPoints = 2'000'000;

// rays along the frame's -z from a plane above every vertex
class Projector {
 public:
  Projector(const SurfaceQuery& surface, const Eigen::Isometry3d& frame)
      : surface_(surface), frame_(frame), down_(-frame.linear().col(2)) {
    const Eigen::AlignedBox3d box = surface.bounds();
    double top = -std::numeric_limits<double>::infinity();
    double bottom = std::numeric_limits<double>::infinity();
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d local =
          frame.inverse() * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
      top = std::max(top, local.z());
      bottom = std::min(bottom, local.z());
    }
    const double margin = 0.01 + 0.01 * (top - bottom);
    start_height_ = top + margin;
    max_distance_ = top - bottom + 2.0 * margin;
  }

  std::optional<SurfaceHit> below(const Eigen::Vector2d& xy_mm) const {
    const Eigen::Vector3d origin =
        frame_ * Eigen::Vector3d(kMm * xy_mm.x(), kMm * xy_mm.y(), start_height_);
    return surface_.ray(origin, down_, max_distance_);
  }

 private:
  const SurfaceQuery& surface_;
  Eigen::Isometry3d frame_;
  Eigen::Vector3d down_;
  double start_height_ = 0.0;
  double max_distance_ = 0.0;
};

// the projected curve P(t); a miss is an error naming the point being placed
class ProjectedCurve {
 public:
  ProjectedCurve(const PlanarPattern& pattern, const Projector& projector)
      : pattern_(pattern), projector_(projector) {}

  SurfaceHit at(double t, int point_index) const {
    const Eigen::Vector2d xy = pattern_.at(t);
    const std::optional<SurfaceHit> hit = projector_.below(xy);
    if (!hit) {
      std::ostringstream s;
      s.precision(4);
      s << "path point " << point_index << " at (" << xy.x() << ", " << xy.y()
        << ") mm in the skin frame leaves the mesh (" << pattern_name(pattern_.pattern())
        << " pattern)";
      throw Error(s.str());
    }
    return *hit;
  }

 private:
  const PlanarPattern& pattern_;
  const Projector& projector_;
};

// the parameter in (lo, hi] at which the curve is exactly `spacing` from p,
// knowing it is closer at lo and not closer at hi
double bisect_spacing(const ProjectedCurve& curve, const Eigen::Vector3d& p, double spacing,
                      double lo, double hi, int point_index) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const double error = (curve.at(mid, point_index).point - p).norm() - spacing;
    if (std::abs(error) <= 1e-12 * spacing) return mid;
    (error < 0.0 ? lo : hi) = mid;
  }
  return hi;
}

double pattern_area_mm2(const PathPatternParams& path, const Eigen::Matrix3Xd& planar_mm,
                        double length_m) {
  if (path.pattern != Pattern::figure_eight) return length_m / kMm * path.line_spacing_mm;
  const Eigen::Vector3d extent = planar_mm.rowwise().maxCoeff() - planar_mm.rowwise().minCoeff();
  return extent.x() * extent.y();
}

}  // namespace

std::optional<SurfaceHit> surface_below(const SurfaceQuery& surface,
                                        const Eigen::Isometry3d& skin_frame,
                                        const Eigen::Vector2d& xy_mm) {
  return Projector(surface, skin_frame).below(xy_mm);
}

double max_angle_between_deg(const Eigen::Matrix3Xd& n) {
  // the pair with the smallest dot product, then its angle by atan2
  double min_dot = std::numeric_limits<double>::infinity();
  Eigen::Index best_i = 0, best_j = 0;
  for (Eigen::Index i = 0; i < n.cols(); ++i) {
    for (Eigen::Index j = i + 1; j < n.cols(); ++j) {
      const double d = n.col(i).dot(n.col(j));
      if (d < min_dot) {
        min_dot = d;
        best_i = i;
        best_j = j;
      }
    }
  }
  const Eigen::Vector3d a = n.col(best_i), b = n.col(best_j);
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

namespace {

// points of the projected curve one spacing (chord) apart, and their
// parameters: march along t in steps of at most 1/16 of the spacing in the
// plane (no more on the surface than that over the cosine of the slope),
// then bisect for the parameter exactly one spacing from the last point
void march(const PlanarPattern& pattern, const ProjectedCurve& curve, double point_spacing_mm,
           std::vector<SurfaceHit>& hits, std::vector<double>& params) {
  const double spacing = kMm * point_spacing_mm;
  const double dt = point_spacing_mm / 16.0 / pattern.max_speed();
  hits = {curve.at(0.0, 0)};
  params = {0.0};
  double t = 0.0;
  for (bool done = false; !done;) {
    const int k = static_cast<int>(hits.size());
    const Eigen::Vector3d p = hits.back().point;
    for (double lo = t;; lo = std::min(lo + dt, pattern.t_end())) {
      const double hi = std::min(lo + dt, pattern.t_end());
      if ((curve.at(hi, k).point - p).norm() >= spacing) {
        t = bisect_spacing(curve, p, spacing, lo, hi, k);
        hits.push_back(curve.at(t, k));
        params.push_back(t);
        break;
      }
      if (hi >= pattern.t_end()) {
        done = true;  // the remainder is shorter than one spacing
        break;
      }
    }
  }
}

// consecutive normals turn by little on a skin sampled this finely; a jump
// means the projection fell through the mesh (a hole or a fold under the path)
void check_normals_turn_smoothly(const std::vector<SurfaceHit>& hits) {
  constexpr double kMaxTurnDeg = 45.0;
  for (std::size_t k = 1; k < hits.size(); ++k) {
    const Eigen::Vector3d a = hits[k - 1].normal, b = hits[k].normal;
    const double turn = std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
    if (turn > kMaxTurnDeg) {
      std::ostringstream s;
      s.precision(4);
      s << "path point " << k << ": the skin normal turns by " << turn
        << " deg from the previous point (more than " << kMaxTurnDeg
        << "): the mesh has a hole, a fold or an overhang under the path";
      throw Error(s.str());
    }
  }
}

}  // namespace

PlannedPath plan_path(const PathPatternParams& path, const SurfaceQuery& perceived,
                      const Eigen::Isometry3d& frame) {
  if (!frame.matrix().allFinite()) throw Error("path: the perceived skin frame is not finite");
  const PlanarPattern pattern(path);
  const double estimate = pattern.planar_length() / path.point_spacing_mm;
  if (estimate > kMaxPoints) {
    std::ostringstream s;
    s << "path: point_spacing_mm " << path.point_spacing_mm << " gives about " << estimate
      << " points, more than " << kMaxPoints;
    throw Error(s.str());
  }
  const Projector projector(perceived, frame);
  const ProjectedCurve curve(pattern, projector);
  std::vector<SurfaceHit> hits;
  std::vector<double> params;
  march(pattern, curve, path.point_spacing_mm, hits, params);
  const int n = static_cast<int>(hits.size());
  if (n < 2) {
    std::ostringstream s;
    s << "path: the " << pattern_name(path.pattern) << " pattern gives " << n
      << " point(s), fewer than 2: point_spacing_mm " << path.point_spacing_mm
      << " is too large for area_mm2 " << path.area_mm2;
    throw Error(s.str());
  }
  check_normals_turn_smoothly(hits);

  PlannedPath out;
  out.points.resize(3, n);
  out.normals.resize(3, n);
  out.arc_length.resize(n);
  Eigen::Matrix3Xd planar(3, n);
  for (int k = 0; k < n; ++k) {
    out.points.col(k) = hits[k].point;
    out.normals.col(k) = -hits[k].normal;  // inward: the tool axis
    out.arc_length[k] =
        k == 0 ? 0.0 : out.arc_length[k - 1] + (out.points.col(k) - out.points.col(k - 1)).norm();
    planar.col(k) << pattern.at(params[k]), 0.0;
  }
  out.max_normal_variation_deg = max_angle_between_deg(out.normals);
  out.area_mm2 = pattern_area_mm2(path, planar, out.arc_length.back());
  return out;
}

}  // namespace ppfc::app
