#include "run/layer_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/random.hpp"
#include "deposit/fill_error.hpp"
#include "metrics/polyline_distance.hpp"
#include "run/world.hpp"
#include "surface/skin.hpp"
#include "surface/surface_query.hpp"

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
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) mask[g.index(i, j)] = region.contains(g.node(i, j)) ? 1 : 0;
  }
  return mask;
}

void fill_metrics(const World& w, const DepositedSurface& surface, RunMetrics& m) {
  if (w.scenario.path.region != RegionKind::wound) return;
  const std::vector<double> reference = intact_heights(w, surface);
  if (reference.empty()) return;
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

std::vector<LayerRow> layer_outputs(const World& w, const BeadFeed& bead,
                                    const std::vector<TraceRow>& trace, RunMetrics& m) {
  const DepositedSurface& surface = bead.surface();
  fill_metrics(w, surface, m);
  if (!w.region) return {};
  const RegionPlan& r = *w.region;
  const double target = w.config.layers.height;
  std::vector<LayerRow> rows(static_cast<std::size_t>(std::min(r.layers, bead.layer() + 1)));
  for (std::size_t l = 0; l < rows.size(); ++l) {
    LayerRow& row = rows[l];
    row.layer = static_cast<int>(l) + 1;
    row.target_mm = target * 1e3;
    const std::vector<double>& after =
        l + 1 < rows.size() ? bead.top_before(static_cast<int>(l) + 1) : surface.top();
    const NodeMask mask = region_mask(surface.grid(), r.layer_regions[l]);
    const LayerOutcome o = layer_outcome(bead.top_before(static_cast<int>(l)), after, mask, target);
    row.thickness_mean_mm = o.thickness_mean * 1e3;
    row.thickness_rms_error_mm = o.thickness_rms_error * 1e3;
    row.coverage = o.coverage;
    row.nodes = o.nodes;
  }
  layer_tracking(w, trace, rows);
  return rows;
}

}  // namespace ppfc::app
