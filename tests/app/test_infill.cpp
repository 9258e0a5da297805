// The infill against independent geometry: on a cylinder the zigzag's lines
// are generators one line spacing apart along the skin (R times their angle
// apart), not in the plane; on a flat square the first loop is half a bead
// inside the edge, the lines reach into its bead by the overlap and the
// corners are arcs that pass corner_deviation inside them; a U-shaped
// outline needs two pieces and travel between them; short pieces are reported.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "toolpath/infill.hpp"
#include "toolpath_test_support.hpp"

namespace ppfc::app {
namespace {

using ppfc::test::rectangle_polygon;
using ppfc::test::TestSkin;

double mean_angle(const Polyline2& line, const SkinChart& chart) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < line.cols(); ++i) {
    const Eigen::Vector3d p = chart.at(line.col(i))->point;
    sum += std::atan2(p.y(), p.z());
  }
  return sum / line.cols();
}

TEST(Infill, ZigzagOnACylinderIsSpacedAlongTheSkin) {
  const double r = 0.01;
  const TestSkin skin([&](double, double y) { return std::sqrt(std::max(0.0, r * r - y * y)); },
                      0.0095, 0.1e-3);
  InfillSettings s;
  s.pattern = InfillPattern::zigzag;
  const PrintRegion region = make_region({rectangle_polygon(-0.006, -0.007, 0.006, 0.007)}, "test");
  const InfillPlan plan = plan_infill(region, skin.chart, s);
  const auto& lines = plan.levels.zigzag;
  ASSERT_GE(lines.size(), 15u);
  for (std::size_t k = 0; k + 1 < lines.size(); ++k) {
    ASSERT_EQ(lines[k].size(), 1u);
    const double along =
        r * (mean_angle(lines[k + 1][0], skin.chart) - mean_angle(lines[k][0], skin.chart));
    EXPECT_NEAR(along, s.line_spacing, 2e-6) << "lines " << k << ", " << k + 1;
  }
  // in the plane the outer lines are closer: the skin falls away there
  const double plane_gap = lines[1][0](1, 0) - lines[0][0](1, 0);
  EXPECT_LT(plane_gap, 0.8 * s.line_spacing);
  // the same margin at both ends, half a bead inside the edge
  const double first = r * std::asin(lines.front()[0](1, 0) / r) + r * std::asin(0.007 / r);
  const double last = r * std::asin(0.007 / r) - r * std::asin(lines.back()[0](1, 0) / r);
  EXPECT_NEAR(first, last, 1e-5);
  EXPECT_GE(first, 0.5 * s.bead_width - 1e-6);
}

// the circumradius of consecutive point triples, the smallest
double min_radius(const Eigen::Matrix3Xd& p) {
  double best = 1e9;
  for (Eigen::Index i = 1; i + 1 < p.cols(); ++i) {
    const Eigen::Vector3d a = p.col(i - 1), b = p.col(i), c = p.col(i + 1);
    const double cross = (b - a).cross(c - a).norm();
    if (cross > 1e-18) {
      best = std::min(best, (b - a).norm() * (c - b).norm() * (c - a).norm() / (2.0 * cross));
    }
  }
  return best;
}

