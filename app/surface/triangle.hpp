#pragma once

// Exact point and ray queries on one triangle (a, b, c). Barycentric
// coordinates (u, v) weight b and c: p = a + u (b - a) + v (c - a).

#include <Eigen/Core>

namespace ppfc::app {

struct TrianglePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double u = 0.0;
  double v = 0.0;
};

// the point of the triangle closest to p (by the Voronoi regions of its
// vertices, edges and face)
TrianglePoint closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// Moller-Trumbore: the ray o + t d hits the triangle (either side, edges
// included) at t in [0, t_max]; false when it misses or runs parallel
bool ray_triangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                  const Eigen::Vector3d& b, const Eigen::Vector3d& c, double t_max, double& t,
                  double& u, double& v);

}  // namespace ppfc::app
