#include "surface/triangle.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace ppfc::app {

TrianglePoint closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  // vertex region a
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, 0.0, 0.0};
  // vertex region b
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, 1.0, 0.0};
  // edge region ab
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double s = d1 / (d1 - d3);
    return {a + s * ab, s, 0.0};
  }
  // vertex region c
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, 0.0, 1.0};
  // edge region ac
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double s = d2 / (d2 - d6);
    return {a + s * ac, 0.0, s};
  }
  // edge region bc
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + s * (c - b), 1.0 - s, s};
  }
  // the face: barycentric coordinates from the signed areas
  const double denom = 1.0 / (va + vb + vc);
  const double u = vb * denom, v = vc * denom;
  return {a + u * ab + v * ac, u, v};
}

bool ray_triangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                  const Eigen::Vector3d& b, const Eigen::Vector3d& c, double t_max, double& t,
                  double& u, double& v) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  // parallel (or degenerate) relative to the triangle's size
  if (std::abs(det) <= 1e-14 * e1.norm() * e2.norm()) return false;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  // a ray through an edge shared by two triangles must hit one of them: the
  // barycentric tests allow a rounding's worth of slack, so it hits both
  // rather than neither (and falls through to a surface behind)
  constexpr double slack = 1e-10;
  u = inv * s.dot(h);
  if (u < -slack || u > 1.0 + slack) return false;
  const Eigen::Vector3d q = s.cross(e1);
  v = inv * d.dot(q);
  if (v < -slack || u + v > 1.0 + slack) return false;
  t = inv * e2.dot(q);
  return t >= 0.0 && t <= t_max;
}

}  // namespace ppfc::app
