// The whole geometric chain on the generated forearm, no closed loop: the
// wound found on the exact skin and the shipped U-shaped outline, each filled
// with contour_zigzag; the planned pieces' coverage and overfill measured on
// that skin by region_metrics and again by an independent rasterisation
// (coverage_reference.hpp), the zigzag's spacing along the skin, and pieces
// that never cross themselves (a path with loops).

#include <gtest/gtest.h>

#include "coverage_reference.hpp"
#include "surface/skin.hpp"
#include "toolpath/infill.hpp"
#include "toolpath/outline_csv.hpp"
#include "toolpath/region_metrics.hpp"
#include "toolpath/wound_finder.hpp"

namespace ppfc::app {
namespace {

struct Forearm {
  SkinParams skin;
  SurfaceQuery surface;
  SkinChart chart;
  Forearm()
      : skin(section()),
        surface(generate_skin(skin, 1).transformed(skin_pose(skin))),
        chart(surface, skin_pose(skin)) {}
  static SkinParams section() {
    SkinParams s;
    s.resolution_mm = 0.5;
    return s;
  }
};

// whether two segments of the plane cross (touching ends aside)
bool cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
           const Eigen::Vector2d& d) {
  const auto side = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                       const Eigen::Vector2d& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  return side(a, b, c) * side(a, b, d) < 0.0 && side(c, d, a) * side(c, d, b) < 0.0;
}

int self_crossings(const Eigen::Matrix3Xd& p) {
  int n = 0;
  for (Eigen::Index i = 0; i + 1 < p.cols(); ++i) {
    for (Eigen::Index j = i + 2; j + 1 < p.cols(); ++j) {
      n += cross(p.col(i).head<2>(), p.col(i + 1).head<2>(), p.col(j).head<2>(),
                 p.col(j + 1).head<2>());
    }
  }
  return n;
}

struct Measured {
  Coverage metric;
  ppfc::test::RasterCoverage raster;
};

Measured measure(const PrintRegion& region, const InfillPlan& plan, const SkinChart& chart) {
  std::vector<Eigen::Matrix3Xd> beads;
  for (const ToolpathPiece& p : plan.path.pieces) {
    beads.push_back(p.points);
    EXPECT_EQ(self_crossings(p.points), 0) << "a piece crosses itself";
  }
  Measured m{bead_coverage(region, beads, chart, 0.8e-3, 0.04e-3),
             ppfc::test::raster_coverage(region.loops, beads, chart, 0.8e-3, 0.02e-3)};
  std::printf(
      "pieces %zu, region %.2f mm^2 (raster %.2f), coverage %.4f (raster %.4f), overfill "
      "%.5f (raster %.5f), travel %.1f mm, smallest turn radius %.3f mm\n",
      plan.path.pieces.size(), 1e6 * m.metric.region_area, 1e6 * m.raster.region_area,
      m.metric.coverage, m.raster.coverage(), m.metric.overfill_fraction, m.raster.overfill(),
      1e3 * plan.path.travel_length(), 1e3 * plan.path.min_turn_radius);
  EXPECT_NEAR(m.metric.region_area, m.raster.region_area, 0.002 * m.raster.region_area);
  EXPECT_NEAR(m.metric.coverage, m.raster.coverage(), 0.002);
  EXPECT_NEAR(m.metric.overfill_fraction, m.raster.overfill(), 0.002);
  return m;
}

TEST(WoundPlan, ContourZigzagCoversTheForearmsWound) {
  const Forearm arm;
  const FoundWound wound = find_wound(arm.chart, WoundSearch{});
  const InfillPlan plan = plan_infill(wound.region, arm.chart, InfillSettings{});
  const Measured m = measure(wound.region, plan, arm.chart);
  // measured 0.9998 and 0.0000 (the region's edge is the perimeter bead's)
  EXPECT_GE(m.metric.coverage, 0.995);
  EXPECT_GE(m.raster.coverage(), 0.995);
  EXPECT_LE(m.metric.overfill_fraction, 0.02);
  EXPECT_LE(m.raster.overfill(), 0.02);
  // neighbouring zigzag lines, on the skin
  std::vector<std::vector<Eigen::Matrix3Xd>> levels;
  for (const auto& line : plan.levels.zigzag) {
    levels.emplace_back();
    for (const Polyline2& piece : line) {
      Eigen::Matrix3Xd p(3, piece.cols());
      for (Eigen::Index k = 0; k < piece.cols(); ++k) p.col(k) = arm.chart.at(piece.col(k))->point;
      levels.back().push_back(p);
    }
  }
  const LineSpacing s = line_spacing(levels, arm.chart, 0.8e-3, 0.8e-3);
  std::printf("zigzag spacing mean %.5f mm, rms error %.5f mm over %d samples\n", 1e3 * s.mean,
              1e3 * s.rms_error, s.samples);
  EXPECT_NEAR(s.mean, 0.8e-3, 5e-6);
  EXPECT_LT(s.rms_error, 5e-6);
}

TEST(WoundPlan, ContourZigzagCoversTheShippedUOutlineInPieces) {
  const Forearm arm;
  const PrintRegion region =
      read_outline_csv(std::string(PPFC_SOURCE_DIR) + "/scenarios/outlines/u_notch.csv");
  const InfillPlan plan = plan_infill(region, arm.chart, InfillSettings{});
  int infill = 0;
  for (const ToolpathPiece& p : plan.path.pieces) infill += p.kind == PieceKind::infill;
  EXPECT_GE(infill, 2) << "the notch splits the zigzag";
  const Measured m = measure(region, plan, arm.chart);
  EXPECT_GE(m.metric.coverage, 0.995);
  EXPECT_GE(m.raster.coverage(), 0.995);
  EXPECT_LE(m.metric.overfill_fraction, 0.02);
  EXPECT_LE(m.raster.overfill(), 0.02);
}

}  // namespace
}  // namespace ppfc::app
