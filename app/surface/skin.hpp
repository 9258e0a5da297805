#pragma once

// The generated forearm skin, its pose in the robot base frame and the
// camera-to-robot calibration error that makes the perceived skin differ
// from the true one.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "surface/mesh.hpp"
#include "surface/params.hpp"

namespace ppfc::app {

// [0, 1) from the top 53 bits of one engine output: the same on every
// standard library, unlike std::uniform_real_distribution
double unit_interval(std::mt19937_64& engine);

// The forearm's surface function in the skin frame (x along the arm, z up,
// origin on the axis at mid-length), millimetres. The cross-section is the
// upper half of the ellipse (a cos theta, b sin theta), theta in [0, pi],
// raised by h(x, y) = sum of Gaussian bumps (sigma = bump_width_mm) minus
// the wound depth * (1 - r^2 / R^2)^3 inside r < R around the top centre.
class SkinShape {
 public:
  // throws ppfc::Error on dimensions that are not positive and finite
  SkinShape(const SkinParams& skin, std::uint64_t seed);

  // h and its gradient (dh/dx, dh/dy)
  double displacement(double x, double y) const;
  Eigen::Vector2d displacement_gradient(double x, double y) const;

  // S(x, theta) = (x, a cos theta, b sin theta + h(x, a cos theta))
  Eigen::Vector3d point(double x, double theta) const;
  // the unit outward normal dS/dtheta x dS/dx, from the analytic derivatives
  Eigen::Vector3d normal(double x, double theta) const;

  const SkinParams& section() const { return skin_; }

 private:
  SkinParams skin_;
  std::vector<Eigen::Vector2d> bumps_;  // (x, y) mm
};

// The forearm as a closed body in the skin frame, metres: the upper half of
// the elliptic cylinder down to its mid-height (z = 0) with analytic
// normals, closed by two end caps and a flat bottom (their own vertices, so
// the edges stay sharp). Bit-for-bit the same for the same seed.
TriangleMesh generate_skin(const SkinParams& skin, std::uint64_t seed);

// generate_skin, or load_mesh(skin.mesh, skin.mesh_scale) for source: mesh
// (the path already resolved by whoever read the scenario)
TriangleMesh skin_mesh(const SkinParams& skin, std::uint64_t seed);

// Rz(yaw) Ry(pitch) Rx(roll), angles in degrees
Eigen::Matrix3d rotation_zyx_deg(const Vec3& roll_pitch_yaw_deg);

// the skin frame in the robot base frame (position in mm, result in m)
Eigen::Isometry3d skin_pose(const SkinParams& skin);

// perceived = T * true: the rotation (rx, ry, rz applied z y x) about pivot
// (a point of the true skin under the path centre, base frame, m), so that
// it moves the pivot nowhere, followed by translation_mm
Eigen::Isometry3d calibration_error(const CalibrationErrorParams& calibration,
                                    const Eigen::Vector3d& pivot);

}  // namespace ppfc::app
