#include "run/layer_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/random.hpp"
#include "deposit/fill_error.hpp"
#include "metrics/polyline_distance.hpp"
#include "run/fill_floor.hpp"
#include "run/world.hpp"
#include "surface/skin.hpp"
#include "surface/surface_query.hpp"
#include "toolpath/polygons.hpp"

namespace ppfc::app {

namespace {

// the intact skin's heights under the surface's nodes: the same forearm
// without its wound; none for a skin from a mesh
std::vector<double> intact_heights(const World& w, const DepositedSurface& surface) {
  if (w.scenario.skin.source != SkinSource::generated) return {};
  SkinParams intact = w.scenario.skin;
  intact.wound_depth_mm = 0.0;
  const SurfaceQuery query(
      skin_mesh(intact, derive_seed(w.scenario.seed, 1)).transformed(skin_pose(w.scenario.skin)));
  return skin_heights_below(query, surface.grid());
}

// the nodes inside a region (skin frame xy: the planner's, which is the
// true skin's at rest, the calibration error being what moves the print)
NodeMask region_mask(const GridGeometry& g, const PrintRegion& region) {
  NodeMask mask(g.size(), 0);
  const AreaTest within(region.loops);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) mask[g.index(i, j)] = within.contains(g.node(i, j)) ? 1 : 0;
  }
  return mask;
}

// the top after layer l (0 first) of the `laid` layers: the top the next
// one began on, the final top after the last
const std::vector<double>& top_after(const BeadFeed& bead, std::size_t l, std::size_t laid) {
  return l + 1 < laid ? bead.top_before(static_cast<int>(l) + 1) : bead.surface().top();
}

// the nodes of the wound's bounding box and kFillMargin around it: the
// box's corner nodes (i0, j0) and (i1, j1)
struct NodeBox {
  int i0 = 0, j0 = 0, i1 = -1, j1 = -1;
};
constexpr double kFillMargin = 1e-3;  // m

NodeBox wound_box(const GridGeometry& g, const NodeMask& wound) {
  NodeBox b{g.nx, g.ny, -1, -1};
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (!wound[g.index(i, j)]) continue;
      b = {std::min(b.i0, i), std::min(b.j0, j), std::max(b.i1, i), std::max(b.j1, j)};
    }
  }
  const int m = static_cast<int>(std::lround(kFillMargin / g.spacing));
  return {std::max(0, b.i0 - m), std::max(0, b.j0 - m), std::min(g.nx - 1, b.i1 + m),
          std::min(g.ny - 1, b.j1 + m)};
}

// fill.csv's nodes over the box, and the section along the box's row
// through the wound's centre (its nodes' mean) with the top after each layer
FillMap fill_map(const BeadFeed& bead, int layers, const std::vector<double>& reference,
                 const NodeMask& wound) {
  const DepositedSurface& surface = bead.surface();
  const GridGeometry& g = surface.grid();
  const std::vector<double> error = fill_error_field(surface, reference, wound);
  const NodeBox b = wound_box(g, wound);
  FillMap f;
  f.spacing = g.spacing;
  double centre_j = 0.0;
  int count = 0;
  for (int j = b.j0; j <= b.j1; ++j) {
    for (int i = b.i0; i <= b.i1; ++i) {
      const std::size_t k = g.index(i, j);
      const Eigen::Vector2d xy = g.node(i, j);
      f.nodes.push_back(
          {xy.x(), xy.y(), surface.skin()[k], reference[k], surface.top()[k], error[k]});
      if (wound[k]) centre_j += j, ++count;
    }
  }
  if (count == 0) return f;
  const int j = static_cast<int>(std::lround(centre_j / count));
  FillSection& s = f.section;
  s.y = g.node(0, j).y();
  s.tops.resize(static_cast<std::size_t>(layers));
  for (int i = b.i0; i <= b.i1; ++i) {
    const std::size_t k = g.index(i, j);
    s.x.push_back(g.node(i, j).x());
    s.skin.push_back(surface.skin()[k]);
    s.intact.push_back(reference[k]);
    for (int l = 0; l < layers; ++l) {
      s.tops[static_cast<std::size_t>(l)].push_back(
          top_after(bead, static_cast<std::size_t>(l), static_cast<std::size_t>(layers))[k]);
    }
  }
  return f;
}

