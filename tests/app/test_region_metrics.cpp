// Coverage, overfill and line spacing against closed forms: a bead across a
// flat square (a strip and two half-discs outside), the same on a tilted
// plane (the strip's width along the skin), and generators of a cylinder a
// known angle apart (spacing R times the angle along the skin, not the chord).

#include <gtest/gtest.h>

#include <cmath>

#include "toolpath/region_metrics.hpp"
#include "toolpath_test_support.hpp"

namespace ppfc::app {
namespace {

using ppfc::test::rectangle_polygon;
using ppfc::test::TestSkin;

Eigen::Matrix3Xd on_skin(const SkinChart& chart, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         int n) {
  Eigen::Matrix3Xd p(3, n + 1);
  for (int k = 0; k <= n; ++k) p.col(k) = chart.at(a + (b - a) * (double(k) / n))->point;
  return p;
}

TEST(RegionMetrics, ABeadAcrossAFlatSquare) {
  const TestSkin skin([](double, double) { return 0.0; }, 0.02, 1e-3);
  const PrintRegion r = make_region({rectangle_polygon(-0.005, -0.005, 0.005, 0.005)}, "sq");
  const double w = 0.8e-3;
  const Coverage c = bead_coverage(r, {on_skin(skin.chart, {-0.007, 0.0}, {0.007, 0.0}, 140)},
                                   skin.chart, w, 0.02e-3);
  EXPECT_NEAR(c.region_area, 1e-4, 1e-9);
  EXPECT_NEAR(c.coverage, 0.01 * w / 1e-4, 2e-4);
  // outside: 2 mm of strip and a half-disc at each end
  const double outside = 2.0 * (0.002 * w + 0.5 * M_PI * 0.25 * w * w);
  EXPECT_NEAR(c.overfill_fraction, outside / 1e-4, 2e-4);
}

TEST(RegionMetrics, ABeadAcrossATiltedSquareCoversItsWidthAlongTheSkin) {
  const TestSkin skin([](double x, double) { return 0.5 * x; }, 0.02, 1e-3);
  const PrintRegion r = make_region({rectangle_polygon(-0.002, -0.002, 0.002, 0.002)}, "sq");
  const double w = 0.8e-3, h = 0.01e-3;
  // along y, level: the bead spreads w along the slope, w / 1.118 in the plane
  const Coverage c =
      bead_coverage(r, {on_skin(skin.chart, {0.0, -0.002}, {0.0, 0.002}, 100)}, skin.chart, w, h);
  const double stretch = std::sqrt(1.25), area = 1.6e-5 * stretch;
  EXPECT_NEAR(c.region_area, area, 1e-10);
  // the sampling bound: half a cell along both edges of the strip, 1.2 % of
  // the coverage (the strip's width in the plane would be 11.8 % less)
  EXPECT_NEAR(c.coverage, 0.004 * w / area, 2 * 0.004 * 0.5 * h * stretch / area);
}

TEST(RegionMetrics, LineSpacingOnACylinderIsTheArc) {
  const double r = 0.005, step = 0.4;
  const TestSkin skin([&](double, double y) { return std::sqrt(std::max(0.0, r * r - y * y)); },
                      0.0049, 0.05e-3);
  std::vector<std::vector<Eigen::Matrix3Xd>> levels;
  for (int k = -2; k <= 2; ++k) {
    const double y = r * std::sin(k * step);
    levels.push_back({on_skin(skin.chart, {-0.004, y}, {0.004, y}, 80)});
  }
  const LineSpacing s = line_spacing(levels, skin.chart, r * step, 0.5e-3);
  EXPECT_GT(s.samples, 200);
  EXPECT_NEAR(s.mean, r * step, 2e-6);  // the chord is 13 um shorter
  EXPECT_LT(s.rms_error, 3e-6);
}

}  // namespace
}  // namespace ppfc::app