TEST(Infill, ContourZigzagOnAFlatSquare) {
  const TestSkin skin([](double, double) { return 0.0; }, 0.02, 1e-3);
  InfillSettings s;
  const PrintRegion region = make_region({rectangle_polygon(-0.005, -0.005, 0.005, 0.005)}, "t");
  const InfillPlan plan = plan_infill(region, skin.chart, s);
  ASSERT_EQ(plan.levels.rings.size(), 1u);
  // the perimeter's loop: the square shrunk by half a bead
  for (const Polyline2& loop : plan.levels.rings[0]) {
    for (Eigen::Index i = 0; i < loop.cols(); ++i) {
      const double inset = 0.005 - loop.col(i).cwiseAbs().maxCoeff();
      EXPECT_NEAR(inset, 0.4e-3, 1e-7);
    }
  }
  // zigzag lines a spacing apart in y
  const auto& lines = plan.levels.zigzag;
  for (std::size_t k = 0; k + 1 < lines.size(); ++k) {
    EXPECT_NEAR(lines[k + 1][0](1, 0) - lines[k][0](1, 0), s.line_spacing, 1e-8);
  }
  // each line reaches `overlap` bead widths into the loop's bead: its end
  // (x, the zigzag runs along x) half a bead less the overlap inside the loop
  const double reach = 0.005 - 0.4e-3 - (0.5 - s.overlap) * s.bead_width;
  for (const auto& line : lines) {
    ASSERT_EQ(line.size(), 1u);
    EXPECT_NEAR(line[0].row(0).maxCoeff(), reach, 1e-7);
    EXPECT_NEAR(line[0].row(0).minCoeff(), -reach, 1e-7);
  }
  ASSERT_EQ(plan.path.pieces.size(), 2u);
  EXPECT_EQ(plan.path.pieces[0].kind, PieceKind::perimeter);
  EXPECT_TRUE(plan.path.pieces[0].closed);
  EXPECT_EQ(plan.path.pieces[1].kind, PieceKind::infill);
  // every corner a right angle, its arc passing corner_deviation inside it:
  // r (sqrt 2 - 1) = deviation
  const double r = s.corner_deviation / (std::sqrt(2.0) - 1.0);
  EXPECT_NEAR(plan.path.min_turn_radius, r, 1e-6);
  EXPECT_GT(min_radius(plan.path.pieces[1].points), 0.9 * r);
  EXPECT_GT(min_radius(plan.path.pieces[0].points), 0.9 * r);
  ASSERT_EQ(plan.path.travel.size(), 1u);
  EXPECT_GE(plan.path.travel[0].length(), 2.0 * s.travel_clearance);
  // points along the skin about point_spacing apart: evenly between the
  // corners that are kept, never more than 1.5 spacings
  const Eigen::Matrix3Xd& p = plan.path.pieces[1].points;
  std::vector<double> steps;
  for (Eigen::Index i = 1; i < p.cols(); ++i) steps.push_back((p.col(i) - p.col(i - 1)).norm());
  std::sort(steps.begin(), steps.end());
  EXPECT_NEAR(steps[steps.size() / 2], s.point_spacing, 0.02 * s.point_spacing);
  EXPECT_LE(steps.back(), 1.5 * s.point_spacing);
}

TEST(Infill, AUShapedOutlineNeedsTwoPiecesAndTravelBetween) {
  const TestSkin skin([](double x, double y) { return 0.05 * x + 0.02 * y * y / 0.01; }, 0.02,
                      0.5e-3);
  Eigen::Matrix2Xd u(2, 8);
  u << -6, 6, 6, 2, 2, -2, -2, -6, -6, -6, 6, 6, -2, -2, 6, 6;
  u *= 1e-3;
  InfillSettings s;
  s.angle = 0.0;  // lines across the arms
  const InfillPlan plan = plan_infill(make_region({u}, "u"), skin.chart, s);
  int infill = 0;
  for (const ToolpathPiece& p : plan.path.pieces) infill += p.kind == PieceKind::infill;
  EXPECT_GE(infill, 2);
  ASSERT_EQ(plan.path.travel.size(), plan.path.pieces.size() - 1);
  for (std::size_t i = 0; i < plan.path.travel.size(); ++i) {
    const Eigen::Matrix3Xd& t = plan.path.travel[i].points;
    EXPECT_NEAR((t.col(0) - plan.path.pieces[i].points.rightCols<1>()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((t.rightCols<1>() - plan.path.pieces[i + 1].points.col(0)).norm(), 0.0, 1e-12);
    // off the skin between the ends, at the clearance
    for (Eigen::Index k = 1; k + 1 < t.cols(); ++k) {
      const double above = t(2, k) - skin.chart.at(t.col(k).head<2>())->point.z();
      EXPECT_GT(above, 0.0);
    }
  }
}

TEST(Infill, ShortPiecesAreMergedOrDroppedAndSaidSo) {
  // the U's second arm is a chain of its own, about 30 mm long: below a
  // minimum of 40 mm, and too far from the other chain's end to join it
  const TestSkin skin([](double, double) { return 0.0; }, 0.02, 1e-3);
  Eigen::Matrix2Xd u(2, 8);
  u << -6, 6, 6, 2, 2, -2, -2, -6, -6, -6, 6, 6, -2, -2, 6, 6;
  u *= 1e-3;
  InfillSettings s;
  s.pattern = InfillPattern::zigzag;
  s.min_piece_length = 0.04;
  const InfillPlan plan = plan_infill(make_region({u}, "u"), skin.chart, s);
  ASSERT_EQ(plan.path.short_pieces.size(), 1u);
  const ShortPiece& p = plan.path.short_pieces[0];
  EXPECT_LT(p.length, s.min_piece_length);
  EXPECT_GT(p.length, 0.02);
  EXPECT_FALSE(p.merged);
  ASSERT_EQ(plan.path.pieces.size(), 1u);
  EXPECT_GE(plan.path.pieces[0].length(), s.min_piece_length);
}

}  // namespace
}  // namespace ppfc::app
