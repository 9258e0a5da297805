#pragma once

// Internals of mesh_io shared by the STL and OBJ readers.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace ppfc::app::detail {

// triangles as three corners each, before vertices are merged
struct TriangleSoup {
  std::vector<Eigen::Vector3d> corners;  // 3 per triangle
};

// an indexed polygon mesh as read from OBJ, already fanned into triangles
struct IndexedTriangles {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
};

TriangleSoup parse_stl(const std::string& bytes, const std::string& file);
IndexedTriangles parse_obj(const std::string& text, const std::string& file);

// splits text into lines, yielding (line number from 1, line without '\r')
template <typename F>
void for_each_line(std::string_view text, F&& f) {
  int line = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    f(line, l);
    ++line;
    start = end + 1;
  }
}

// whitespace-separated tokens of a line
std::vector<std::string_view> split_tokens(std::string_view line);
// a whole token as a double (locale independent); false if it is not one
bool parse_double(std::string_view token, double& value);

}  // namespace ppfc::app::detail
