#pragma once

#include <Eigen/Core>

namespace ppfc {

// Where a tool position sits on the path: segment k (from p_{d,k} to
// p_{d,k+1}) and lambda = e_k^T (p - p_{d,k}), the distance along it.
struct SegmentLocation {
  int k = 0;
  double lambda = 0.0;
};

// The desired path {P_d, N_d} of Section II, linearly interpolated between
// points, with every per-segment quantity of (5)-(9) computed once.
class Path {
 public:
  // consecutive points must be farther apart than this (the epsilon under
  // which Algorithm 1 terminates)
  static constexpr double kDefaultMinSegmentLength = 1e-6;  // m
  static constexpr double kUnitTolerance = 1e-6;

  // points, normals: 3 x N, N >= 2, metres, unit inward normals. Throws
  // ppfc::Error naming the offending index and value.
  Path(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& normals,
       double min_segment_length = kDefaultMinSegmentLength);

  int size() const { return static_cast<int>(points_.cols()); }
  int segment_count() const { return size() - 1; }
  int last_segment() const { return size() - 2; }

  const Eigen::Matrix3Xd& points() const { return points_; }
  const Eigen::Matrix3Xd& normals() const { return normals_; }
  Eigen::Vector3d point(int k) const { return points_.col(k); }
  Eigen::Vector3d normal(int k) const { return normals_.col(k); }
  // (5): unit direction e_k and length dp_k of segment k
  Eigen::Vector3d direction(int k) const { return directions_.col(k); }
  double length(int k) const { return lengths_(k); }
  // (6): n_{d,k+1} = R(r_k, theta_k) n_{d,k}
  Eigen::Vector3d rotation_axis(int k) const { return axes_.col(k); }
  double rotation_angle(int k) const { return angles_(k); }
  // (9): n_{m,k}, the plane's in-plane normal direction
  Eigen::Vector3d plane_normal(int k) const { return plane_normals_.col(k); }
  // arc length from p_{d,0} to p_{d,k}
  double arc_length(int k) const { return arc_lengths_(k); }
  double total_length() const { return arc_lengths_(size() - 1); }

  // lambda = e_k^T (p - p_{d,k}), not clamped
  double segment_coordinate(int k, const Eigen::Vector3d& p) const;

  // Algorithm 1 from k0, bounded at the last segment: k never decreases and
  // never passes last_segment(). lambda is returned unclamped.
  SegmentLocation closest_segment(const Eigen::Vector3d& p, int k0) const;

  // (7): n_{d,t} = R(r_k, c_k lambda) n_{d,k}, with lambda clamped to [0, dp_k]
  Eigen::Vector3d interpolated_normal(int k, double lambda) const;

  // (10)-(11): (I - E_k E_k^T)(p - p_{d,k}); its norm is d_k
  Eigen::Vector3d plane_offset(int k, const Eigen::Vector3d& p) const;

 private:
  Eigen::Matrix3Xd points_, normals_, directions_, axes_, plane_normals_;
  Eigen::VectorXd lengths_, angles_, arc_lengths_;
};

// R(r, a) v by Rodrigues' formula, r a unit vector.
Eigen::Vector3d rotate(const Eigen::Vector3d& r, double angle, const Eigen::Vector3d& v);

// (9): n_{m,k}, the plane's normal: the normal turned halfway (R(axis,
// angle / 2) n_k), made perpendicular to the segment's direction e; false
// when e runs along it and the plane is undefined
bool segment_plane_normal(const Eigen::Vector3d& e, const Eigen::Vector3d& axis, double angle,
                          const Eigen::Vector3d& nk, Eigen::Vector3d& n_m);

}  // namespace ppfc
