#pragma once

// A triangle mesh with unit outward vertex normals, in metres.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace ppfc::app {

struct TriangleMesh {
  Eigen::Matrix3Xd vertices;  // metres
  Eigen::Matrix3Xi faces;     // vertex indices, counter-clockwise seen from outside
  Eigen::Matrix3Xd normals;   // unit outward vertex normals, one per vertex

  int vertex_count() const { return static_cast<int>(vertices.cols()); }
  int face_count() const { return static_cast<int>(faces.cols()); }

  // the same mesh moved by t (normals rotated)
  TriangleMesh transformed(const Eigen::Isometry3d& t) const;
  // total area of the triangles, m^2
  double area() const;
  // unnormalised face normal (twice the area, along the outward normal)
  Eigen::Vector3d face_cross(int f) const;
};

// Throws ppfc::Error naming source (a file, or what the mesh is) unless the
// mesh is non-empty, finite, its indices are in range, at least one face has
// a non-zero area and every normal is unit.
void validate_mesh(const TriangleMesh& mesh, const std::string& source);

// Area-weighted smooth vertex normals from the faces' winding. Vertices that
// belong to no face with an area get (0, 0, 1).
Eigen::Matrix3Xd vertex_normals(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& faces);

}  // namespace ppfc::app
