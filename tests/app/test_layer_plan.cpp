// The wound's plan in layers (run/layer_plan.hpp, layers.fill flush) on the
// generated forearm, against the wound's own shape computed here: the
// depression is D (1 - r^2 / R^2)^3 (surface/skin.cpp), so layer k prints
// inside the radius r_k where that depth is (k - 1/2) h: its
// region is about as large as a disc of that radius. And layers.fill none: the region's pieces
// printed count times, each layer lifted one layer height along the normal.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "surface/skin.hpp"
#include "toolpath/polygons.hpp"

namespace ppfc::app {
namespace {

const std::string kScenarios = std::string(PPFC_SOURCE_DIR) + "/scenarios/";
const std::vector<std::string> kNoCalibration = {"calibration.translation_mm=[0, 0, 0]",
                                                 "calibration.rotation_deg=[0, 0, 0]"};

// the area (m^2) of a region's outer loop less its holes, in the skin frame's plane
double plane_area(const PrintRegion& r) {
  double a = 0.0;
  for (std::size_t i = 0; i < r.loops.size(); ++i) {
    a += (i == 0 ? 1.0 : -1.0) * std::abs(signed_area(r.loops[i]));
  }
  return a;
}

TEST(LayerPlan, AFlushFillOfTheBowlHasMoreLayersAtItsCentreEachWhereTheWoundIsDeepEnough) {
  const Scenario s = load_scenario(kScenarios + "wound_fill.yaml", kNoCalibration);
  const World w = build_world(s);
  ASSERT_TRUE(w.region);
  const RegionPlan& r = *w.region;
  const double h = s.layers.height_mm * 1e-3, depth = s.skin.wound_depth_mm * 1e-3;
  const double radius = s.skin.wound_radius_mm * 1e-3;
  // the nearest whole number of layers to the deepest point's depth. The
  // finder's fit spans the depression with a thin plate, not the exact
  // forearm: it lies a little above it, so its depth at the centre is 1.07
  // mm for the wound's 1 mm (measured 2026-12-25, docs/results/wound-edge.md),
  // past the 1.05 mm where 0.3 mm layers add one more
  const int n = static_cast<int>(std::ceil(depth / h - 0.5));
  ASSERT_GE(r.layers, n);
  ASSERT_LE(r.layers, n + 1);
  ASSERT_EQ(static_cast<int>(r.layer_regions.size()), r.layers);
  // layer k (1 first) where the wound is still deeper than half a layer: deeper than (k - 1/2) h
  for (int k = 1; k <= r.layers; ++k) {
    const double level = (k - 0.5) * h;
    const double got = plane_area(r.layer_regions[k - 1]);
    if (k > 1) {
      EXPECT_LT(got, plane_area(r.layer_regions[k - 2])) << "layer " << k;
    }
    if (k > n) {
      // the true wound is nowhere that deep: the plate's excess alone, a
      // spot at the centre (measured 1.386 mm^2)
      std::printf("layer %d: region %.3f mm^2, the true wound never deeper than %.2f mm\n", k,
                  got * 1e6, level * 1e3);
      EXPECT_LT(got, 2.1e-6) << "layer " << k;
      continue;
    }
    const double rk = radius * std::sqrt(1.0 - std::cbrt(level / depth));
    const double expected = M_PI * rk * rk;
    std::printf("layer %d: region %.2f mm^2, the wound deeper than %.2f mm %.2f mm^2\n", k,
                got * 1e6, level * 1e3, expected * 1e6);
    // the regions come out a little wide, sampled on the finder's 1 mm grid
    // (the skin's facets): the edge within 0.4 mm of the wound's own
    // (measured 0.14, 0.24 and 0.37 mm for layers 1 to 3)
    EXPECT_NEAR(std::sqrt(got / M_PI), rk, 0.4e-3) << "layer " << k;
  }
  // every layer's region lies inside the one before: each point of layer j
  // (0 first) has j layers planned under it, and lies inside the region below
  ASSERT_EQ(r.planned_bead.size(), static_cast<std::size_t>(w.path.size()));
  const Eigen::Isometry3d to_skin = skin_pose(s.skin).inverse();
  for (int i = 0; i < r.pieces(); ++i) {
    const int layer = r.layer_of_piece(i);
    for (int k = r.first_point[i]; k < r.first_point[i] + r.paths[i].size(); ++k) {
      EXPECT_NEAR(r.planned_bead[k], layer * h, 1e-12);
      if (layer > 0) {
        EXPECT_TRUE(r.layer_regions[layer - 1].contains((to_skin * w.path.point(k)).head<2>()))
            << "layer " << layer << " point " << k;
      }
    }
  }
}

TEST(LayerPlan, FillNoneRepeatsTheRegionsPiecesEachLayerOneHeightHigher) {
  std::vector<std::string> set = kNoCalibration;
  set.push_back("layers.count=3");
  const Scenario one = load_scenario(kScenarios + "outline.yaml", kNoCalibration);
  const Scenario three = load_scenario(kScenarios + "outline.yaml", set);
  const World w1 = build_world(one), w3 = build_world(three);
  const RegionPlan &a = *w1.region, &b = *w3.region;
  ASSERT_EQ(b.layers, 3);
  ASSERT_EQ(b.pieces(), 3 * a.pieces());
  const double h = three.layer_height.target_mm * 1e-3;
  for (int layer = 0; layer < 3; ++layer) {
    for (int i = 0; i < a.pieces(); ++i) {
      const Path& p = a.paths[i];
      const Path& q = b.paths[layer * a.pieces() + i];
      ASSERT_EQ(q.size(), p.size());
      EXPECT_EQ(b.layer_of_piece(layer * a.pieces() + i), layer);
      for (int k = 0; k < p.size(); ++k) {
        // the normals point into the skin: a layer up is against them
        EXPECT_LT((q.point(k) - (p.point(k) - layer * h * p.normal(k))).norm(), 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace ppfc::app
