// A wound sliced into layers against its analytic depth (a bowl gets more
// layers at its centre than at its edge, each layer's edge on the analytic
// circle), and the fill error of analytic surfaces against their closed
// forms.

#include <gtest/gtest.h>

#include <cmath>

#include "deposit/fill_error.hpp"
#include "deposit/layers.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

constexpr double kMm = 1e-3;

// the generated forearm's wound: D (1 - r^2 / R^2)^3 inside r < R (surface/skin.hpp)
struct Bowl {
  double depth = 1.0 * kMm, radius = 12.0 * kMm;
  double at(const Eigen::Vector2d& xy) const {
    const double q = 1.0 - xy.squaredNorm() / (radius * radius);
    return q > 0.0 ? depth * q * q * q : 0.0;
  }
  // the radius where the depth is d
  double radius_at(double d) const { return radius * std::sqrt(1.0 - std::cbrt(d / depth)); }
};

GridGeometry bowl_grid(double spacing = 0.1 * kMm) {
  return grid_over(Eigen::Isometry3d::Identity(), Eigen::Vector2d(-14, -14) * kMm,
                   Eigen::Vector2d(14, 14) * kMm, spacing);
}

// slice by slice: slice s holds min(h, d - (s - 1) h) of the depth, printed when over f h
int layers_by_slices(double d, double h, double f) {
  int n = 0;
  for (int s = 1; d - (s - 1) * h > 0.0; ++s) {
    if (std::min(h, d - (s - 1) * h) > f * h) ++n;
  }
  return n;
}

TEST(Layers, ABowlGetsMoreLayersAtItsCentreThanAtItsEdge) {
  const Bowl bowl;
  const GridGeometry grid = bowl_grid();
  const std::vector<double> depth = sample_nodes(grid, [&](auto& xy) { return bowl.at(xy); });
  const LayerSlicing slicing{0.2 * kMm, 0.5};
  const LayerPlan plan = slice_layers(depth, slicing);
  EXPECT_EQ(plan.count, 5);  // round(1.0 / 0.2)
  const auto count_at = [&](double x, double y) {
    GridCell c;
    grid.locate({x, y}, c);
    return plan.layers_at[grid.index(c.i, c.j)];
  };
  EXPECT_EQ(count_at(0.0, 0.0), 5);
  EXPECT_EQ(count_at(8 * kMm, 0.0), 1);  // 0.17 mm deep
  EXPECT_EQ(count_at(13 * kMm, 0.0), 0);
  // every node against its slices
  for (std::size_t k = 0; k < depth.size(); ++k) {
    ASSERT_EQ(plan.layers_at[k], layers_by_slices(depth[k], slicing.height, slicing.min_fraction))
        << "node " << k << ", " << depth[k] << " m deep";
  }
  // layer k's region is the disc where the depth is over (count - k + 1/2) h
  for (int layer = 1; layer <= plan.count; ++layer) {
    const NodeMask region = plan.region(layer);
    double area = 0.0;
    for (std::uint8_t in : region) area += in * grid.node_area();
    const double r = bowl.radius_at(plan.region_level(layer));
    EXPECT_NEAR(area, M_PI * r * r, 2 * M_PI * r * grid.spacing) << "layer " << layer;
  }
  EXPECT_NEAR(plan.region_level(1), 0.9 * kMm, 1e-15);
  EXPECT_NEAR(plan.top_depth(1), 0.8 * kMm, 1e-15);
  EXPECT_EQ(plan.top_depth(plan.count), 0.0);
}

