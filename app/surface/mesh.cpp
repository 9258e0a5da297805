#include "surface/mesh.hpp"

#include <cmath>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc::app {

TriangleMesh TriangleMesh::transformed(const Eigen::Isometry3d& t) const {
  TriangleMesh out;
  out.vertices = t * vertices;
  out.faces = faces;
  out.normals = t.linear() * normals;
  return out;
}

Eigen::Vector3d TriangleMesh::face_cross(int f) const {
  const Eigen::Vector3d a = vertices.col(faces(0, f));
  const Eigen::Vector3d b = vertices.col(faces(1, f));
  const Eigen::Vector3d c = vertices.col(faces(2, f));
  return (b - a).cross(c - a);
}

double TriangleMesh::area() const {
  double sum = 0.0;
  for (int f = 0; f < face_count(); ++f) sum += 0.5 * face_cross(f).norm();
  return sum;
}

Eigen::Matrix3Xd vertex_normals(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& faces) {
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, vertices.cols());
  // the cross product weights each face by its area
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    const Eigen::Vector3d a = vertices.col(faces(0, f));
    const Eigen::Vector3d cross =
        (vertices.col(faces(1, f)) - a).cross(vertices.col(faces(2, f)) - a);
    for (int j = 0; j < 3; ++j) normals.col(faces(j, f)) += cross;
  }
  for (Eigen::Index v = 0; v < normals.cols(); ++v) {
    const double norm = normals.col(v).norm();
    if (norm > 0.0 && std::isfinite(norm)) {
      normals.col(v) /= norm;
    } else {
      normals.col(v) = Eigen::Vector3d::UnitZ();
    }
  }
  return normals;
}

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw Error(source + ": invalid mesh: " + what);
}

}  // namespace

void validate_mesh(const TriangleMesh& mesh, const std::string& source) {
  if (mesh.vertex_count() == 0) fail(source, "no vertices");
  if (mesh.face_count() == 0) fail(source, "no triangles");
  if (mesh.normals.cols() != mesh.vertices.cols()) {
    std::ostringstream s;
    s << mesh.normals.cols() << " normals for " << mesh.vertex_count() << " vertices";
    fail(source, s.str());
  }
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    if (!mesh.vertices.col(v).allFinite()) {
      fail(source, "vertex " + std::to_string(v) + " is not finite");
    }
    const double n = mesh.normals.col(v).norm();
    if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-6) {
      fail(source, "normal " + std::to_string(v) + " is not a unit vector");
    }
  }
  bool any_area = false;
  for (int f = 0; f < mesh.face_count(); ++f) {
    for (int j = 0; j < 3; ++j) {
      const int i = mesh.faces(j, f);
      if (i < 0 || i >= mesh.vertex_count()) {
        std::ostringstream s;
        s << "triangle " << f << " uses vertex " << i << ", expected 0.."
          << mesh.vertex_count() - 1;
        fail(source, s.str());
      }
    }
    if (mesh.face_cross(f).squaredNorm() > 0.0) any_area = true;
  }
  if (!any_area) fail(source, "every triangle is degenerate (zero area)");
}

}  // namespace ppfc::app
