// The bead's shape where the nozzle or the floor is not square and flat,
// against closed forms: a tipped nozzle lays its top along its own plane, a
// trench under the nozzle fills to that plane with a narrower bead of the
// same volume per length, and a nozzle that stops spreads what it delivers
// around its tip.

#include <gtest/gtest.h>

#include <cmath>

#include "deposit/deposited_surface.hpp"
#include "deposit_test_support.hpp"

namespace ppfc::app {
namespace {

using test::Nozzle;
using test::test_frame;

constexpr double kMm = 1e-3;

GridGeometry small_grid() {
  return grid_over(test_frame(), Eigen::Vector2d(-6, -6) * kMm, Eigen::Vector2d(6, 6) * kMm,
                   0.05 * kMm);
}

// a line along x at y = 0 from -4 to 4 mm, the tip at height z with `axis`
// (local), one step's volume Q dt per step; returns the time it extruded
double lay(DepositedSurface& s, double z, const Eigen::Vector3d& axis, const Nozzle& n = {}) {
  const GridGeometry& g = s.grid();
  s.begin_stroke();
  double t = 0.0;
  for (double x = -4 * kMm; x <= 4 * kMm + 1e-12; x += n.speed * n.dt, t += n.dt) {
    s.deposit(g.to_rest(Eigen::Vector3d(x, 0.0, z)), g.frame.linear() * axis,
              x == -4 * kMm ? 0.0 : n.flow * n.dt);
  }
  s.end_stroke();
  return t - n.dt;
}

// the bead's width across x: the length of y where it is thicker than `over`
double width_at(const DepositedSurface& s, double x, double over) {
  double width = 0.0;
  const double dy = 0.001 * kMm;
  for (double y = -3 * kMm; y <= 3 * kMm; y += dy)
    width += s.bead_thickness({x, y}) > over ? dy : 0;
  return width;
}

TEST(DepositShapes, ATippedNozzleLaysTheTopAlongItsPlane) {
  const GridGeometry g = small_grid();
  DepositedSurface s(g, std::vector<double>(g.size(), 0.0));
  const double h = 0.8 * kMm, tilt = 10.0 * M_PI / 180.0;
  // tipped across the path: the plane through the tip rises by tan(tilt) per metre of +y
  const Eigen::Vector3d axis(0.0, std::sin(tilt), -std::cos(tilt));
  const Nozzle n;
  const double extruded = lay(s, h, axis);
  EXPECT_NEAR(s.integrated_volume(), n.flow * extruded, 1e-9 * n.flow * extruded);
  for (double y : {-0.3 * kMm, -0.1 * kMm, 0.0, 0.2 * kMm, 0.3 * kMm}) {
    // the plane through (x, 0, h) square to the axis
    const double plane = h + std::tan(tilt) * y;
    EXPECT_NEAR(s.top_height({0.0, y}), plane, 1e-12) << y;
  }
  // the area across is the volume per length: a trapezoid of mean height h
  EXPECT_NEAR(width_at(s, 0.0, 0.5 * h), n.flow / n.speed / h, 2 * g.spacing);
}

TEST(DepositShapes, ATrenchFillsToTheNozzlesPlaneWithANarrowerBead) {
  const GridGeometry g = small_grid();
  const double h = 0.8 * kMm, trench = 0.3 * kMm;
  // the floor is 0.3 mm lower for x > 0
  DepositedSurface s(
      g, sample_nodes(g, [&](const Eigen::Vector2d& xy) { return xy.x() > 0.0 ? -trench : 0.0; }));
  const Nozzle n;
  const double extruded = lay(s, h, -Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(s.integrated_volume(), n.flow * extruded, 1e-9 * n.flow * extruded);
  const double per_length = n.flow / n.speed;
  EXPECT_NEAR(s.top_height({-2 * kMm, 0.0}), h, 1e-12);
  EXPECT_NEAR(s.top_height({2 * kMm, 0.0}), h, 1e-12);
  EXPECT_NEAR(width_at(s, -2 * kMm, 0.5 * h), per_length / h, 2 * g.spacing);
  EXPECT_NEAR(width_at(s, 2 * kMm, 0.5 * (h + trench)), per_length / (h + trench), 2 * g.spacing);
}

TEST(DepositShapes, ANozzleThatStopsSpreadsWhatItDeliversAroundItsTip) {
  const GridGeometry g = small_grid();
  DepositedSurface s(g, std::vector<double>(g.size(), 0.0));
  const Nozzle n;
  const double h = 0.8 * kMm;
  const Eigen::Vector3d down = -g.frame.linear().col(2);
  // along x to 0 (step 50), 40 steps standing at 0, then on to 3 mm; the flow never stops
  s.begin_stroke();
  const int steps = 141;
  for (int k = 0; k < steps; ++k) {
    const int moved = k <= 50 ? k : std::max(50, k - 40);
    const double x = -3 * kMm + moved * n.speed * n.dt;
    s.deposit(g.to_rest(Eigen::Vector3d(x, 0.0, h)), down, k == 0 ? 0.0 : n.flow * n.dt);
  }
  s.end_stroke();
  const double delivered = n.flow * n.dt * (steps - 1);
  EXPECT_NEAR(s.integrated_volume(), delivered, 1e-9 * delivered);
  EXPECT_EQ(s.spilled_volume(), 0.0);
  // 40 steps' volume (0.15 mm^3) around the stop: a bead far wider there than elsewhere
  const double nominal = n.flow / n.speed / h;
  EXPECT_NEAR(width_at(s, -2 * kMm, 0.5 * h), nominal, 2 * g.spacing);
  EXPECT_GT(width_at(s, 0.0, 0.5 * h), 2.0 * nominal);
  EXPECT_LE(s.top_height({0.0, 0.0}), h + 1e-12);  // never above the nozzle's plane
}

}  // namespace
}  // namespace ppfc::app