TEST(Layers, ALayersFieldCrossesZeroOnTheBowlsCircleAtItsLevel) {
  const Bowl bowl;
  const GridGeometry grid = bowl_grid();
  const std::vector<double> depth = sample_nodes(grid, [&](auto& xy) { return bowl.at(xy); });
  const LayerPlan plan = slice_layers(depth, {0.2 * kMm, 0.5});
  for (int layer = 1; layer <= plan.count; ++layer) {
    const std::vector<double> field = plan.region_field(layer);
    const NodeMask region = plan.region(layer);
    for (std::size_t k = 0; k < field.size(); ++k) {
      ASSERT_EQ(field[k] > 0.0, region[k] == 1) << "layer " << layer << ", node " << k;
    }
    // along the row through the centre, the zero crossing between two nodes
    // (by linear interpolation, as a contour places it) at the analytic radius
    const double r = bowl.radius_at(plan.region_level(layer));
    const int j = grid.ny / 2;
    int crossings = 0;
    for (int i = grid.nx / 2; i + 1 < grid.nx; ++i) {
      const double a = field[grid.index(i, j)], b = field[grid.index(i + 1, j)];
      if ((a > 0.0) == (b > 0.0)) continue;
      const double x = grid.node(i, j).x() + a / (a - b) * grid.spacing;
      EXPECT_NEAR(x, r, 0.005 * kMm) << "layer " << layer;
      ++crossings;
    }
    EXPECT_EQ(crossings, 1) << "layer " << layer;
  }
}

TEST(Layers, ThePlannedBeadIsTheLayersDoneSoFar) {
  const Bowl bowl;
  const GridGeometry grid = bowl_grid(0.2 * kMm);
  const std::vector<double> depth = sample_nodes(grid, [&](auto& xy) { return bowl.at(xy); });
  const double h = 0.2 * kMm;
  const LayerPlan plan = slice_layers(depth, {h, 0.5});
  // layer by layer, from the regions: h wherever each layer done prints
  std::vector<double> summed(depth.size(), 0.0);
  for (int done = 0; done <= plan.count; ++done) {
    if (done > 0) {
      const NodeMask region = plan.region(done);
      for (std::size_t k = 0; k < summed.size(); ++k) summed[k] += region[k] * h;
    }
    const std::vector<double> planned = plan.planned_thickness(done);
    for (std::size_t k = 0; k < summed.size(); ++k) {
      ASSERT_NEAR(planned[k], summed[k], 1e-15) << done << " layers done, node " << k;
    }
  }
  // all done: each node's count of layers, which ends within half a layer of the reference
  const std::vector<double> all = plan.planned_thickness(plan.count);
  for (std::size_t k = 0; k < all.size(); ++k) {
    ASSERT_LE(std::abs(all[k] - depth[k]), 0.5 * h + 1e-15) << "node " << k;
  }
}

TEST(Layers, ALayersOutcomeAgainstWhatWasLaid) {
  const GridGeometry grid = bowl_grid(0.2 * kMm);
  DepositedSurface s(grid, std::vector<double>(grid.size(), 0.0));
  const std::vector<double> before = s.top();
  const double h = 0.2 * kMm;
  // a square of 49 x 49 nodes, its 24 left columns laid h thick, the other 25 a quarter of that
  NodeMask square(grid.size(), 0);
  std::vector<double> bead(grid.size(), 0.0);
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const Eigen::Vector2d xy = grid.node(i, j);
      if (std::abs(xy.x()) > 4.9 * kMm || std::abs(xy.y()) > 4.9 * kMm) continue;
      square[grid.index(i, j)] = 1;
      bead[grid.index(i, j)] = xy.x() < -0.1 * kMm ? h : 0.25 * h;
    }
  }
  s.set_bead(bead);
  const LayerOutcome o = layer_outcome(s, before, square, h);
  EXPECT_EQ(o.nodes, 49 * 49);
  EXPECT_NEAR(o.thickness_mean, (24 * h + 25 * 0.25 * h) / 49, 1e-15);
  EXPECT_NEAR(o.thickness_rms_error, std::sqrt(25 * 0.75 * 0.75 / 49.0) * h, 1e-15);
  EXPECT_NEAR(o.coverage, 24.0 / 49, 1e-12);
}

TEST(Layers, RefuseABadHeightOrFraction) {
  const std::vector<double> depth(4, 1e-3);
  EXPECT_THROW(slice_layers(depth, {0.0, 0.5}), Error);
  EXPECT_THROW(slice_layers(depth, {0.2e-3, 1.0}), Error);
  EXPECT_THROW(wound_depth(depth, std::vector<double>(3, 0.0)), Error);
}

