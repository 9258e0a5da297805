#include "sim/box_tree.hpp"

namespace ppfc::app {

BoxTree::BoxTree(const std::vector<Eigen::AlignedBox3d>& boxes, int leaf_items) {
  if (boxes.empty()) return;
  std::vector<int> order(boxes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  nodes_.reserve(2 * boxes.size() / static_cast<std::size_t>(std::max(1, leaf_items)) + 1);
  items_.reserve(boxes.size());
  build(boxes, order, 0, static_cast<int>(order.size()), std::max(1, leaf_items));
}

// the node over order[begin, end); returns its index
int BoxTree::build(const std::vector<Eigen::AlignedBox3d>& boxes, std::vector<int>& order,
                   int begin, int end, int leaf_items) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, centres;
  for (int i = begin; i < end; ++i) {
    const Eigen::AlignedBox3d& b =
        boxes[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    box.extend(b);
    centres.extend(b.center());
  }
  nodes_[static_cast<std::size_t>(index)].box = box;
  if (end - begin <= leaf_items) {
    Node& leaf = nodes_[static_cast<std::size_t>(index)];
    leaf.first = static_cast<int>(items_.size());
    leaf.count = end - begin;
    for (int i = begin; i < end; ++i) items_.push_back(order[static_cast<std::size_t>(i)]);
    return index;
  }
  int axis = 0;
  centres.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                   [&](int a, int b) {
                     return boxes[static_cast<std::size_t>(a)].center()(axis) <
                            boxes[static_cast<std::size_t>(b)].center()(axis);
                   });
  build(boxes, order, begin, middle, leaf_items);
  const int right = build(boxes, order, middle, end, leaf_items);
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

}  // namespace ppfc::app
