#include "metrics/polyline_distance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "metrics/point_cloud.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

using detail::Cloud;
using Tree = detail::CloudTree;

}  // namespace

struct PolylineDistance::Index {
  Cloud cloud;
  Tree tree;
  explicit Index(const Eigen::Matrix3Xd* points)
      : cloud{points}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp(ab.dot(p - a) / len2, 0.0, 1.0);
  return a + t * ab;
}

PolylineDistance::PolylineDistance(Eigen::Matrix3Xd vertices) : vertices_(std::move(vertices)) {
  if (vertices_.cols() < 2) throw Error("polyline distance: needs at least 2 vertices");
  for (Eigen::Index k = 0; k + 1 < vertices_.cols(); ++k) {
    max_segment_ = std::max(max_segment_, (vertices_.col(k + 1) - vertices_.col(k)).norm());
  }
  index_ = std::make_unique<Index>(&vertices_);
}

PolylineDistance::~PolylineDistance() = default;
PolylineDistance::PolylineDistance(PolylineDistance&& other) noexcept
    : vertices_(std::move(other.vertices_)),
      max_segment_(other.max_segment_),
      index_(std::make_unique<Index>(&vertices_)) {}
PolylineDistance& PolylineDistance::operator=(PolylineDistance&& other) noexcept {
  vertices_ = std::move(other.vertices_);
  max_segment_ = other.max_segment_;
  index_ = std::make_unique<Index>(&vertices_);
  return *this;
}

double PolylineDistance::nearest_vertex(const Eigen::Vector3d& p) const {
  unsigned nearest = 0;
  double nearest_d2 = 0.0;
  index_->tree.knnSearch(p.data(), 1, &nearest, &nearest_d2);
  return std::sqrt(nearest_d2);
}

PolylinePoint PolylineDistance::closest(const Eigen::Vector3d& p) const {
  // nearest vertex, then every vertex within r + s/2
  unsigned nearest = 0;
  double nearest_d2 = 0.0;
  index_->tree.knnSearch(p.data(), 1, &nearest, &nearest_d2);
  return closest_within(p, std::sqrt(nearest_d2) + 0.5 * max_segment_ + 1e-12);
}

// the closest point lies within bound: an endpoint of its segment within
// bound + s/2
PolylinePoint PolylineDistance::closest(const Eigen::Vector3d& p, double bound) const {
  return closest_within(p, bound + 0.5 * max_segment_ + 1e-12);
}

// the closest point on the segments at the vertices within radius of p
PolylinePoint PolylineDistance::closest_within(const Eigen::Vector3d& p, double radius) const {
  // kept per thread: its capacity stays, so a query does not allocate
  thread_local std::vector<std::pair<unsigned, double>> candidates;
  nanoflann::SearchParams params;
  params.sorted = false;
  index_->tree.radiusSearch(p.data(), radius * radius, candidates, params);

  PolylinePoint best;
  best.distance = INFINITY;
  const Eigen::Index last = vertices_.cols() - 1;
  auto try_segment = [&](Eigen::Index k) {
    if (k < 0 || k >= last) return;
    const Eigen::Vector3d c = closest_on_segment(vertices_.col(k), vertices_.col(k + 1), p);
    const double d = (c - p).norm();
    if (d < best.distance) best = {c, static_cast<int>(k), d};
  };
  for (const auto& [v, d2] : candidates) {
    try_segment(static_cast<Eigen::Index>(v) - 1);
    try_segment(static_cast<Eigen::Index>(v));
  }
  return best;
}

}  // namespace ppfc::app
