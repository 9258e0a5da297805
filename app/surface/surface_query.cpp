#include "surface/surface_query.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ppfc/error.hpp"
#include "surface/triangle.hpp"

namespace ppfc::app {
namespace {

// the ray's parameter interval inside the box, clipped to [0, t_max]
template <typename Node>
bool slab(const Node& n, const Eigen::Vector3d& o, const Eigen::Vector3d& inv, double t_max,
          double& t_entry) {
  double t0 = 0.0, t1 = t_max;
  for (int i = 0; i < 3; ++i) {
    double ta = (n.lo[i] - o(i)) * inv(i);
    double tb = (n.hi[i] - o(i)) * inv(i);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  t_entry = t0;
  return t0 <= t1;
}

template <typename Node>
double box_squared_distance(const Node& n, const Eigen::Vector3d& p) {
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double e = std::max({n.lo[i] - p(i), 0.0, p(i) - n.hi[i]});
    d2 += e * e;
  }
  return d2;
}

}  // namespace

SurfaceQuery::SurfaceQuery(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  validate_mesh(mesh_, "surface query mesh");
  const int n = mesh_.face_count();
  Eigen::Matrix3Xd centroids(3, n);
  for (int f = 0; f < n; ++f) {
    centroids.col(f) =
        (mesh_.vertices.col(mesh_.faces(0, f)) + mesh_.vertices.col(mesh_.faces(1, f)) +
         mesh_.vertices.col(mesh_.faces(2, f))) /
        3.0;
  }
  std::vector<int> order(n);
  for (int f = 0; f < n; ++f) order[f] = f;
  nodes_.reserve(2 * static_cast<std::size_t>(n) / kLeafSize + 2);
  build(order, centroids, 0, n, 1);
  // corners in leaf order
  a_.resize(3, n);
  b_.resize(3, n);
  c_.resize(3, n);
  face_ = order;
  for (int s = 0; s < n; ++s) {
    a_.col(s) = mesh_.vertices.col(mesh_.faces(0, order[s]));
    b_.col(s) = mesh_.vertices.col(mesh_.faces(1, order[s]));
    c_.col(s) = mesh_.vertices.col(mesh_.faces(2, order[s]));
  }
  // pad the boxes so that rounding never culls a triangle the exact test hits
  const double pad = 1e-9 * std::max(bounds().diagonal().norm(), 1e-3);
  for (Node& node : nodes_) {
    for (int i = 0; i < 3; ++i) {
      node.lo[i] -= pad;
      node.hi[i] += pad;
    }
  }
}

// median split of the centroids along the box's longest axis
int SurfaceQuery::build(std::vector<int>& order, const Eigen::Matrix3Xd& centroids, int begin,
                        int end, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  depth_ = std::max(depth_, depth);
  Eigen::AlignedBox3d box, centre_box;
  for (int s = begin; s < end; ++s) {
    for (int j = 0; j < 3; ++j) box.extend(mesh_.vertices.col(mesh_.faces(j, order[s])));
    centre_box.extend(centroids.col(order[s]));
  }
  for (int i = 0; i < 3; ++i) {
    nodes_[index].lo[i] = box.min()(i);
    nodes_[index].hi[i] = box.max()(i);
  }
  Eigen::Index axis;
  const double extent = centre_box.diagonal().maxCoeff(&axis);
  if (end - begin <= kLeafSize || extent <= 0.0 || depth >= kMaxDepth) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](int l, int r) { return centroids(axis, l) < centroids(axis, r); });
  build(order, centroids, begin, mid, depth + 1);
  const int right = build(order, centroids, mid, end, depth + 1);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

Eigen::AlignedBox3d SurfaceQuery::bounds() const {
  return Eigen::AlignedBox3d(mesh_.vertices.rowwise().minCoeff(),
                             mesh_.vertices.rowwise().maxCoeff());
}

Eigen::Vector3d SurfaceQuery::interpolated_normal(int face, double u, double v) const {
  const Eigen::Vector3d n = (1.0 - u - v) * mesh_.normals.col(mesh_.faces(0, face)) +
                            u * mesh_.normals.col(mesh_.faces(1, face)) +
                            v * mesh_.normals.col(mesh_.faces(2, face));
  const double norm = n.norm();
  if (norm > 1e-12) return n / norm;
  // opposite vertex normals cancel: fall back on the face's own normal
  return mesh_.face_cross(face).normalized();
}

