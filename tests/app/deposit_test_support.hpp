#pragma once

// What the deposited surface's tests share: a flat skin as a mesh, a grid
// over it, and a nozzle that lays lines at a constant flow, each step's
// volume Q dt, as the extruder's constant_flow mode does.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "deposit/deposited_surface.hpp"
#include "surface/mesh.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app::test {

// the plane z = 0 of `frame` over [-half, half]^2 (m), two triangles, in rest coordinates
inline TriangleMesh flat_skin(const Eigen::Isometry3d& frame, double half) {
  TriangleMesh m;
  m.vertices.resize(3, 4);
  m.vertices << -half, half, half, -half, -half, -half, half, half, 0, 0, 0, 0;
  m.faces.resize(3, 2);
  m.faces << 0, 0, 1, 2, 2, 3;
  m.normals = Eigen::Vector3d::UnitZ().replicate(1, 4);
  return m.transformed(frame);
}

// the skin frame of the tests: somewhere in the robot's base frame, turned
inline Eigen::Isometry3d test_frame() {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.translation() << 0.45, 0.02, 0.15;
  return f;
}

struct Nozzle {
  double flow = 0.64e-6 * 6e-3;  // m^3/s: 0.8 x 0.8 mm at 6 mm/s
  double dt = 0.01;              // s
  double speed = 6e-3;           // m/s
};

// one line from a to b (local xy, m) at a gap over local z = base, the nozzle
// down the frame's -z; returns the times of its samples (the first at 0)
inline std::vector<double> print_line(DepositedSurface& s, const Eigen::Vector2d& a,
                                      const Eigen::Vector2d& b, double base, double gap,
                                      const Nozzle& n = {}) {
  const GridGeometry& g = s.grid();
  const Eigen::Vector3d down = -g.frame.linear().col(2);
  const double length = (b - a).norm();
  std::vector<double> times;
  s.begin_stroke();
  double t = 0.0;
  for (double along = 0.0;; along += n.speed * n.dt, t += n.dt) {
    const Eigen::Vector2d xy = a + std::min(along, length) / length * (b - a);
    s.deposit(g.to_rest(Eigen::Vector3d(xy.x(), xy.y(), base + gap)), down,
              times.empty() ? 0.0 : n.flow * n.dt);
    times.push_back(t);
    if (along >= length) break;
  }
  s.end_stroke();
  return times;
}

}  // namespace ppfc::app::test
