#include "run/layer_plan.hpp"

#include <algorithm>
#include <cmath>

#include "deposit/layers.hpp"
#include "ppfc/error.hpp"
#include "toolpath/grid_contour.hpp"

namespace ppfc::app {

namespace {

// the zero contour of f around its largest loop and the holes inside it;
// none when f is nowhere positive
std::optional<PrintRegion> region_of(const Grid2& g, const std::vector<double>& f) {
  if (std::none_of(f.begin(), f.end(), [](double x) { return x > 0.0; })) return std::nullopt;
  Eigen::VectorXd field(static_cast<Eigen::Index>(f.size()));
  for (std::size_t k = 0; k < f.size(); ++k) field(static_cast<Eigen::Index>(k)) = f[k];
  Polygons loops = grid_contours(g, field);
  if (loops.empty()) return std::nullopt;
  std::sort(loops.begin(), loops.end(), [](const Polyline2& a, const Polyline2& b) {
    return std::abs(signed_area(a)) > std::abs(signed_area(b));
  });
  Polygons kept = {loops[0]};
  for (std::size_t i = 1; i < loops.size(); ++i) {
    if (loops[i].cols() >= 3 && inside({loops[0]}, loops[i].col(0))) kept.push_back(loops[i]);
  }
  return make_region(kept, "layers.fill flush");
}

}  // namespace

double layer_thickness(const Scenario& s) {
  constexpr double kMm = 1e-3;
  return (s.layers.height_mm > 0.0 ? s.layers.height_mm : s.layer_height.target_mm) * kMm;
}

void repeat_layers(const Scenario& s, const SkinChart& chart, const InfillSettings& infill,
                   RegionPlan& out) {
  const int count = s.layers.count;
  const double height = layer_thickness(s);
  if (count <= 1 || s.layers.fill != LayerFill::none) return;
  const std::vector<ToolpathPiece> first = out.toolpath.pieces;
  for (int k = 1; k < count; ++k) {
    for (ToolpathPiece piece : first) {
      piece.layer = k;
      piece.points += k * height * piece.normals;
      out.toolpath.pieces.push_back(std::move(piece));
    }
  }
  add_travel(out.toolpath, chart, infill.travel_clearance, infill.point_spacing);
  out.layers = count;
  for (const ToolpathPiece& piece : out.toolpath.pieces) {
    out.planned_bead.insert(out.planned_bead.end(), static_cast<std::size_t>(piece.points.cols()),
                            piece.layer * height);
  }
  out.layer_regions.assign(static_cast<std::size_t>(count), *out.region);
}

void flush_layers(const Scenario& s, const SkinChart& chart, const InfillSettings& infill,
                  const FoundWound& wound, RegionPlan& out) {
  const std::vector<double> depth(wound.depth.data(), wound.depth.data() + wound.depth.size());
  const double height = layer_thickness(s);
  const LayerPlan slices = slice_layers(depth, {height, 0.5});
  Toolpath path;
  out.planned_bead.clear();
  out.layer_regions.clear();
  int layer = 0;
  // the widest first: the printed layer j (0 first) is the slicing's
  // count - j, where the wound is deeper than (j + 1/2) layers
  for (int k = slices.count; k >= 1; --k) {
    const std::optional<PrintRegion> region = region_of(wound.grid, slices.region_field(k));
    if (!region) continue;
    InfillPlan plan = plan_infill(*region, chart, infill);
    if (layer == 0) out.levels = std::move(plan.levels);  // the first layer's, the widest
    for (ToolpathPiece& piece : plan.path.pieces) {
      piece.layer = layer;
      // every layer printed before holds this one's region: j layers under it
      out.planned_bead.insert(out.planned_bead.end(), static_cast<std::size_t>(piece.points.cols()),
                              layer * height);
      path.pieces.push_back(std::move(piece));
    }
    out.layer_regions.push_back(*region);
    ++layer;
  }
  if (path.pieces.empty()) {
    throw Error(s.source_file +
                ": layers.fill flush: the wound is nowhere deeper than half a layer");
  }
  add_travel(path, chart, infill.travel_clearance, infill.point_spacing);
  out.toolpath = std::move(path);
  out.layers = layer;
}

}  // namespace ppfc::app
