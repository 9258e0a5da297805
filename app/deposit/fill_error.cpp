#include "deposit/fill_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

void require_sizes(const GridGeometry& g, const std::vector<double>& reference,
                   const NodeMask& region, const char* what) {
  if (reference.size() != g.size() || region.size() != g.size()) {
    throw Error(std::string(what) +
                ": the reference and the region need one value per grid node (" +
                std::to_string(g.size()) + "), got " + std::to_string(reference.size()) + " and " +
                std::to_string(region.size()));
  }
}

// the error at node (i, j) along the reference's normal, and the factor
// 1 / cos(slope) its area is stretched by; NaN where either height is missing
double node_error(const GridGeometry& g, const std::vector<double>& reference,
                  const std::vector<double>& top, int i, int j, double& stretch) {
  const std::size_t k = g.index(i, j);
  const double sx = node_slope(g, reference, i, j, 1, 0);
  const double sy = node_slope(g, reference, i, j, 0, 1);
  stretch = std::sqrt(1.0 + sx * sx + sy * sy);
  return (top[k] - reference[k]) / stretch;
}

}  // namespace

FillError fill_error(const GridGeometry& g, const FillHeights& f,
                     const std::vector<double>& reference, const NodeMask& region,
                     const FillTolerances& tol) {
  require_sizes(g, reference, region, "fill_error");
  if (f.skin.size() != g.size() || f.top.size() != g.size() || f.bead.size() != g.size()) {
    throw Error("fill_error: the skin, the top and the bead need one value per grid node (" +
                std::to_string(g.size()) + ")");
  }
  FillError out;
  double squares = 0.0, under = 0.0, over = 0.0, within = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.index(i, j);
      if (!region[k] || !std::isfinite(reference[k]) || !std::isfinite(f.top[k])) continue;
      double stretch = 1.0;
      const double e = node_error(g, reference, f.top, i, j, stretch);
      const double area = g.node_area() * stretch;
      out.area += area;
      squares += e * e * area;
      if (std::abs(e) > out.max) {
        out.max = std::abs(e);
        out.max_at = g.node(i, j);
      }
      if (e < -tol.band) under += area;
      if (e > tol.band) over += area;
      if (std::abs(e) <= tol.within) within += area;
      out.deposited_volume += f.bead[k] * g.node_area();
      out.wound_volume += std::max(0.0, reference[k] - f.skin[k]) * g.node_area();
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

FillError fill_error(const DepositedSurface& surface, const std::vector<double>& reference,
                     const NodeMask& region, const FillTolerances& tol) {
  return fill_error(surface.grid(), {surface.skin(), surface.top(), surface.bead()}, reference,
                    region, tol);
}

std::vector<double> fill_error_field(const DepositedSurface& surface,
                                     const std::vector<double>& reference, const NodeMask& region) {
  const GridGeometry& g = surface.grid();
  require_sizes(g, reference, region, "fill_error_field");
  std::vector<double> out(g.size(), std::nan(""));
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.index(i, j);
      double stretch = 1.0;
      if (region[k]) out[k] = node_error(g, reference, surface.top(), i, j, stretch);
    }
  }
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
