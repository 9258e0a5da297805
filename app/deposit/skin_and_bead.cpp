#include "deposit/skin_and_bead.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

namespace {

constexpr double kFarthest = 1.0;  // m: no gap is longer
// m: how far beyond its radius the tip's clearance from the bead is looked
// for (a clearance of this much is reported as this much: the caller asks
// again after moving it)
constexpr double kClearanceSearch = 0.3e-3;

}  // namespace

double skin_and_bead_gap(const SurfaceQuery& skin, const DepositedSurface& bead, Top top,
                         const Eigen::Vector3d& tip, const Eigen::Vector3d& axis) {
  // inside the bead: back along the axis to where it comes out of the top
  if (bead.below_bead_top(tip, top)) {
    const std::optional<BeadHit> out = bead.bead_ray(tip, -axis, kFarthest, top);
    if (out) return -out->distance;
  }
  const std::optional<SurfaceHit> hit = skin.ray(tip, axis, kFarthest);
  if (!hit) return std::nan("");
  // a hit whose outward normal faces along the axis leaves the skin: the tip is inside it
  if (hit->normal.dot(axis) > 0) {
    const std::optional<SurfaceHit> back = skin.ray(tip, -axis, kFarthest);
    return back ? -back->distance : std::nan("");
  }
  const std::optional<BeadHit> on_bead = bead.bead_ray(tip, axis, hit->distance, top);
  return on_bead ? on_bead->distance : hit->distance;
}

std::optional<SurfaceCrossing> skin_and_bead_ray(const SurfaceQuery& skin,
                                                 const DepositedSurface& bead, Top top,
                                                 const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& dir, double max_distance) {
  const std::optional<SurfaceHit> hit = skin.ray(origin, dir, max_distance);
  const std::optional<BeadHit> on_bead =
      bead.bead_ray(origin, dir, hit ? hit->distance : max_distance, top);
  if (on_bead) return SurfaceCrossing{on_bead->distance, true};
  if (hit) return SurfaceCrossing{hit->distance, false};
  return std::nullopt;
}

NozzleContact nozzle_contact(const SurfaceQuery& skin, const DepositedSurface& bead, Top top,
                             const Eigen::Vector3d& tip, double radius) {
  const SurfaceHit c = skin.closest(tip);
  bool touching = c.distance < radius || behind(c, tip);
  double distance = c.distance;
  if (!touching && !bead.empty(top)) {
    if (bead.below_bead_top(tip, top)) {
      touching = true;
    } else {
      distance = std::min(
          distance, bead.bead_clearance(tip, std::min(distance, radius + kClearanceSearch), top));
      touching = distance < radius;
    }
  }
  return {touching, touching ? 0.0 : distance - radius};
}

}  // namespace ppfc::app
