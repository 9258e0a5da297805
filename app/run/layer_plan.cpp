#include "run/layer_plan.hpp"

#include <algorithm>
#include <cmath>

#include "deposit/layers.hpp"
#include "ppfc/error.hpp"
#include "toolpath/grid_contour.hpp"

namespace ppfc::app {

namespace {

// the bilinear value of node values at xy on g (0 outside it)
double bilinear(const Grid2& g, const std::vector<double>& v, const Eigen::Vector2d& xy) {
  const Eigen::Vector2d u = (xy - g.origin) / g.spacing;
  const int i = static_cast<int>(std::floor(u.x())), j = static_cast<int>(std::floor(u.y()));
  if (i < 0 || j < 0 || i + 1 >= g.nx || j + 1 >= g.ny) return 0.0;
  const double a = u.x() - i, b = u.y() - j;
  return (1 - a) * (1 - b) * v[g.index(i, j)] + a * (1 - b) * v[g.index(i + 1, j)] +
         (1 - a) * b * v[g.index(i, j + 1)] + a * b * v[g.index(i + 1, j + 1)];
}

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

// the bead planned under every point of a layer's pieces, which
// RegionPlan::planned_bead records (the points stay on the skin)
void record_bead(const ToolpathPiece& piece, const Grid2& g, const std::vector<double>& planned,
                 std::vector<double>& planned_bead) {
  for (Eigen::Index c = 0; c < piece.points.cols(); ++c) {
    planned_bead.push_back(planned.empty() ? 0.0
                                           : bilinear(g, planned, piece.points.col(c).head<2>()));
  }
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
  const LayerPlan slices = slice_layers(depth, {layer_thickness(s), 0.5});
  Toolpath path;
  out.planned_bead.clear();
  out.layer_regions.clear();
  int layer = 0;
  for (int k = 1; k <= slices.count; ++k) {
    const std::optional<PrintRegion> region = region_of(wound.grid, slices.region_field(k));
    if (!region) continue;
    InfillPlan plan = plan_infill(*region, chart, infill);
    const std::vector<double> planned = slices.planned_thickness(k - 1);
    for (ToolpathPiece& piece : plan.path.pieces) {
      piece.layer = layer;
      record_bead(piece, wound.grid, planned, out.planned_bead);
      path.pieces.push_back(std::move(piece));
    }
    out.levels = std::move(plan.levels);  // the top layer's, the widest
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
