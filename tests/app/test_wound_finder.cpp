// The wound found on a mesh against outlines known in closed form: the
// generated forearm's wound (depth D (1 - r^2 / R^2)^3, so its edge at
// threshold t is the circle r = R sqrt(1 - (t / D)^(1/3))), and an L-shaped
// depression of our own on a tilted plane, whose edge at half its depth is
// the L offset inwards by half its wall's width (Clipper's offset).

#include <gtest/gtest.h>

#include <cmath>

#include "surface/skin.hpp"
#include "temp_files.hpp"
#include "toolpath/wound_finder.hpp"
#include "toolpath_test_support.hpp"

namespace ppfc::app {
namespace {

using ppfc::test::circle_polygon;

double analytic_edge_radius(const SkinParams& skin, double threshold_mm) {
  return 1e-3 * skin.wound_radius_mm *
         std::sqrt(1.0 - std::cbrt(threshold_mm / skin.wound_depth_mm));
}

double forearm_edge_rms(const SkinParams& skin, double threshold_mm, FoundWound* found_out) {
  const SurfaceQuery surface(generate_skin(skin, 1).transformed(skin_pose(skin)));
  const SkinChart chart(surface, skin_pose(skin));
  WoundSearch search;
  search.threshold = 1e-3 * threshold_mm;
  const FoundWound found = find_wound(chart, search);
  if (found_out) *found_out = found;
  const PrintRegion exact = make_region(
      {circle_polygon({0.0, 0.0}, analytic_edge_radius(skin, threshold_mm), 4000)}, "exact");
  return edge_rms_distance(found.region, exact, 5e-5);
}

TEST(WoundFinder, ForearmWithoutBumpsGivesTheAnalyticEdge) {
  SkinParams skin;
  skin.bumps = 0;
  skin.resolution_mm = 0.5;
  for (double threshold : {0.2, 0.3, 0.5}) {
    FoundWound found;
    const double rms = forearm_edge_rms(skin, threshold, &found);
    EXPECT_LT(rms, 3e-5) << "threshold " << threshold << " mm";
    ASSERT_EQ(found.region.loops.size(), 1u);
    EXPECT_NEAR(found.max_depth, 1e-3, 2e-5);
    EXPECT_EQ(found.missed, 0);
  }
}

TEST(WoundFinder, ForearmWithItsBumpsGivesTheAnalyticEdge) {
  // six bumps of 1.5 mm (8 mm wide) around the wound: their tails bend the
  // skin under the wound as the fit from the skin around cannot know, and
  // the edge moves by a part of a millimetre (0.26 mm rms measured)
  SkinParams skin;
  skin.resolution_mm = 0.5;
  FoundWound found;
  const double rms = forearm_edge_rms(skin, 0.3, &found);
  EXPECT_LT(rms, 3e-4);
  EXPECT_EQ(found.region.loops.size(), 1u);
}

// the distance inside the polygon to its edge, 0 outside
double inside_distance(const Eigen::Matrix2Xd& poly, const Eigen::Vector2d& p) {
  if (!inside({poly}, p)) return 0.0;
  double best = 1e9;
  for (Eigen::Index i = 0; i < poly.cols(); ++i) {
    const Eigen::Vector2d a = poly.col(i), b = poly.col((i + 1) % poly.cols());
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

TEST(WoundFinder, AnLShapedDepressionOnATiltedPlane) {
  Eigen::Matrix2Xd l(2, 6);
  l << -8, 6, 6, -2, -2, -8, -7, -7, -1, -1, 9, 9;
  l *= 1e-3;
  const double depth = 1e-3, wall = 2e-3;
  const ppfc::test::TestSkin skin(
      [&](double x, double y) {
        return 0.15 * x - 0.1 * y - depth * std::min(1.0, inside_distance(l, {x, y}) / wall);
      },
      0.025, 0.25e-3);
  WoundSearch search;
  search.threshold = 0.5 * depth;
  search.search_radius = 0.02;
  search.grid_spacing = 0.25e-3;
  const FoundWound found = find_wound(skin.chart, search);
  const PrintRegion exact = make_region(offset_planar({l}, -0.5 * wall, 1e-7), "exact");
  EXPECT_LT(edge_rms_distance(found.region, exact, 5e-5), 5e-5);
  EXPECT_NEAR(polygons_area(found.region.loops), polygons_area(exact.loops), 0.01 * 1e-4);
}

TEST(WoundFinder, RefusesASkinWithoutADepressionAndOneThatLeavesTheSearch) {
  const ppfc::test::TestSkin flat([](double x, double y) { return 0.2 * x * x - y * 0.1; }, 0.03,
                                  0.5e-3);
  WoundSearch search;
  search.search_radius = 0.02;
  EXPECT_NE(ppfc::test::error_of([&] {
              find_wound(flat.chart, search);
            }).find("no skin lies more than 0.1 mm below"),
            std::string::npos);
  // a groove across the whole square
  const ppfc::test::TestSkin groove(
      [](double, double y) { return -1e-3 * std::exp(-y * y / (2 * 0.003 * 0.003)); }, 0.03,
      0.5e-3);
  EXPECT_NE(ppfc::test::error_of([&] {
              find_wound(groove.chart, search);
            }).find("reaches the edge of the searched square"),
            std::string::npos);
}

}  // namespace
}  // namespace ppfc::app
