// The deposited surface against independent references: the volume the
// nozzle delivered (Q times the time it extruded, from the samples' times),
// the bead model's width (Q / v) / gap, a layer's top at the nozzle's plane,
// the gap inside and above the bead, the nozzle's contact with it, and the
// skin under a curved nozzle path.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "deposit/deposited_surface.hpp"
#include "deposit/skin_and_bead.hpp"
#include "deposit_test_support.hpp"
#include "ppfc/error.hpp"
#include "surface/skin.hpp"

namespace ppfc::app {
namespace {

using test::flat_skin;
using test::Nozzle;
using test::print_line;
using test::test_frame;

constexpr double kMm = 1e-3;

struct FlatWorld {
  Eigen::Isometry3d frame = test_frame();
  SurfaceQuery skin{flat_skin(frame, 20 * kMm)};
  GridGeometry grid =
      grid_over(frame, Eigen::Vector2d(-10, -10) * kMm, Eigen::Vector2d(10, 10) * kMm, 0.1 * kMm);
  DepositedSurface surface{grid, skin_heights_below(skin, grid)};
};

// a raster of lines along x, `spacing` apart, from y0 up
std::vector<double> print_raster(DepositedSurface& s, int lines, double spacing, double gap,
                                 double y0 = -2 * kMm, const Nozzle& n = {}) {
  double extruding = 0.0;  // s: each line's last sample time less its first
  for (int l = 0; l < lines; ++l) {
    const double y = y0 + l * spacing;
    const std::vector<double> t = print_line(s, {-4 * kMm, y}, {4 * kMm, y}, 0.0, gap, n);
    extruding += t.back() - t.front();
  }
  return {extruding};
}

TEST(DepositedSurface, KeepsTheVolumeTheNozzleDelivered) {
  FlatWorld w;
  const Nozzle n;
  const double extruding = print_raster(w.surface, 5, 0.8 * kMm, 0.8 * kMm)[0];
  const double delivered = n.flow * extruding;  // Q times the time the extruder ran
  EXPECT_NEAR(w.surface.integrated_volume(), delivered, 0.01 * delivered);
  EXPECT_NEAR(w.surface.volume(), w.surface.integrated_volume(), 1e-9 * delivered);
  EXPECT_EQ(w.surface.spilled_volume(), 0.0);
  EXPECT_EQ(w.surface.pending_volume(), 0.0);
}

TEST(DepositedSurface, KeepsTheVolumeUnderAWaveringGapAndSpeed) {
  FlatWorld w;
  const Nozzle n;
  const GridGeometry& g = w.grid;
  const Eigen::Vector3d down = -g.frame.linear().col(2);
  // a sinuous line whose gap and speed waver, the flow constant
  w.surface.begin_stroke();
  double t = 0.0, x = -5 * kMm;
  std::vector<double> times;
  while (x < 5 * kMm) {
    const double y = 2 * kMm * std::sin(x / (2 * kMm));
    const double gap = (0.8 + 0.25 * std::sin(2 * M_PI * t / 0.7)) * kMm;
    w.surface.deposit(g.to_rest(Eigen::Vector3d(x, y, gap)), down,
                      times.empty() ? 0.0 : n.flow * n.dt);
    times.push_back(t);
    x += n.speed * n.dt * (1.0 + 0.5 * std::sin(2 * M_PI * t / 0.45));
    t += n.dt;
  }
  w.surface.end_stroke();
  const double delivered = n.flow * (times.back() - times.front());
  EXPECT_NEAR(w.surface.integrated_volume(), delivered, 0.01 * delivered);
  EXPECT_EQ(w.surface.spilled_volume(), 0.0);
}

TEST(DepositedSurface, CountsWhatFindsNoRoomAsSpilled) {
  FlatWorld w;
  const Nozzle n;
  // a line that runs off the grid: what it lays beyond has nowhere to go
  const std::vector<double> t =
      print_line(w.surface, {6 * kMm, 0.0}, {14 * kMm, 0.0}, 0.0, 0.8 * kMm);
  const double delivered = n.flow * (t.back() - t.front());
  EXPECT_GT(w.surface.spilled_volume(), 0.3 * delivered);
  EXPECT_NEAR(w.surface.integrated_volume() + w.surface.spilled_volume(), delivered,
              1e-9 * delivered);
}

// across the line at its middle: the nodes thicker than half the gap
double measured_width(const DepositedSurface& s, double y_line, double gap) {
  const GridGeometry& g = s.grid();
  int filled = 0;
  const int i = g.nx / 2;
  for (int j = 0; j < g.ny; ++j) {
    if (std::abs(g.node(i, j).y() - y_line) < 3 * kMm && s.bead()[g.index(i, j)] > 0.5 * gap) {
      ++filled;
    }
  }
  return filled * g.spacing;
}

TEST(DepositedSurface, ABeadIsTheBeadModelsRectangle) {
  for (double gap : {0.8 * kMm, 0.5 * kMm, 1.1 * kMm}) {
    FlatWorld w;
    const Nozzle n;
    print_line(w.surface, {-4 * kMm, 0.0}, {4 * kMm, 0.0}, 0.0, gap);
    // run/runner.cpp's bead_samples: width = (Q / v) / gap
    const double width = n.flow / n.speed / gap;
    EXPECT_NEAR(measured_width(w.surface, 0.0, gap), width, 1.5 * w.grid.spacing) << gap;
    // the nozzle's plane: the bead is exactly the gap thick under the nozzle
    EXPECT_NEAR(w.surface.bead_thickness({0.0, 0.0}), gap, 1e-12) << gap;
  }
}

TEST(DepositedSurface, ARayOnAFlatLayerHitsAtTheLayersHeight) {
  FlatWorld w;
  const double h = 0.8 * kMm, spacing = 0.8 * kMm;  // the bead's width at this gap
  print_raster(w.surface, 6, spacing, h);
  const Eigen::Vector3d up = w.frame.linear().col(2);
  // straight down, at each line's middle
  for (int l = 0; l < 6; ++l) {
    const Eigen::Vector2d xy(0.3 * kMm * l - 1 * kMm, -2 * kMm + l * spacing);
    const Eigen::Vector3d origin = w.grid.to_rest(Eigen::Vector3d(xy.x(), xy.y(), 10 * kMm));
    const auto hit = skin_and_bead_ray(w.skin, w.surface, Top::current, origin, -up, 0.1);
    ASSERT_TRUE(hit) << l;
    EXPECT_TRUE(hit->on_bead);
    EXPECT_NEAR(hit->distance, 10 * kMm - h, 1e-12) << l;
  }
  // slanted 20 degrees, into the layer's middle
  const double tilt = 20.0 * M_PI / 180.0;
  const Eigen::Vector3d dir =
      w.frame.linear() * Eigen::Vector3d(std::sin(tilt), 0, -std::cos(tilt));
  const Eigen::Vector3d origin =
      w.grid.to_rest(Eigen::Vector3d(-(10 * kMm - h) * std::tan(tilt), 0.0, 10 * kMm));
  const auto slanted = w.surface.bead_ray(origin, dir, 0.1, Top::current);
  ASSERT_TRUE(slanted);
  EXPECT_NEAR(slanted->distance, (10 * kMm - h) / std::cos(tilt), 1e-12);
  EXPECT_NEAR((slanted->normal - up).norm(), 0.0, 1e-9);
  // the whole layer's middle is flat: its lines tile it
  double worst = 0.0;
  for (double x = -3e-3; x <= 3e-3; x += 0.037e-3) {
    for (double y = -1.6e-3; y <= 1.6e-3; y += 0.013e-3) {
      worst = std::max(worst, std::abs(w.surface.top_height({x, y}) - h));
    }
  }
  EXPECT_LT(worst, 1e-9 * h);
  // off the layer the skin's own ray is the answer, bit for bit
  const Eigen::Vector3d bare = w.grid.to_rest(Eigen::Vector3d(0.0, 7 * kMm, 10 * kMm));
  const auto skin_only = w.skin.ray(bare, -up, 0.1);
  const auto both = skin_and_bead_ray(w.skin, w.surface, Top::current, bare, -up, 0.1);
  ASSERT_TRUE(skin_only && both);
  EXPECT_FALSE(both->on_bead);
  EXPECT_EQ(both->distance, skin_only->distance);
}

TEST(DepositedSurface, LinesAtAnAngleToTheGridTileAFlatLayer) {
  for (double degrees : {7.0, 30.0, 45.0}) {
    FlatWorld w;
    const double h = 0.8 * kMm, a = degrees * M_PI / 180.0;
    const Eigen::Vector2d along(std::cos(a), std::sin(a)), across(-along.y(), along.x());
    for (int l = 0; l < 8; ++l) {
      const Eigen::Vector2d centre = (l - 3.5) * 0.8 * kMm * across;
      print_line(w.surface, centre - 5 * kMm * along, centre + 5 * kMm * along, 0.0, h);
    }
    double worst = 0.0, squares = 0.0;
    int n = 0;
    for (double s = -3e-3; s <= 3e-3; s += 0.013e-3) {
      for (double t = -2e-3; t <= 2e-3; t += 0.017e-3, ++n) {
        const double e = w.surface.top_height(s * along + t * across) - h;
        worst = std::max(worst, std::abs(e));
        squares += e * e;
      }
    }
    EXPECT_LT(worst, 0.01 * h) << degrees << " deg";
    EXPECT_LT(std::sqrt(squares / n), 0.001 * h) << degrees << " deg";
  }
}

TEST(DepositedSurface, TheGapIsNegativeInsideTheBead) {
  FlatWorld w;
  const double h = 0.8 * kMm;
  print_raster(w.surface, 5, 0.8 * kMm, h);
  w.surface.begin_layer();  // layer 2 is laid on it
  const Eigen::Vector3d down = -w.frame.linear().col(2);
  const auto at = [&](double y, double z) { return w.grid.to_rest(Eigen::Vector3d(0.0, y, z)); };
  // in the layer, above it, in the skin under it, and over bare skin
  EXPECT_NEAR(skin_and_bead_gap(w.skin, w.surface, Top::layer_below, at(0.0, 0.3 * kMm), down),
              -0.5 * kMm, 1e-12);
  EXPECT_NEAR(skin_and_bead_gap(w.skin, w.surface, Top::layer_below, at(0.0, 1.5 * kMm), down),
              0.7 * kMm, 1e-12);
  EXPECT_NEAR(skin_and_bead_gap(w.skin, w.surface, Top::layer_below, at(0.0, -0.2 * kMm), down),
              -1.0 * kMm, 1e-12);
  const Eigen::Vector3d bare = at(8 * kMm, 0.5 * kMm);
  EXPECT_EQ(skin_and_bead_gap(w.skin, w.surface, Top::layer_below, bare, down),
            w.skin.ray(bare, down, 1.0)->distance);
}

TEST(DepositedSurface, TheNozzleTouchesTheBeadWithinItsRadius) {
  FlatWorld w;
  const double h = 0.8 * kMm, radius = 0.2 * kMm;
  print_raster(w.surface, 5, 0.8 * kMm, h);
  w.surface.begin_layer();  // layer 2 is laid on it
  const auto at = [&](double y, double z) { return w.grid.to_rest(Eigen::Vector3d(0.0, y, z)); };
  const NozzleContact clear =
      nozzle_contact(w.skin, w.surface, Top::layer_below, at(0.0, h + 0.3 * kMm), radius);
  EXPECT_FALSE(clear.touching);
  EXPECT_NEAR(clear.clearance, 0.1 * kMm, 1e-12);  // the flat top's exact distance less the radius
  EXPECT_TRUE(
      nozzle_contact(w.skin, w.surface, Top::layer_below, at(0.0, h + 0.1 * kMm), radius).touching);
  EXPECT_TRUE(
      nozzle_contact(w.skin, w.surface, Top::layer_below, at(0.0, 0.5 * kMm), radius).touching);
  // beside the layer, at the bead's edge height: the edge's wall is within reach
  const double edge = -2 * kMm - 0.4 * kMm;
  EXPECT_TRUE(
      nozzle_contact(w.skin, w.surface, Top::layer_below, at(edge - 0.15 * kMm, 0.5 * kMm), radius)
          .touching);
  // over bare skin: the skin's own answer
  const NozzleContact bare =
      nozzle_contact(w.skin, w.surface, Top::layer_below, at(8 * kMm, 0.5 * kMm), radius);
  EXPECT_FALSE(bare.touching);
  EXPECT_NEAR(bare.clearance, 0.3 * kMm, 1e-12);
}

TEST(DepositedSurface, TheBeadsClearanceNeverExceedsTheDistanceToItsTop) {
  FlatWorld w;
  print_raster(w.surface, 3, 1.0 * kMm, 0.8 * kMm);
  // the distance to a dense sampling of the top (which is at least the exact one)
  const auto sampled = [&](const Eigen::Vector3d& q) {
    double best = 1.0;
    for (double x = q.x() - 1.5e-3; x <= q.x() + 1.5e-3; x += 0.01e-3) {
      for (double y = q.y() - 1.5e-3; y <= q.y() + 1.5e-3; y += 0.01e-3) {
        if (!(w.surface.bead_thickness({x, y}) > 0.0)) continue;
        best = std::min(best, (q - Eigen::Vector3d(x, y, w.surface.top_height({x, y}))).norm());
      }
    }
    return best;
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-4.5e-3, 4.5e-3), y(-3.5e-3, 1.5e-3), z(0.85e-3, 2e-3);
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector3d q(x(rng), y(rng), z(rng));
    const double bound = w.surface.bead_clearance(w.grid.to_rest(q), 1.5e-3, Top::current);
    const double distance = sampled(q);
    EXPECT_LE(bound, distance + 1e-12) << "seed 7, point " << k;
    EXPECT_GT(bound, distance - 0.15e-3) << "seed 7, point " << k;  // within about a cell
  }
}

TEST(DepositedSurface, OnACurvedSkinTheBeadTopIsTheTippedNozzlesPlane) {
  SkinParams section;
  section.bumps = 0;
  section.wound_depth_mm = 0.0;
  const Eigen::Isometry3d frame = skin_pose(section);
  const SurfaceQuery skin(generate_skin(section, 1).transformed(frame));
  const GridGeometry grid =
      grid_over(frame, Eigen::Vector2d(-8, 2) * kMm, Eigen::Vector2d(8, 16) * kMm, 0.1 * kMm);
  DepositedSurface surface(grid, skin_heights_below(skin, grid));
  // the skin under the grid: the ellipse z = b sqrt(1 - y^2 / a^2), within the mesh's chord error
  const double a = section.semi_axis_y_mm * kMm, b = section.semi_axis_z_mm * kMm;
  for (int j = 0; j < grid.ny; j += 7) {
    const double y = grid.node(0, j).y();
    EXPECT_NEAR(surface.skin()[grid.index(grid.nx / 2, j)], b * std::sqrt(1 - y * y / (a * a)),
                10e-6);
  }
  // a line along x at y = 9 mm, the nozzle along the inward normal at 0.8 mm
  const double y = 9 * kMm, gap = 0.8 * kMm;
  const Eigen::Vector3d normal =
      Eigen::Vector3d(0, y / (a * a), std::sqrt(1 - y * y / (a * a)) / b).normalized();
  const Nozzle n;
  surface.begin_stroke();
  double t = 0.0;
  for (double x = -4 * kMm; x <= 4 * kMm; x += n.speed * n.dt, t += n.dt) {
    const Eigen::Vector3d on(x, y, b * std::sqrt(1 - y * y / (a * a)));
    surface.deposit(grid.to_rest(on + gap * normal), frame.linear() * -normal,
                    x == -4 * kMm ? 0.0 : n.flow * n.dt);
  }
  surface.end_stroke();
  const double delivered = n.flow * (t - n.dt);
  EXPECT_NEAR(surface.integrated_volume(), delivered, 0.01 * delivered);
  // under the tip the top is the plane through it square to the axis
  const Eigen::Vector3d tip =
      Eigen::Vector3d(0, y, b * std::sqrt(1 - y * y / (a * a))) + gap * normal;
  EXPECT_NEAR(surface.top_height(tip.head<2>()), tip.z(), 1e-6);
}

TEST(DepositedSurface, RefusesAMismatchedSkinAndABadConfig) {
  const GridGeometry grid = grid_over(Eigen::Isometry3d::Identity(), Eigen::Vector2d(0, 0),
                                      Eigen::Vector2d(1e-3, 1e-3), 1e-4);
  EXPECT_THROW(DepositedSurface(grid, std::vector<double>(3, 0.0)), Error);
  DepositConfig narrow;
  narrow.widest_bead = 1e-4;
  EXPECT_THROW(DepositedSurface(grid, std::vector<double>(grid.size(), 0.0), narrow), Error);
  EXPECT_THROW(grid_over(Eigen::Isometry3d::Identity(), Eigen::Vector2d(0, 0),
                         Eigen::Vector2d(1e-3, 1e-3), 0.0),
               Error);
}

}  // namespace
}  // namespace ppfc::app
