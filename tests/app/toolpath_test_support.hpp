#pragma once

// Skins for the toolpath layer's tests: height fields z = h(x, y) over a
// rectangle of the skin frame (m), a triangle grid with normals from h's
// gradient, placed in the base frame by a frame that is not the identity.

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "surface/mesh.hpp"
#include "surface/surface_query.hpp"
#include "toolpath/skin_chart.hpp"

namespace ppfc::test {

using HeightFn = std::function<double(double, double)>;

// a skin frame turned and moved, so that the tests exercise the transforms
inline Eigen::Isometry3d test_skin_frame() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(0.45, -0.05, 0.15);
  return t;
}

// h over [-half, half]^2 every `spacing`, in the base frame through `frame`;
// normals by central differences of h
inline app::TriangleMesh height_field_mesh(const HeightFn& h, double half, double spacing,
                                           const Eigen::Isometry3d& frame) {
  const int n = static_cast<int>(std::lround(2.0 * half / spacing)) + 1;
  app::TriangleMesh m;
  m.vertices.resize(3, n * n);
  m.normals.resize(3, n * n);
  const double e = 1e-7;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = -half + spacing * i, y = -half + spacing * j;
      const Eigen::Vector3d p(x, y, h(x, y));
      const double hx = (h(x + e, y) - h(x - e, y)) / (2 * e);
      const double hy = (h(x, y + e) - h(x, y - e)) / (2 * e);
      m.vertices.col(j * n + i) = frame * p;
      m.normals.col(j * n + i) = frame.linear() * Eigen::Vector3d(-hx, -hy, 1.0).normalized();
    }
  }
  m.faces.resize(3, 2 * (n - 1) * (n - 1));
  int f = 0;
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      m.faces.col(f++) = Eigen::Vector3i(a, b, c);
      m.faces.col(f++) = Eigen::Vector3i(a, c, d);
    }
  }
  return m;
}

// a polygon of n corners on the circle of radius r around c, counter-clockwise
inline Eigen::Matrix2Xd circle_polygon(const Eigen::Vector2d& c, double r, int n) {
  Eigen::Matrix2Xd p(2, n);
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * k / n;
    p.col(k) = c + r * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  return p;
}

inline Eigen::Matrix2Xd rectangle_polygon(double x0, double y0, double x1, double y1) {
  Eigen::Matrix2Xd p(2, 4);
  p << x0, x1, x1, x0, y0, y0, y1, y1;
  return p;
}

// a surface and its chart, kept together
struct TestSkin {
  app::SurfaceQuery surface;
  Eigen::Isometry3d frame;
  app::SkinChart chart;

  TestSkin(const HeightFn& h, double half, double spacing,
           const Eigen::Isometry3d& f = test_skin_frame())
      : surface(height_field_mesh(h, half, spacing, f)), frame(f), chart(surface, frame) {}
};

}  // namespace ppfc::test
