#include "deposit/fill_error.hpp"

#include <algorithm>
#include <cmath>

#include "ppfc/error.hpp"

namespace ppfc::app {

FillError fill_error(const DepositedSurface& surface, const std::vector<double>& reference,
                     const NodeMask& region, const FillTolerances& tol) {
  const GridGeometry& g = surface.grid();
  if (reference.size() != g.size() || region.size() != g.size()) {
    throw Error("fill_error: the reference and the region need one value per grid node (" +
                std::to_string(g.size()) + "), got " + std::to_string(reference.size()) + " and " +
                std::to_string(region.size()));
  }
  FillError out;
  double squares = 0.0, under = 0.0, over = 0.0, within = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.index(i, j);
      const double ref = reference[k], top = surface.top()[k];
      if (!region[k] || !std::isfinite(ref) || !std::isfinite(top)) continue;
      const double sx = node_slope(g, reference, i, j, 1, 0);
      const double sy = node_slope(g, reference, i, j, 0, 1);
      const double stretch = std::sqrt(1.0 + sx * sx + sy * sy);  // 1 / cos(slope)
      const double area = g.node_area() * stretch;
      const double e = (top - ref) / stretch;
      out.area += area;
      squares += e * e * area;
      if (std::abs(e) > out.max) {
        out.max = std::abs(e);
        out.max_at = g.node(i, j);
      }
      if (e < -tol.band) under += area;
      if (e > tol.band) over += area;
      if (std::abs(e) <= tol.within) within += area;
      out.deposited_volume += surface.bead()[k] * g.node_area();
      out.wound_volume += std::max(0.0, ref - surface.skin()[k]) * g.node_area();
    }
  }
  if (out.area <= 0.0) return FillError{};
  out.rms = std::sqrt(squares / out.area);
  out.under_fraction = under / out.area;
  out.over_fraction = over / out.area;
  out.within_fraction = within / out.area;
  out.volume_ratio = out.wound_volume > 0.0 ? out.deposited_volume / out.wound_volume : 0.0;
  return out;
}

LayerOutcome layer_outcome(const DepositedSurface& surface, const std::vector<double>& top_before,
                           const NodeMask& region, double target) {
  return layer_outcome(top_before, surface.top(), region, target);
}

LayerOutcome layer_outcome(const std::vector<double>& top_before, const std::vector<double>& top,
                           const NodeMask& region, double target) {
  if (top_before.size() != top.size() || region.size() != top.size()) {
    throw Error("layer_outcome: the top before and the region need one value per grid node (" +
                std::to_string(top.size()) + "), got " + std::to_string(top_before.size()) +
                " and " + std::to_string(region.size()));
  }
  LayerOutcome out;
  double sum = 0.0, squares = 0.0;
  int covered = 0;
  for (std::size_t k = 0; k < top.size(); ++k) {
    const double added = top[k] - top_before[k];
    if (!region[k] || !std::isfinite(added)) continue;
    ++out.nodes;
    sum += added;
    squares += (added - target) * (added - target);
    covered += added > 0.5 * target;
  }
  if (out.nodes == 0) return out;
  out.thickness_mean = sum / out.nodes;
  out.thickness_rms_error = std::sqrt(squares / out.nodes);
  out.coverage = static_cast<double>(covered) / out.nodes;
  return out;
}

}  // namespace ppfc::app
