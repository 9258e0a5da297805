#pragma once

// A bounding volume hierarchy over boxes: which of many boxes a segment
// meets, in a few tests instead of one per box. The plant's rangefinder
// finds the skin's tiles under its beam with one (sim/plant_rays.cpp), and
// the faces of a tile near the ray with another (sim/mesh_rays.hpp).

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <vector>

namespace ppfc::app {

class BoxTree {
 public:
  BoxTree() = default;  // no boxes
  // the hierarchy of boxes (item i is boxes[i]), split at the median of the
  // centres along their widest spread, leaves of at most leaf_items items
  explicit BoxTree(const std::vector<Eigen::AlignedBox3d>& boxes, int leaf_items = 4);

  bool empty() const { return nodes_.empty(); }

  // visit(i) for every item i whose box, grown by grow on every side, the
  // segment p + t v, 0 <= t <= length, meets (inv: 1 / v per axis, any value
  // where v is 0), in no particular order
  template <class Visit>
  void segment(const double* p, const double* v, const double* inv, double length, double grow,
               Visit&& visit) const {
    if (nodes_.empty()) return;
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const int n = stack[--top];
      const Node& node = nodes_[static_cast<std::size_t>(n)];
      if (!meets(node.box, p, v, inv, length, grow)) continue;
      if (node.count == 0) {
        stack[top++] = node.right;
        stack[top++] = n + 1;
        continue;
      }
      for (int i = node.first; i < node.first + node.count; ++i) {
        visit(items_[static_cast<std::size_t>(i)]);
      }
    }
  }

  // whether p + t v, 0 <= t <= length, meets box grown by grow (slabs)
  static bool meets(const Eigen::AlignedBox3d& box, const double* p, const double* v,
                    const double* inv, double length, double grow) {
    double near;
    return clip(box, p, v, inv, length, grow, near);
  }
  // the least t in [0, length] where p + t v is in box grown by grow, or
  // infinity when the segment misses it
  static double entry(const Eigen::AlignedBox3d& box, const double* p, const double* v,
                      const double* inv, double length, double grow) {
    double near;
    return clip(box, p, v, inv, length, grow, near) ? near
                                                    : std::numeric_limits<double>::infinity();
  }

 private:
  // the slabs: whether the segment meets the grown box, and where it enters
  static bool clip(const Eigen::AlignedBox3d& box, const double* p, const double* v,
                   const double* inv, double length, double grow, double& near) {
    near = 0.0;
    double far = length;
    for (int a = 0; a < 3; ++a) {
      const double lo = box.min()(a) - grow, hi = box.max()(a) + grow;
      if (v[a] == 0.0) {
        if (p[a] < lo || p[a] > hi) return false;
        continue;
      }
      double t0 = (lo - p[a]) * inv[a], t1 = (hi - p[a]) * inv[a];
      if (t0 > t1) std::swap(t0, t1);
      near = std::max(near, t0);
      far = std::min(far, t1);
      if (near > far) return false;
    }
    return true;
  }

  struct Node {
    Eigen::AlignedBox3d box;
    int first = 0, count = 0;  // a leaf's items in items_; an inner node: count 0
    int right = 0;             // an inner node's second child (its first follows it)
  };
  int build(const std::vector<Eigen::AlignedBox3d>& boxes, std::vector<int>& order, int begin,
            int end, int leaf_items);

  std::vector<Node> nodes_;
  std::vector<int> items_;
};

}  // namespace ppfc::app
