// OBJ: "v x y z" and "f i j k ..." (i, i/t, i//n, i/t/n; negative indices
// count back from the last vertex); polygons are fanned into triangles and
// every other statement is ignored.

#include <charconv>
#include <cstdio>
#include <sstream>

#include "ppfc/error.hpp"
#include "surface/mesh_io.hpp"
#include "surface/mesh_io_detail.hpp"

namespace ppfc::app {
namespace detail {
namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  std::ostringstream s;
  s << file << ":" << line << ": OBJ: " << what;
  throw Error(s.str());
}

// the vertex index of a face corner ("12", "12/4", "12//7", "-1/2/3"), 0-based
int corner_index(const std::string& file, int line, std::string_view token, int vertices_so_far) {
  const std::string_view number = token.substr(0, token.find('/'));
  long long i = 0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), i);
  if (ec != std::errc() || end != number.data() + number.size()) {
    fail(file, line, "'" + std::string(token) + "' is not a vertex index");
  }
  if (i == 0) fail(file, line, "vertex index 0 (OBJ indices start at 1)");
  // relative indices count back from the vertices defined so far
  const long long resolved = i > 0 ? i - 1 : vertices_so_far + i;
  if (resolved < 0 || resolved >= vertices_so_far) {
    std::ostringstream s;
    s << "vertex index " << i << " out of range: " << vertices_so_far
      << " vertices are defined before this line";
    fail(file, line, s.str());
  }
  return static_cast<int>(resolved);
}

}  // namespace

IndexedTriangles parse_obj(const std::string& text, const std::string& file) {
  IndexedTriangles out;
  int last_line = 1;
  for_each_line(text, [&](int line, std::string_view l) {
    last_line = line;
    const std::size_t hash = l.find('#');
    if (hash != std::string_view::npos) l = l.substr(0, hash);
    const std::vector<std::string_view> t = split_tokens(l);
    if (t.empty()) return;
    if (t[0] == "v") {
      // x y z and an optional w (or vertex colours), which we ignore
      if (t.size() < 4) fail(file, line, "a vertex needs three coordinates");
      Eigen::Vector3d v;
      for (int i = 0; i < 3; ++i) {
        if (!parse_double(t[1 + i], v(i))) {
          fail(file, line, "'" + std::string(t[1 + i]) + "' is not a number");
        }
      }
      out.vertices.push_back(v);
    } else if (t[0] == "f") {
      if (t.size() < 4) fail(file, line, "a face needs at least three vertices");
      const int count = static_cast<int>(out.vertices.size());
      const int first = corner_index(file, line, t[1], count);
      int previous = corner_index(file, line, t[2], count);
      // fan the polygon around its first corner
      for (std::size_t k = 3; k < t.size(); ++k) {
        const int current = corner_index(file, line, t[k], count);
        out.faces.emplace_back(first, previous, current);
        previous = current;
      }
    }
  });
  if (out.vertices.empty()) fail(file, last_line, "no vertices ('v' lines) in the file");
  if (out.faces.empty()) fail(file, last_line, "no faces ('f' lines) in the file");
  return out;
}

}  // namespace detail

std::string to_obj(const TriangleMesh& mesh) {
  std::string out = "# written by ppfc\n";
  char buffer[128];
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    std::snprintf(buffer, sizeof buffer, "v %.17g %.17g %.17g\n", mesh.vertices(0, v),
                  mesh.vertices(1, v), mesh.vertices(2, v));
    out += buffer;
  }
  for (int v = 0; v < mesh.normals.cols(); ++v) {
    std::snprintf(buffer, sizeof buffer, "vn %.17g %.17g %.17g\n", mesh.normals(0, v),
                  mesh.normals(1, v), mesh.normals(2, v));
    out += buffer;
  }
  const bool with_normals = mesh.normals.cols() == mesh.vertices.cols();
  for (int f = 0; f < mesh.face_count(); ++f) {
    out += "f";
    for (int j = 0; j < 3; ++j) {
      const int i = mesh.faces(j, f) + 1;
      if (with_normals) {
        std::snprintf(buffer, sizeof buffer, " %d//%d", i, i);
      } else {
        std::snprintf(buffer, sizeof buffer, " %d", i);
      }
      out += buffer;
    }
    out += "\n";
  }
  return out;
}

}  // namespace ppfc::app
