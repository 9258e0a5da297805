#include "run/truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfc::app {

namespace {

constexpr double kFarthest = 1.0;   // m: no gap is longer
constexpr double kLookBack = 0.05;  // m: the moved skin may lie above the path (world.cpp)

}  // namespace

double signed_gap(const SurfaceQuery& skin, const Eigen::Vector3d& tip,
                  const Eigen::Vector3d& axis) {
  const std::optional<SurfaceHit> hit = skin.ray(tip, axis, kFarthest);
  if (!hit) return std::nan("");
  // a hit whose outward normal faces along the axis leaves the skin: the tip is inside it
  if (hit->normal.dot(axis) <= 0) return hit->distance;
  const std::optional<SurfaceHit> back = skin.ray(tip, -axis, kFarthest);
  return back ? -back->distance : std::nan("");
}

NozzleTruth nozzle_truth(const SurfaceQuery& skin, const Eigen::Isometry3d& nozzle_pose,
                         const Eigen::Vector3d& skin_offset) {
  NozzleTruth t;
  t.tip = nozzle_pose.translation() - skin_offset;
  t.axis = nozzle_pose.linear().col(2);
  t.gap = signed_gap(skin, t.tip, t.axis);
  return t;
}

MovingAchievablePath::MovingAchievablePath(const Path& path, const Eigen::Matrix3Xd& at_rest,
                                           const SurfaceQuery& skin, double target_gap)
    : path_(path), at_rest_(at_rest), skin_(skin), target_gap_(target_gap) {}

// p_d,k carried along n_d,k onto the skin moved by offset, lifted by h_d;
// the path point where the moved skin is not under it
Eigen::Vector3d MovingAchievablePath::moved_point(int k, const Eigen::Vector3d& offset) const {
  const Eigen::Vector3d n = path_.normal(k);
  const std::optional<SurfaceHit> hit =
      skin_.ray(path_.point(k) - offset - kLookBack * n, n, 2 * kLookBack);
  if (!hit) return at_rest_.vertices().col(k);
  return hit->point + offset - target_gap_ * n;
}

double MovingAchievablePath::distance(const Eigen::Vector3d& p,
                                      const Eigen::Vector3d& offset) const {
  const PolylinePoint rest = at_rest_.closest(p);
  if (offset.isZero(0.0)) return rest.distance;
  const int last = static_cast<int>(at_rest_.vertices().cols()) - 1;
  const int first = std::max(0, rest.segment - kWindow);
  const int end = std::min(last, rest.segment + kWindow + 1);
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d a = moved_point(first, offset);
  for (int k = first; k < end; ++k) {
    const Eigen::Vector3d b = moved_point(k + 1, offset);
    best = std::min(best, (p - closest_on_segment(a, b, p)).norm());
    a = b;
  }
  return best;
}

Eigen::Vector3d MovingAchievablePath::to_rest(const Eigen::Vector3d& p,
                                              const Eigen::Vector3d& offset) const {
  if (offset.isZero(0.0)) return p;
  const PolylinePoint rest = at_rest_.closest(p);
  const int k = rest.segment;
  const Eigen::Vector3d a = at_rest_.vertices().col(k), b = at_rest_.vertices().col(k + 1);
  const double s =
      std::clamp((rest.point - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
  const Eigen::Vector3d move =
      (1 - s) * (moved_point(k, offset) - a) + s * (moved_point(k + 1, offset) - b);
  return p - move;
}

Eigen::Vector3d tracked_point(const MovingAchievablePath& path, const TraceRow& row) {
  return path.to_rest(row.p, row.skin_offset + row.belief);
}

}  // namespace ppfc::app
