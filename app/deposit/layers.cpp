#include "deposit/layers.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc::app {

NodeMask LayerPlan::region(int layer) const {
  NodeMask out(layers_at.size(), 0);
  const int needed = count - layer + 1;
  if (layer < 1 || layer > count) return out;
  for (std::size_t k = 0; k < layers_at.size(); ++k) out[k] = layers_at[k] >= needed ? 1 : 0;
  return out;
}

std::vector<double> LayerPlan::region_field(int layer) const {
  std::vector<double> out(depth.size());
  const double level = region_level(layer);
  for (std::size_t k = 0; k < depth.size(); ++k) out[k] = depth[k] - level;
  return out;
}

std::vector<double> LayerPlan::planned_thickness(int done) const {
  std::vector<double> out(layers_at.size(), 0.0);
  const int d = std::clamp(done, 0, count);
  // a node of n layers prints layers count - n + 1 .. count
  for (std::size_t k = 0; k < layers_at.size(); ++k) {
    out[k] = std::max(0, d - (count - layers_at[k])) * slicing.height;
  }
  return out;
}

std::vector<double> wound_depth(const std::vector<double>& reference,
                                const std::vector<double>& skin) {
  if (reference.size() != skin.size()) {
    throw Error("wound_depth: " + std::to_string(reference.size()) + " reference heights for " +
                std::to_string(skin.size()) + " skin heights");
  }
  std::vector<double> out(skin.size(), 0.0);
  for (std::size_t k = 0; k < skin.size(); ++k) {
    const double d = reference[k] - skin[k];
    if (std::isfinite(d) && d > 0.0) out[k] = d;
  }
  return out;
}

LayerPlan slice_layers(const std::vector<double>& depth, const LayerSlicing& slicing) {
  if (!std::isfinite(slicing.height) || slicing.height <= 0.0) {
    std::ostringstream s;
    s << "layers: the layer height must be positive and finite, got " << slicing.height << " m";
    throw Error(s.str());
  }
  if (!(slicing.min_fraction >= 0.0 && slicing.min_fraction < 1.0)) {
    std::ostringstream s;
    s << "layers: min_fraction must lie in [0, 1), got " << slicing.min_fraction;
    throw Error(s.str());
  }
  LayerPlan plan;
  plan.slicing = slicing;
  plan.depth = depth;
  plan.layers_at.assign(depth.size(), 0);
  for (std::size_t k = 0; k < depth.size(); ++k) {
    const double d = depth[k];
    if (!(d > 0.0)) continue;
    const double n = std::ceil(d / slicing.height - slicing.min_fraction);
    plan.layers_at[k] = n > 0.0 ? static_cast<int>(n) : 0;
    plan.count = std::max(plan.count, plan.layers_at[k]);
  }
  return plan;
}

}  // namespace ppfc::app
