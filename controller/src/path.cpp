#include "ppfc/path.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc {

namespace {

[[noreturn]] void fail(const std::string& what) { throw Error("path: " + what); }

std::string format_vector(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

// any unit vector perpendicular to v (v a unit vector)
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& v) {
  Eigen::Index i;
  v.cwiseAbs().minCoeff(&i);
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis(i) = 1.0;
  return v.cross(axis).normalized();
}

// (6): the axis r_k and angle theta_k with n_{d,k+1} = R(r_k, theta_k) n_{d,k};
// parallel normals have theta = 0 and any axis (docs/paper-notes.md),
// antiparallel ones any perpendicular axis
void rotation_between(const Eigen::Vector3d& nk, const Eigen::Vector3d& nk1, Eigen::Vector3d& axis,
                      double& angle) {
  const Eigen::Vector3d cross = nk.cross(nk1);
  const double sin_theta = cross.norm(), cos_theta = nk.dot(nk1);
  angle = std::atan2(sin_theta, cos_theta);
  axis = sin_theta > 1e-12 ? Eigen::Vector3d(cross / sin_theta) : any_perpendicular(nk);
}

}  // namespace

Eigen::Vector3d rotate(const Eigen::Vector3d& r, double angle, const Eigen::Vector3d& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * r.cross(v) + (1.0 - c) * r.dot(v) * r;
}

// (9): n_{m,k}, the normal halfway between n_{d,k} and n_{d,k+1}, made
// perpendicular to e_k; false when the segment runs along it (no plane)
bool segment_plane_normal(const Eigen::Vector3d& e, const Eigen::Vector3d& axis, double angle,
                          const Eigen::Vector3d& nk, Eigen::Vector3d& n_m) {
  const Eigen::Vector3d mid = rotate(axis, 0.5 * angle, nk);
  const Eigen::Vector3d in_plane = mid - e * e.dot(mid);
  const double in_plane_norm = in_plane.norm();
  if (in_plane_norm < 1e-9) return false;
  n_m = in_plane / in_plane_norm;
  return true;
}

Path::Path(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& normals,
           double min_segment_length)
    : points_(points), normals_(normals) {
  // validate: sizes, finiteness, unit normals, minimum spacing
  const Eigen::Index n = points.cols();
  if (n < 2) fail("needs at least 2 points, found " + std::to_string(n));
  if (normals.cols() != n) {
    fail("expected one normal per point (" + std::to_string(n) + "), found " +
         std::to_string(normals.cols()));
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!points.col(k).allFinite()) {
      fail("point " + std::to_string(k) + " is not finite: " + format_vector(points.col(k)));
    }
    if (!normals.col(k).allFinite()) {
      fail("normal " + std::to_string(k) + " is not finite: " + format_vector(normals.col(k)));
    }
    const double norm = normals.col(k).norm();
    if (std::abs(norm - 1.0) > kUnitTolerance) {
      fail("normal " + std::to_string(k) + " must be a unit vector, found norm " +
           std::to_string(norm));
    }
  }

  const Eigen::Index segments = n - 1;
  directions_.resize(3, segments);
  axes_.resize(3, segments);
  plane_normals_.resize(3, segments);
  lengths_.resize(segments);
  angles_.resize(segments);
  arc_lengths_.resize(n);
  arc_lengths_(0) = 0.0;
  for (Eigen::Index k = 0; k < segments; ++k) {
    // (5)
    const Eigen::Vector3d delta = points.col(k + 1) - points.col(k);
    const double length = delta.norm();
    if (!(length > min_segment_length)) {
      std::ostringstream s;
      s << "points " << k << " and " << k + 1 << " are " << length
        << " m apart; consecutive points must be farther apart than " << min_segment_length << " m";
      fail(s.str());
    }
    lengths_(k) = length;
    directions_.col(k) = delta / length;
    arc_lengths_(k + 1) = arc_lengths_(k) + length;

    // (6) and (9)
    Eigen::Vector3d axis, n_m;
    double angle = 0.0;
    rotation_between(normals.col(k), normals.col(k + 1), axis, angle);
    axes_.col(k) = axis;
    angles_(k) = angle;
    if (!segment_plane_normal(directions_.col(k), axis, angle, normals.col(k), n_m)) {
      fail("segment " + std::to_string(k) + " runs along its own normal " +
           format_vector(rotate(axis, 0.5 * angle, normals.col(k))) +
           "; the plane (9) is undefined");
    }
    plane_normals_.col(k) = n_m;
  }
}

double Path::segment_coordinate(int k, const Eigen::Vector3d& p) const {
  return directions_.col(k).dot(p - points_.col(k));
}

// Algorithm 1, bounded at the last segment (docs/paper-notes.md)
SegmentLocation Path::closest_segment(const Eigen::Vector3d& p, int k0) const {
  int k = std::clamp(k0, 0, last_segment());
  double lambda = segment_coordinate(k, p);
  while (lambda >= lengths_(k) && k < last_segment()) {
    ++k;
    lambda = segment_coordinate(k, p);
    if (lambda < 0.0) {
      lambda = 0.0;
      break;
    }
  }
  return {k, lambda};
}

// (7)
Eigen::Vector3d Path::interpolated_normal(int k, double lambda) const {
  const double l = std::clamp(lambda, 0.0, lengths_(k));
  return rotate(axes_.col(k), angles_(k) / lengths_(k) * l, normals_.col(k));
}

// (10)-(11)
Eigen::Vector3d Path::plane_offset(int k, const Eigen::Vector3d& p) const {
  const Eigen::Vector3d v = p - points_.col(k);
  const Eigen::Vector3d e = directions_.col(k), m = plane_normals_.col(k);
  return v - e * e.dot(v) - m * m.dot(v);
}

}  // namespace ppfc