// ------------------------------------------------------------ fill error

// the skin a flat-bottomed hollow D deep under a reference plane of slope
// `slope` along x, and a bead that ends at reference + c + a sin(2 pi x / L)
struct Analytic {
  double slope = 0.0, hollow = 1.0 * kMm, offset = 0.0, amplitude = 0.0, period = 4 * kMm;
};

FillError measure(const Analytic& s, double spacing = 0.02 * kMm) {
  // two whole periods along x, nodes [0, 8 mm)
  const GridGeometry grid = grid_over(Eigen::Isometry3d::Identity(), Eigen::Vector2d(-1, -1) * kMm,
                                      Eigen::Vector2d(9, 3) * kMm, spacing);
  const auto ref = [&](const Eigen::Vector2d& xy) { return s.slope * xy.x(); };
  const std::vector<double> reference = sample_nodes(grid, ref);
  DepositedSurface surface(grid, sample_nodes(grid, [&](auto& xy) { return ref(xy) - s.hollow; }));
  surface.set_bead(sample_nodes(grid, [&](const Eigen::Vector2d& xy) {
    return s.hollow + s.offset + s.amplitude * std::sin(2 * M_PI * xy.x() / s.period);
  }));
  NodeMask region(grid.size(), 0);
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const Eigen::Vector2d xy = grid.node(i, j);
      region[grid.index(i, j)] =
          xy.x() > -1e-9 && xy.x() < 8 * kMm - 1e-9 && xy.y() > -1e-9 && xy.y() < 2 * kMm - 1e-9;
    }
  }
  return fill_error(surface, reference, region);
}

// the part of a period where sin < s
double below(double s) { return (M_PI + 2 * std::asin(s)) / (2 * M_PI); }

TEST(FillError, AWavyTopAgainstItsClosedForm) {
  Analytic s;
  s.offset = 0.05 * kMm;
  s.amplitude = 0.2 * kMm;
  const FillError e = measure(s);
  const double spacing_share = 2.0 / 200;  // one node of a period's 200 either side of each edge
  EXPECT_NEAR(e.rms, std::sqrt(s.offset * s.offset + 0.5 * s.amplitude * s.amplitude), 1e-7);
  EXPECT_NEAR(e.max, s.offset + s.amplitude, 1e-9);
  // c + a sin < -0.1 mm: sin < -0.75; > 0.1 mm: sin > 0.25; within 0.15 mm: sin <= 0.5
  EXPECT_NEAR(e.under_fraction, below(-0.75), spacing_share);
  EXPECT_NEAR(e.over_fraction, 1.0 - below(0.25), spacing_share);
  EXPECT_NEAR(e.within_fraction, below(0.5), spacing_share);
  EXPECT_NEAR(e.volume_ratio, (s.hollow + s.offset) / s.hollow, 1e-9);
  EXPECT_NEAR(e.area, 8 * kMm * 2 * kMm, 1e-12);
}

TEST(FillError, ASlopedReferenceMeasuresAlongItsNormal) {
  Analytic s;
  s.slope = 0.3;
  s.offset = -0.12 * kMm;  // hollow by 0.12 mm measured upright
  const FillError e = measure(s);
  const double cosine = 1.0 / std::sqrt(1.0 + s.slope * s.slope);
  EXPECT_NEAR(e.rms, 0.12 * kMm * cosine, 1e-12);
  EXPECT_NEAR(e.max, 0.12 * kMm * cosine, 1e-12);
  EXPECT_NEAR(e.under_fraction, 1.0, 1e-12);  // 0.115 mm below along the normal
  EXPECT_EQ(e.over_fraction, 0.0);
  EXPECT_NEAR(e.within_fraction, 1.0, 1e-12);
  EXPECT_NEAR(e.area, 16 * kMm * kMm / cosine, 1e-12);
  EXPECT_NEAR(e.volume_ratio, (1.0 - 0.12), 1e-9);
}

}  // namespace
}  // namespace ppfc::app