std::optional<FillMap> fill_outputs(const World& w, const BeadFeed& bead, int layers,
                                    RunMetrics& m) {
  if (w.scenario.path.region != RegionKind::wound) return std::nullopt;
  const DepositedSurface& surface = bead.surface();
  const std::vector<double> reference = intact_heights(w, surface);
  if (reference.empty()) return std::nullopt;
  NodeMask wound(surface.grid().size(), 0);
  for (std::size_t k = 0; k < wound.size(); ++k) {
    wound[k] = reference[k] - surface.skin()[k] > kWoundEdge ? 1 : 0;  // NaN: not the wound
  }
  const FillError e = fill_error(surface, reference, wound);
  m.fill_rms_error_mm = e.rms * 1e3;
  m.fill_max_error_mm = e.max * 1e3;
  m.fill_under_fraction = e.under_fraction;
  m.fill_over_fraction = e.over_fraction;
  m.fill_within_fraction = e.within_fraction;
  m.fill_volume_ratio = e.volume_ratio;
  if (w.region) {
    const std::vector<double> top = perfect_fill_top(w, surface);
    std::vector<double> thickness(top.size());
    for (std::size_t k = 0; k < top.size(); ++k) thickness[k] = top[k] - surface.skin()[k];
    const FillError floor =
        fill_error(surface.grid(), {surface.skin(), top, thickness}, reference, wound);
    m.fill_rms_floor_mm = floor.rms * 1e3;
    m.fill_within_floor = floor.within_fraction;
  }
  return fill_map(bead, layers, reference, wound);
}

// each layer's extruding rows against their pieces' achievable paths: rms,
// max (mm) and the first and last row's time
void layer_tracking(const World& w, const std::vector<TraceRow>& trace,
                    std::vector<LayerRow>& rows) {
  const RegionPlan& r = *w.region;
  std::vector<std::unique_ptr<PolylineDistance>> pieces(static_cast<std::size_t>(r.pieces()));
  std::vector<double> sum2(rows.size(), 0.0);
  std::vector<int> count(rows.size(), 0);
  for (const TraceRow& row : trace) {
    if (!row.extruding) continue;
    const int piece = r.piece_of_segment(row.k_hat);
    const std::size_t layer = static_cast<std::size_t>(r.layer_of_piece(piece));
    if (layer >= rows.size()) continue;
    auto& d = pieces[static_cast<std::size_t>(piece)];
    if (!d) {
      d = std::make_unique<PolylineDistance>(
          w.achievable_tool_path.middleCols(r.first_point[piece], r.paths[piece].size()));
    }
    const double e = d->closest(row.p).distance * 1e3;
    sum2[layer] += e * e;
    rows[layer].tracking_max_mm = std::max(rows[layer].tracking_max_mm, e);
    if (count[layer]++ == 0) rows[layer].start_s = row.t;
    rows[layer].end_s = row.t;
  }
  for (std::size_t l = 0; l < rows.size(); ++l) {
    rows[l].tracking_rms_mm = count[l] > 0 ? std::sqrt(sum2[l] / count[l]) : 0.0;
  }
}

}  // namespace

LayerOutputs layer_outputs(const World& w, const BeadFeed& bead, const std::vector<TraceRow>& trace,
                           RunMetrics& m) {
  const DepositedSurface& surface = bead.surface();
  LayerOutputs out;
  const int laid = w.region ? std::min(w.region->layers, bead.layer() + 1) : 1;
  out.fill = fill_outputs(w, bead, laid, m);
  if (!w.region) return out;
  const RegionPlan& r = *w.region;
  const double target = w.config.layers.height;
  std::vector<LayerRow>& rows = out.rows;
  rows.resize(static_cast<std::size_t>(laid));
  for (std::size_t l = 0; l < rows.size(); ++l) {
    LayerRow& row = rows[l];
    row.layer = static_cast<int>(l) + 1;
    row.target_mm = target * 1e3;
    const std::vector<double>& after = top_after(bead, l, rows.size());
    const NodeMask mask = region_mask(surface.grid(), r.layer_regions[l]);
    const LayerOutcome o = layer_outcome(bead.top_before(static_cast<int>(l)), after, mask, target);
    row.thickness_mean_mm = o.thickness_mean * 1e3;
    row.thickness_rms_error_mm = o.thickness_rms_error * 1e3;
    row.coverage = o.coverage;
    row.nodes = o.nodes;
  }
  layer_tracking(w, trace, rows);
  return out;
}

}  // namespace ppfc::app
