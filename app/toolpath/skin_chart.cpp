#include "toolpath/skin_chart.hpp"

#include <limits>

#include "ppfc/error.hpp"

namespace ppfc::app {

SkinChart::SkinChart(const SurfaceQuery& surface, const Eigen::Isometry3d& skin_frame)
    : surface_(surface), frame_(skin_frame), to_skin_(skin_frame.linear().transpose()) {
  if (!skin_frame.matrix().allFinite()) throw Error("toolpath: the skin frame is not finite");
  // rays start above every vertex, as the path planner's do
  const Eigen::AlignedBox3d box = surface.bounds();
  double top = -std::numeric_limits<double>::infinity();
  double bottom = std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d local =
        frame_.inverse() * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
    top = std::max(top, local.z());
    bottom = std::min(bottom, local.z());
  }
  const double margin = 0.01 + 0.01 * (top - bottom);
  start_height_ = top + margin;
  max_distance_ = top - bottom + 2.0 * margin;
}

std::optional<ChartPoint> SkinChart::at(const Eigen::Vector2d& xy) const {
  const Eigen::Vector3d origin = frame_ * Eigen::Vector3d(xy.x(), xy.y(), start_height_);
  const std::optional<SurfaceHit> hit =
      surface_.ray(origin, -frame_.linear().col(2), max_distance_);
  if (!hit) return std::nullopt;
  ChartPoint out;
  out.point = frame_.inverse() * hit->point;
  out.normal = to_skin_ * hit->normal;
  out.face = hit->face;
  return out;
}

}  // namespace ppfc::app
