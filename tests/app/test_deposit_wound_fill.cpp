// The generated forearm's wound (1 mm deep, 12 mm radius) filled flush by an
// ideal nozzle: the wound's depth (the intact skin, the same forearm without
// its wound, over the skin) sliced into layers, each layer a raster of lines
// one bead apart over its region, the nozzle along the skin's normal one
// layer height over the layer below and extruding A v only inside the
// region. What the layered deposit can reach when the robot is perfect: the
// top within the bounds (fill rms <= 0.1 mm, volume 0.95-1.05, 95 %
// of the wound within +-0.15 mm), the volume the nozzle delivered in the
// field, and more layers at the centre than at the edge.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "deposit/deposited_surface.hpp"
#include "deposit/fill_error.hpp"
#include "deposit/layers.hpp"
#include "surface/skin.hpp"

namespace ppfc::app {
namespace {

constexpr double kMm = 1e-3;

struct IdealPrint {
  double height = 0.2 * kMm;       // layer height and the nozzle's gap over the layer below
  double bead_width = 0.8 * kMm;   // A = bead_width x height; lines this far apart
  double speed = 6e-3, dt = 0.01;  // m/s, s
  double delivered = 0.0;          // m^3: Q times the time it extruded
};

// the skin's unit normal (local) at xy, from the field's skin heights
Eigen::Vector3d skin_normal(const DepositedSurface& s, const Eigen::Vector2d& xy) {
  const double d = 0.05 * kMm;
  const auto z = [&](double u, double v) { return interpolate(s.grid(), s.skin(), {u, v}); };
  const double zx = (z(xy.x() + d, xy.y()) - z(xy.x() - d, xy.y())) / (2 * d);
  const double zy = (z(xy.x(), xy.y() + d) - z(xy.x(), xy.y() - d)) / (2 * d);
  return Eigen::Vector3d(-zx, -zy, 1.0).normalized();
}

// one layer: lines along x, extruding where the layer's region field is positive
void print_layer(DepositedSurface& s, const std::vector<double>& region, IdealPrint& p) {
  const GridGeometry& g = s.grid();
  const double flow = p.bead_width * p.height * p.speed;
  s.begin_layer();
  for (double y = -12.4 * kMm; y <= 12.4 * kMm; y += p.bead_width) {
    bool printing = false;
    for (double x = -12.5 * kMm; x <= 12.5 * kMm; x += p.speed * p.dt) {
      const Eigen::Vector2d xy(x, y);
      const bool inside = interpolate(g, region, xy) > 0.0;
      if (inside != printing) {
        if (inside) s.begin_stroke();
        if (!inside) s.end_stroke();
      }
      if (inside) {
        const Eigen::Vector3d n = skin_normal(s, xy);
        const Eigen::Vector3d on(x, y, s.top_height(xy, Top::layer_below));
        const double volume = printing ? flow * p.dt : 0.0;
        s.deposit(g.to_rest(on + p.height * n), g.frame.linear() * -n, volume);
        p.delivered += volume;
      }
      printing = inside;
    }
    if (printing) s.end_stroke();
  }
}

struct Filled {
  FillError error;
  std::vector<LayerOutcome> outcomes;
  int layers = 0, layers_at_edge = 0;
  double volume = 0.0, spilled = 0.0, delivered = 0.0;
};

Filled fill_wound(double height) {
  SkinParams skin;
  const Eigen::Isometry3d pose = skin_pose(skin);
  const SurfaceQuery wounded(generate_skin(skin, 1).transformed(pose));
  skin.wound_depth_mm = 0.0;
  const SurfaceQuery intact(generate_skin(skin, 1).transformed(pose));
  DepositConfig config;
  config.cell = 0.1 * kMm;
  DepositedSurface s = deposited_surface_over(wounded, pose, Eigen::Vector2d(-14, -14) * kMm,
                                              Eigen::Vector2d(14, 14) * kMm, config);
  const std::vector<double> reference = skin_heights_below(intact, s.grid());
  const std::vector<double> depth = wound_depth(reference, s.skin());
  const LayerPlan plan = slice_layers(depth, {height, 0.5});
  IdealPrint p;
  p.height = height;
  Filled f;
  for (int layer = 1; layer <= plan.count; ++layer) {
    const std::vector<double> before = s.top();
    print_layer(s, plan.region_field(layer), p);
    f.outcomes.push_back(layer_outcome(s, before, plan.region(layer), height));
  }
  NodeMask wound(depth.size(), 0);
  for (std::size_t k = 0; k < depth.size(); ++k) wound[k] = depth[k] > 0.0;
  f.error = fill_error(s, reference, wound);
  f.layers = plan.count;
  GridCell edge;
  s.grid().locate({8 * kMm, 0.0}, edge);
  f.layers_at_edge = plan.layers_at[s.grid().index(edge.i, edge.j)];
  f.volume = s.integrated_volume();
  f.spilled = s.spilled_volume();
  f.delivered = p.delivered;
  return f;
}

TEST(WoundFill, AnIdealNozzleFillsTheNominalWoundFlush) {
  const Filled f = fill_wound(0.2 * kMm);
  std::printf(
      "0.2 mm layers: %d layers (%d at r = 8 mm), fill rms %.4f mm, max %.4f mm, under %.4f, "
      "over %.4f, within 0.15 mm %.4f, volume ratio %.4f, delivered %.3f mm^3, in the field "
      "%.3f mm^3; the largest error at (%.2f, %.2f) mm\n",
      f.layers, f.layers_at_edge, f.error.rms / kMm, f.error.max / kMm, f.error.under_fraction,
      f.error.over_fraction, f.error.within_fraction, f.error.volume_ratio, f.delivered * 1e9,
      f.volume * 1e9, f.error.max_at.x() / kMm, f.error.max_at.y() / kMm);
  EXPECT_EQ(f.layers, 5);
  EXPECT_EQ(f.layers_at_edge, 1);
  EXPECT_NEAR(f.volume, f.delivered, 0.01 * f.delivered);
  EXPECT_EQ(f.spilled, 0.0);
  EXPECT_LE(f.error.rms, 0.1 * kMm);
  EXPECT_GE(f.error.volume_ratio, 0.95);
  EXPECT_LE(f.error.volume_ratio, 1.05);
  EXPECT_GE(f.error.within_fraction, 0.95);
  // each layer about a layer thick over its region, and nearly all of it
  // covered (the region's edge, which the lines cross, takes the rest)
  for (std::size_t k = 0; k < f.outcomes.size(); ++k) {
    const LayerOutcome& o = f.outcomes[k];
    std::printf("layer %zu: %d nodes, thickness %.4f mm (rms error %.4f mm), coverage %.4f\n",
                k + 1, o.nodes, o.thickness_mean / kMm, o.thickness_rms_error / kMm, o.coverage);
    EXPECT_GT(o.thickness_mean, 0.9 * 0.2 * kMm) << "layer " << k + 1;
    EXPECT_LT(o.thickness_mean, 1.05 * 0.2 * kMm) << "layer " << k + 1;
    EXPECT_LT(o.thickness_rms_error, 0.25 * 0.2 * kMm) << "layer " << k + 1;
    EXPECT_GE(o.coverage, 0.94) << "layer " << k + 1;
  }
}

}  // namespace
}  // namespace ppfc::app
