#pragma once

// What the truth's tests share (test_realism.cpp, test_moving_truth.cpp,
// test_rangefinder_cases.cpp): a ray cast of their own on a mesh's triangles,
// brute force (Moller-Trumbore), independent of the testbed's SurfaceQuery,
// and a flat skin as an OBJ file.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "surface/mesh.hpp"
#include "surface/mesh_io.hpp"

namespace ppfc::app::test_skin {

// a mesh's triangles (corners as columns) with a corner inside box
inline std::vector<Eigen::Matrix3d> triangles_in(const TriangleMesh& mesh,
                                                 const Eigen::AlignedBox3d& box) {
  std::vector<Eigen::Matrix3d> out;
  for (int f = 0; f < mesh.face_count(); ++f) {
    Eigen::Matrix3d t;
    for (int c = 0; c < 3; ++c) t.col(c) = mesh.vertices.col(mesh.faces(c, f));
    if (box.contains(t.col(0)) || box.contains(t.col(1)) || box.contains(t.col(2))) {
      out.push_back(t);
    }
  }
  return out;
}

// the distance along d (unit) from o to the first triangle it meets, NaN if none
inline double brute_ray(const std::vector<Eigen::Matrix3d>& triangles, const Eigen::Vector3d& o,
                        const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const Eigen::Matrix3d& t : triangles) {
    const Eigen::Vector3d e1 = t.col(1) - t.col(0), e2 = t.col(2) - t.col(0), p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-18) continue;
    const Eigen::Vector3d s = o - t.col(0);
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double distance = e2.dot(q) / det;
    if (distance >= 0 && !(distance >= best)) best = distance;
  }
  return best;
}

// a flat slab, 100 x 100 x 10 mm, its top at the skin frame's z = 0: the top
// a grid of its own vertices, each side and the bottom a quad of its own
// (an OBJ keeps them apart), so that every vertex normal of the top is z
inline std::string write_flat_skin(const std::filesystem::path& dir) {
  const int n = 50;
  const double h = 0.05, depth = 0.01, step = 2 * h / n;
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  const auto at = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) v.emplace_back(-h + i * step, -h + j * step, 0.0);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      f.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      f.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  // a quad of four new corners, counter-clockwise seen from outside
  const auto quad = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
    const int first = static_cast<int>(v.size());
    for (const Eigen::Vector3d& corner : {a, b, c, d}) v.push_back(corner);
    f.emplace_back(first, first + 1, first + 2);
    f.emplace_back(first, first + 2, first + 3);
  };
  const Eigen::Vector3d t0(-h, -h, 0), t1(h, -h, 0), t2(h, h, 0), t3(-h, h, 0);
  const Eigen::Vector3d down(0, 0, -depth);
  quad(t0 + down, t3 + down, t2 + down, t1 + down);
  quad(t0, t0 + down, t1 + down, t1);
  quad(t1, t1 + down, t2 + down, t2);
  quad(t2, t2 + down, t3 + down, t3);
  quad(t3, t3 + down, t0 + down, t0);
  TriangleMesh m;
  m.vertices.resize(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) m.vertices.col(static_cast<Eigen::Index>(i)) = v[i];
  m.faces.resize(3, static_cast<Eigen::Index>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i) m.faces.col(static_cast<Eigen::Index>(i)) = f[i];
  m.normals = vertex_normals(m.vertices, m.faces);
  const std::string file = (dir / "flat.obj").string();
  write_obj(m, file);
  return file;
}

}  // namespace ppfc::app::test_skin