SurfaceHit SurfaceQuery::hit_at(int slot, double u, double v, const Eigen::Vector3d& point,
                                double distance) const {
  SurfaceHit hit;
  hit.point = point;
  hit.face = face_[slot];
  hit.normal = interpolated_normal(hit.face, u, v);
  hit.distance = distance;
  return hit;
}

std::optional<SurfaceHit> SurfaceQuery::ray(const Eigen::Vector3d& origin,
                                            const Eigen::Vector3d& dir, double max_distance) const {
  Eigen::Vector3d inv;
  for (int i = 0; i < 3; ++i) {
    inv(i) = std::abs(dir(i)) > 1e-300 ? 1.0 / dir(i) : std::copysign(1e300, dir(i));
  }
  std::array<int, kMaxDepth + 4> stack;
  int top = 0;
  stack[top++] = 0;
  double best_t = max_distance, best_u = 0.0, best_v = 0.0;
  int best_slot = -1;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    double entry;
    if (!slab(node, origin, inv, best_t, entry)) continue;
    if (node.count > 0) {
      for (int s = node.first; s < node.first + node.count; ++s) {
        double t, u, v;
        if (ray_triangle(origin, dir, a_.col(s), b_.col(s), c_.col(s), best_t, t, u, v) &&
            (best_slot < 0 || t < best_t)) {
          best_t = t;
          best_u = u;
          best_v = v;
          best_slot = s;
        }
      }
      continue;
    }
    // visit the nearer child first: push it last
    const int left = static_cast<int>(&node - nodes_.data()) + 1, right = node.first;
    double entry_left, entry_right;
    const bool hit_left = slab(nodes_[left], origin, inv, best_t, entry_left);
    const bool hit_right = slab(nodes_[right], origin, inv, best_t, entry_right);
    if (hit_left && hit_right) {
      const bool left_first = entry_left <= entry_right;
      stack[top++] = left_first ? right : left;
      stack[top++] = left_first ? left : right;
    } else if (hit_left) {
      stack[top++] = left;
    } else if (hit_right) {
      stack[top++] = right;
    }
  }
  if (best_slot < 0) return std::nullopt;
  const Eigen::Vector3d point = a_.col(best_slot) +
                                best_u * (b_.col(best_slot) - a_.col(best_slot)) +
                                best_v * (c_.col(best_slot) - a_.col(best_slot));
  return hit_at(best_slot, best_u, best_v, point, best_t);
}

SurfaceHit SurfaceQuery::closest(const Eigen::Vector3d& p) const {
  std::array<int, kMaxDepth + 4> stack;
  int top = 0;
  stack[top++] = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  TrianglePoint best;
  int best_slot = -1;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (box_squared_distance(node, p) >= best_d2) continue;
    if (node.count > 0) {
      for (int s = node.first; s < node.first + node.count; ++s) {
        const TrianglePoint c = closest_point_on_triangle(p, a_.col(s), b_.col(s), c_.col(s));
        const double d2 = (c.point - p).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best = c;
          best_slot = s;
        }
      }
      continue;
    }
    // visit the nearer child first: push it last
    const int left = static_cast<int>(&node - nodes_.data()) + 1, right = node.first;
    const double d_left = box_squared_distance(nodes_[left], p);
    const double d_right = box_squared_distance(nodes_[right], p);
    const bool left_first = d_left <= d_right;
    const int near = left_first ? left : right, far = left_first ? right : left;
    if (std::max(d_left, d_right) < best_d2) stack[top++] = far;
    if (std::min(d_left, d_right) < best_d2) stack[top++] = near;
  }
  if (best_slot < 0) {  // only for a non-finite p
    SurfaceHit none;
    none.distance = std::numeric_limits<double>::infinity();
    return none;
  }
  return hit_at(best_slot, best.u, best.v, best.point, std::sqrt(best_d2));
}

}  // namespace ppfc::app
