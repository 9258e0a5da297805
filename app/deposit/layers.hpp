#pragma once

// A wound's volume sliced into layers from the intact skin's surface
// downwards (layers.fill: flush).
//
// Slice s (1 at the intact surface, s = 2 below it, ...) spans the depths
// [(s - 1) h, s h] under the reference. At a node where the wound is D deep
// slice s holds D - (s - 1) h of it (at most h), and it is printed there when
// that is more than min_fraction of a layer: the node gets
// n = ceil(D / h - min_fraction) layers (0 where that is negative), the
// nearest whole number to D / h with the default one half, so that the top
// ends within half a layer of the reference. Layers print bottom up: layer
// k (1 first) is slice count - k + 1, printed where n >= count - k + 1,
// that is where D > (count - k + min_fraction) h. A bowl gets more layers at
// its centre than at its edge, and the last layer covers the whole wound.
// A layer's region as a field, D less that level, is positive exactly on the
// region's nodes; its zero contour between the nodes is the region's edge
// (the outline an infill fills: toolpath's grid contours).

#include <Eigen/Core>
#include <vector>

#include "deposit/height_grid.hpp"

namespace ppfc::app {

struct LayerSlicing {
  double height = 0.8e-3;     // m: a layer's thickness (layers.height_mm)
  double min_fraction = 0.5;  // a slice prints where it holds more than this part of a layer
};

struct LayerPlan {
  LayerSlicing slicing;
  int count = 0;               // layers: the most at any node
  std::vector<int> layers_at;  // per node, how many layers print there
  std::vector<double> depth;   // per node, the wound's depth (m, 0 outside it)

  // the nodes layer k (1..count) prints
  NodeMask region(int layer) const;
  // depth less region_level(k) at every node: positive on layer k's region
  std::vector<double> region_field(int layer) const;
  // the depth layer k's region is bounded by: the region is depth > this
  double region_level(int layer) const {
    return (count - layer + slicing.min_fraction) * slicing.height;
  }
  // how far under the reference layer k's nominal top lies (its slice's top)
  double top_depth(int layer) const { return (count - layer) * slicing.height; }
  // the bead the first `done` layers lay as planned, per node (m): a layer
  // height for each of them that prints there (what a planner that does not
  // rescan assumes the next layer is printed on)
  std::vector<double> planned_thickness(int done) const;
};

// the wound's depth at each node: the reference over the skin where it is
// above it (NaN on either side: 0)
std::vector<double> wound_depth(const std::vector<double>& reference,
                                const std::vector<double>& skin);

// Throws ppfc::Error for a height that is not positive and finite or a
// fraction outside [0, 1).
LayerPlan slice_layers(const std::vector<double>& depth, const LayerSlicing& slicing);

}  // namespace ppfc::app
