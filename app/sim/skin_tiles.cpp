#include "sim/skin_tiles.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

constexpr std::size_t kHeader = 80, kCountEnd = 84, kRecord = 50;

std::uint32_t face_count(const std::string& stl) {
  if (stl.size() < kCountEnd) throw Error("skin STL is too short for a binary STL");
  std::uint32_t n = 0;
  std::memcpy(&n, stl.data() + kHeader, 4);
  if (stl.size() != kCountEnd + kRecord * std::size_t(n)) {
    if (stl.compare(0, 5, "solid") == 0) {
      throw Error("skin STL is text (ASCII) STL; MuJoCo 2.2 reads binary STL only");
    }
    throw Error("skin STL: " + std::to_string(stl.size()) + " bytes do not hold the " +
                std::to_string(n) + " faces its header gives");
  }
  if (n == 0) throw Error("skin STL has no faces");
  return n;
}

Eigen::Vector3f vertex(const std::string& stl, std::uint32_t face, int k) {
  Eigen::Vector3f v;
  std::memcpy(v.data(), stl.data() + kCountEnd + kRecord * face + 12 * (k + 1), 12);
  return v;
}

// largest distance of the faces' vertices from the plane of their largest
// face, against the size of their bounding box
bool is_planar(const std::string& stl, const std::vector<std::uint32_t>& faces) {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(), origin = Eigen::Vector3d::Zero();
  Eigen::AlignedBox3d box;
  for (std::uint32_t f : faces) {
    const Eigen::Vector3d a = vertex(stl, f, 0).cast<double>(),
                          b = vertex(stl, f, 1).cast<double>(),
                          c = vertex(stl, f, 2).cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() > normal.norm()) {
      normal = n;
      origin = a;
    }
    box.extend(a).extend(b).extend(c);
  }
  if (normal.norm() == 0) return true;
  normal.normalize();
  double thickness = 0;
  for (std::uint32_t f : faces) {
    for (int k = 0; k < 3; ++k) {
      thickness =
          std::max(thickness, std::abs(normal.dot(vertex(stl, f, k).cast<double>() - origin)));
    }
  }
  return thickness <= 1e-5 * box.diagonal().norm();
}

std::string tile_stl(const std::string& stl, const std::vector<std::uint32_t>& faces) {
  std::string out(kHeader, ' ');
  const std::uint32_t n = static_cast<std::uint32_t>(faces.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  out.reserve(kCountEnd + kRecord * faces.size());
  for (std::uint32_t f : faces) out.append(stl, kCountEnd + kRecord * f, kRecord);
  return out;
}

}  // namespace

std::vector<std::string> split_stl_into_tiles(const std::string& stl, int faces_per_tile) {
  const std::uint32_t n = face_count(stl);
  // a g x g grid over the centroids' x-y bounding box
  const int g = std::clamp(
      static_cast<int>(std::ceil(std::sqrt(double(n) / std::max(faces_per_tile, 1)))), 1, 32);
  std::vector<Eigen::Vector2f> centroid(n);
  Eigen::AlignedBox2f box;
  for (std::uint32_t f = 0; f < n; ++f) {
    centroid[f] = ((vertex(stl, f, 0) + vertex(stl, f, 1) + vertex(stl, f, 2)) / 3).head<2>();
    box.extend(centroid[f]);
  }
  const Eigen::Vector2f size = box.sizes().cwiseMax(1e-9f);
  std::vector<std::vector<std::uint32_t>> cells(g * g);
  for (std::uint32_t f = 0; f < n; ++f) {
    const Eigen::Vector2f s = (centroid[f] - box.min()).cwiseQuotient(size) * float(g);
    const int i = std::clamp(int(s.x()), 0, g - 1), j = std::clamp(int(s.y()), 0, g - 1);
    // rows in snake order, so that consecutive cells are neighbours
    cells[i * g + (i % 2 == 0 ? j : g - 1 - j)].push_back(f);
  }
  // group consecutive cells until a group is not planar
  std::vector<std::vector<std::uint32_t>> groups;
  std::vector<std::uint32_t> current;
  for (const auto& cell : cells) {
    current.insert(current.end(), cell.begin(), cell.end());
    if (!current.empty() && !is_planar(stl, current)) {
      groups.push_back(std::move(current));
      current.clear();
    }
  }
  if (!current.empty()) {
    if (groups.empty()) {
      groups.push_back(std::move(current));  // planar as a whole: MuJoCo will say so
    } else {
      groups.back().insert(groups.back().end(), current.begin(), current.end());
    }
  }
  std::vector<std::string> tiles;
  tiles.reserve(groups.size());
  for (const auto& group : groups) tiles.push_back(tile_stl(stl, group));
  return tiles;
}

}  // namespace ppfc::app
