// What the closed loop sees of the deposit (Top::layer_below): the layers
// below, never the bead being laid. Two layers on a flat skin: in layer 1
// the gap and the contacts are the bare skin's, bit for bit, while the bead
// rises to the nozzle's plane under it; in layer 2 the gap is measured to
// layer 1's top, and the layers stack exactly. A control step's deposit and
// queries allocate nothing.

#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "deposit/skin_and_bead.hpp"
#include "deposit_test_support.hpp"

namespace ppfc::app {
namespace {

using test::flat_skin;
using test::Nozzle;
using test::test_frame;

constexpr double kMm = 1e-3;
constexpr double kRadius = 0.2 * kMm;  // the nozzle's tip, as run/robot.cpp takes it

struct Step {
  Eigen::Vector3d tip;
  bool interior = false;  // over the layer below's flat middle
};

// a raster of 6 lines 0.8 mm apart along x at height z, step by step;
// `check` sees each step after its deposit
template <typename Check>
void print_layer(DepositedSurface& s, double z, Check check) {
  const Nozzle n;
  const GridGeometry& g = s.grid();
  const Eigen::Vector3d down = -g.frame.linear().col(2);
  for (int l = 0; l < 6; ++l) {
    const double y = (l - 2.5) * 0.8 * kMm;
    s.begin_stroke();
    for (double x = -4 * kMm; x <= 4 * kMm + 1e-12; x += n.speed * n.dt) {
      const Eigen::Vector3d tip = g.to_rest(Eigen::Vector3d(x, y, z));
      s.deposit(tip, down, x == -4 * kMm ? 0.0 : n.flow * n.dt);
      check(Step{tip, std::abs(x) < 3 * kMm && l >= 1 && l <= 4});
    }
    s.end_stroke();
  }
}

TEST(DepositLoopView, TheLoopSeesTheLayerBelowNotTheBeadBeingLaid) {
  const Eigen::Isometry3d frame = test_frame();
  const SurfaceQuery skin(flat_skin(frame, 20 * kMm));
  const GridGeometry grid =
      grid_over(frame, Eigen::Vector2d(-10, -10) * kMm, Eigen::Vector2d(10, 10) * kMm, 0.1 * kMm);
  DepositedSurface s(grid, skin_heights_below(skin, grid));
  const Eigen::Vector3d down = -frame.linear().col(2);
  const double h = 0.8 * kMm;

  s.begin_layer();
  int steps = 0;
  print_layer(s, h, [&](const Step& step) {
    // the gap and the contact are the skin's own answers
    ASSERT_EQ(skin_and_bead_gap(skin, s, Top::layer_below, step.tip, down),
              skin.ray(step.tip, down, 1.0)->distance);
    const NozzleContact c = nozzle_contact(skin, s, Top::layer_below, step.tip, kRadius);
    ASSERT_FALSE(c.touching);
    ASSERT_EQ(c.clearance, skin.closest(step.tip).distance - kRadius);
    // the bead under the nozzle rises to its plane and no higher
    const Eigen::Vector2d xy = grid.to_local(step.tip).head<2>();
    ASSERT_LE(s.top_height(xy, Top::current), h + 1e-12);
    ++steps;
  });
  EXPECT_GT(steps, 700);
  const double one_layer = s.volume();

  s.begin_layer();
  int interior = 0;
  print_layer(s, 2 * h, [&](const Step& step) {
    const NozzleContact c = nozzle_contact(skin, s, Top::layer_below, step.tip, kRadius);
    ASSERT_FALSE(c.touching);
    if (!step.interior) return;
    // measured to layer 1's top
    ASSERT_NEAR(skin_and_bead_gap(skin, s, Top::layer_below, step.tip, down), h, 1e-12);
    ++interior;
  });
  EXPECT_GT(interior, 300);
  EXPECT_NEAR(s.volume(), 2 * one_layer, 1e-9 * one_layer);
  EXPECT_NEAR(s.integrated_volume(), s.volume(), 1e-9 * one_layer);
  // the two layers stack: 2 h over the middle to rounding (the lines beside
  // layer 1's half-filled edge cells lean into them, so that the joint
  // inside them sinks by a tenth of a layer)
  const auto worst_over = [&](double half_width) {
    double worst = 0.0;
    for (double x = -3e-3; x <= 3e-3; x += 0.041e-3) {
      for (double y = -half_width; y <= half_width; y += 0.019e-3) {
        worst = std::max(worst, std::abs(s.top_height({x, y}) - 2 * h));
      }
    }
    return worst;
  };
  EXPECT_LT(worst_over(1.5 * kMm), 1e-9 * h);
  EXPECT_LT(worst_over(2.0 * kMm), 0.11 * h);
}

TEST(DepositLoopView, AControlStepsDepositAndQueriesAllocateNothing) {
  if (!ppfc::test::kAllocationCounting)
    GTEST_SKIP() << "no allocation counting under the sanitizer";
  const Eigen::Isometry3d frame = test_frame();
  const SurfaceQuery skin(flat_skin(frame, 20 * kMm));
  const GridGeometry grid =
      grid_over(frame, Eigen::Vector2d(-10, -10) * kMm, Eigen::Vector2d(10, 10) * kMm, 0.1 * kMm);
  DepositedSurface s(grid, skin_heights_below(skin, grid));
  const Eigen::Vector3d down = -frame.linear().col(2);
  print_layer(s, 0.8 * kMm, [](const Step&) {});
  long allocations = 0;
  int steps = 0;
  double sink = 0.0;
  s.begin_layer();
  print_layer(s, 1.6 * kMm, [&](const Step& step) {
    ppfc::test::AllocationCounter counter;
    // what one step asks after its deposit: the ray, the gap, the contact, on both tops
    for (Top top : {Top::layer_below, Top::current}) {
      const auto hit = skin_and_bead_ray(skin, s, top, step.tip - 5 * kMm * down, down, 0.05);
      sink += hit ? hit->distance : 0.0;
      sink += skin_and_bead_gap(skin, s, top, step.tip, down);
      sink += nozzle_contact(skin, s, top, step.tip, kRadius).clearance;
    }
    allocations += counter.count();
    ++steps;
  });
  // and the deposits themselves, a layer of them
  s.begin_layer();
  {
    ppfc::test::AllocationCounter counter;
    print_layer(s, 2.4 * kMm, [](const Step&) {});
    allocations += counter.count();
  }
  EXPECT_GT(steps, 700);
  EXPECT_EQ(allocations, 0) << sink;
  // the counter itself works
  ppfc::test::AllocationCounter counter;
  std::vector<double>* v = new std::vector<double>(100);
  EXPECT_GE(counter.count(), 1);
  delete v;
}

}  // namespace
}  // namespace ppfc::app
