#pragma once

#include <Eigen/Core>
#include <memory>

namespace ppfc::app {

struct PolylinePoint {
  Eigen::Vector3d point;  // closest point on the polyline
  int segment = 0;        // from vertex segment to segment + 1
  double distance = 0.0;
};

// Exact closest points on a polyline's segments (not its vertices, which
// would add up to half the point spacing). A kd-tree over the vertices finds
// the nearest vertex at distance r; the closest segment has an endpoint within
// r + s/2 (s the longest segment), so a radius search bounds the candidates.
class PolylineDistance {
 public:
  explicit PolylineDistance(Eigen::Matrix3Xd vertices);
  ~PolylineDistance();
  PolylineDistance(PolylineDistance&&) noexcept;
  PolylineDistance& operator=(PolylineDistance&&) noexcept;

  PolylinePoint closest(const Eigen::Vector3d& p) const;
  // the same where the closest point is known to lie within bound of p (the
  // distance to some point of the polyline): one radius search, no nearest
  // vertex first; among segments exactly as near, another may be returned
  PolylinePoint closest(const Eigen::Vector3d& p, double bound) const;
  // distance from p to the nearest vertex
  double nearest_vertex(const Eigen::Vector3d& p) const;
  const Eigen::Matrix3Xd& vertices() const { return vertices_; }

 private:
  struct Index;
  PolylinePoint closest_within(const Eigen::Vector3d& p, double radius) const;
  Eigen::Matrix3Xd vertices_;
  double max_segment_ = 0.0;
  std::unique_ptr<Index> index_;
};

// closest point of segment [a, b] to p
Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& p);

}  // namespace ppfc::app
