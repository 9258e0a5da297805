#include "surface/mesh_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unordered_map>

#include "ppfc/error.hpp"
#include "surface/mesh_io_detail.hpp"

namespace ppfc::app {
namespace detail {

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

bool parse_double(std::string_view token, double& value) {
  // from_chars takes no leading '+'
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

}  // namespace detail

namespace {

std::string read_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file + ": cannot open the mesh file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(file + ": error while reading the mesh file");
  return bytes;
}

std::string lowercase_extension(const std::string& file) {
  const std::size_t dot = file.find_last_of('.');
  const std::size_t slash = file.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = file.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    std::size_t h = 1469598103934665603ull;
    for (long long v : c) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

// merge corners closer than tol: a hash grid of cell size tol, searching the
// 27 neighbouring cells, so that the result does not depend on cell borders
detail::IndexedTriangles merge_corners(const detail::TriangleSoup& soup, double tol) {
  detail::IndexedTriangles out;
  std::unordered_map<std::array<long long, 3>, int, CellHash> first_in_cell;
  std::vector<int> next_in_cell;
  std::vector<int> index(soup.corners.size());
  for (std::size_t c = 0; c < soup.corners.size(); ++c) {
    const Eigen::Vector3d& p = soup.corners[c];
    std::array<long long, 3> cell;
    for (int i = 0; i < 3; ++i) cell[i] = static_cast<long long>(std::floor(p(i) / tol));
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx) {
      for (int dy = -1; dy <= 1 && found < 0; ++dy) {
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = first_in_cell.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          for (int v = it == first_in_cell.end() ? -1 : it->second; v >= 0; v = next_in_cell[v]) {
            if ((out.vertices[v] - p).norm() <= tol) {
              found = v;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(out.vertices.size());
      out.vertices.push_back(p);
      const auto [it, inserted] = first_in_cell.try_emplace(cell, found);
      next_in_cell.push_back(inserted ? -1 : it->second);
      it->second = found;
    }
    index[c] = found;
  }
  for (std::size_t t = 0; t + 2 < index.size(); t += 3) {
    out.faces.emplace_back(index[t], index[t + 1], index[t + 2]);
  }
  return out;
}

// drop triangles without an area and vertices no triangle uses
TriangleMesh compact(const detail::IndexedTriangles& in) {
  std::vector<Eigen::Vector3i> faces;
  for (const Eigen::Vector3i& f : in.faces) {
    const Eigen::Vector3d& a = in.vertices[f(0)];
    if ((in.vertices[f(1)] - a).cross(in.vertices[f(2)] - a).squaredNorm() > 0.0) {
      faces.push_back(f);
    }
  }
  // keep the vertices' order, renumbering over the unused ones
  std::vector<int> new_index(in.vertices.size(), -1);
  for (const Eigen::Vector3i& f : faces) {
    for (int j = 0; j < 3; ++j) new_index[f(j)] = 0;
  }
  int used = 0;
  for (int& i : new_index) {
    if (i == 0) i = used++;
  }
  TriangleMesh mesh;
  mesh.vertices.resize(3, used);
  for (std::size_t v = 0; v < in.vertices.size(); ++v) {
    if (new_index[v] >= 0) mesh.vertices.col(new_index[v]) = in.vertices[v];
  }
  mesh.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int j = 0; j < 3; ++j) mesh.faces(j, f) = new_index[faces[f](j)];
  }
  mesh.normals = vertex_normals(mesh.vertices, mesh.faces);
  return mesh;
}

void check_finite(const std::vector<Eigen::Vector3d>& points, const std::string& file,
                  const char* what, int per_item) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      std::ostringstream s;
      s << file << ": " << what << " " << i / per_item << " has a non-finite coordinate";
      throw Error(s.str());
    }
  }
}

TriangleMesh load_stl(const std::string& bytes, const std::string& file, double scale) {
  detail::TriangleSoup soup = detail::parse_stl(bytes, file);
  if (soup.corners.empty()) throw Error(file + ": the STL file holds no triangles");
  check_finite(soup.corners, file, "triangle", 3);
  // merge within a millionth of the mesh's size
  Eigen::AlignedBox3d box;
  for (Eigen::Vector3d& p : soup.corners) box.extend(p *= scale);
  const double diagonal = box.diagonal().norm();
  const double tol = diagonal > 0.0 ? 1e-6 * diagonal : 1.0;
  return compact(merge_corners(soup, tol));
}

TriangleMesh load_obj(const std::string& bytes, const std::string& file, double scale) {
  detail::IndexedTriangles indexed = detail::parse_obj(bytes, file);
  check_finite(indexed.vertices, file, "vertex", 1);
  for (Eigen::Vector3d& v : indexed.vertices) v *= scale;
  return compact(indexed);
}

void write_text(const std::string& contents, const std::string& file) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw Error(file + ": cannot open for writing");
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  if (!out) throw Error(file + ": error while writing");
}

}  // namespace

TriangleMesh load_mesh(const std::string& file, double scale) {
  if (!std::isfinite(scale) || scale <= 0.0) {
    std::ostringstream s;
    s << file << ": mesh scale must be positive and finite, got " << scale;
    throw Error(s.str());
  }
  const std::string ext = lowercase_extension(file);
  if (ext != "stl" && ext != "obj") {
    throw Error(file + ": unknown mesh format '." + ext + "', expected .stl or .obj");
  }
  const std::string bytes = read_file(file);
  if (bytes.empty()) throw Error(file + ": empty file, expected a mesh");
  TriangleMesh mesh = ext == "stl" ? load_stl(bytes, file, scale) : load_obj(bytes, file, scale);
  if (mesh.face_count() == 0) throw Error(file + ": every triangle is degenerate (zero area)");
  validate_mesh(mesh, file);
  return mesh;
}

void write_binary_stl(const TriangleMesh& mesh, const std::string& file) {
  write_text(to_binary_stl(mesh), file);
}

void write_obj(const TriangleMesh& mesh, const std::string& file) {
  write_text(to_obj(mesh), file);
}

}  // namespace ppfc::app
