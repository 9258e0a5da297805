// Path geometry: validation, Algorithm 1, interpolation (6)-(7) and the plane (9)-(11).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ppfc/error.hpp"
#include "ppfc/path.hpp"
#include "test_support.hpp"

namespace ppfc {
namespace {

Path straight_path(int points, double spacing) {
  Eigen::Matrix3Xd p(3, points), n(3, points);
  for (int k = 0; k < points; ++k) {
    p.col(k) = Eigen::Vector3d(k * spacing, 0, 0);
    n.col(k) = Eigen::Vector3d(0, 0, -1);
  }
  return Path(p, n);
}

// a figure eight (Gerono's lemniscate) on a plane, crossing itself at the origin
Path figure_eight(int points, double a) {
  Eigen::Matrix3Xd p(3, points), n(3, points);
  for (int k = 0; k < points; ++k) {
    const double t = 2 * M_PI * k / (points - 1) + 0.1;  // start beside the crossing
    p.col(k) = Eigen::Vector3d(a * std::sin(t), a * std::sin(t) * std::cos(t), 0);
    n.col(k) = Eigen::Vector3d(0, 0, -1);
  }
  return Path(p, n);
}

void expect_error(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& n, const std::string& text) {
  try {
    Path path(p, n);
    ADD_FAILURE() << "expected an error containing '" << text << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(PathValidation, RefusesBadInput) {
  Eigen::Matrix3Xd p(3, 3), n(3, 3);
  p << 0, 1e-3, 2e-3, 0, 0, 0, 0, 0, 0;
  n << 0, 0, 0, 0, 0, 0, -1, -1, -1;
  EXPECT_NO_THROW(Path(p, n));

  expect_error(p.leftCols(1), n.leftCols(1), "at least 2 points");
  expect_error(p, n.leftCols(2), "one normal per point");
  Eigen::Matrix3Xd dup = p;
  dup.col(2) = dup.col(1);
  expect_error(dup, n, "points 1 and 2");
  Eigen::Matrix3Xd nan = p;
  nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_error(nan, n, "point 1 is not finite");
  Eigen::Matrix3Xd inf = n;
  inf(0, 2) = std::numeric_limits<double>::infinity();
  expect_error(p, inf, "normal 2 is not finite");
  Eigen::Matrix3Xd longer = n;
  longer.col(0) *= 1.1;
  expect_error(p, longer, "normal 0 must be a unit vector");
  Eigen::Matrix3Xd along = n;
  along.col(0) = Eigen::Vector3d::UnitX();
  along.col(1) = Eigen::Vector3d::UnitX();
  expect_error(p, along, "segment 0 runs along its own normal");
}

TEST(PathGeometry, SegmentQuantitiesMatchTheirDefinitions) {
  std::mt19937 rng(7);
  const Path path = test::random_curved_path(rng, Eigen::Vector3d(0.4, 0, 0.2), 40, 1e-3, 0.2);
  for (int k = 0; k < path.segment_count(); ++k) {
    // (5)
    const Eigen::Vector3d delta = path.point(k + 1) - path.point(k);
    EXPECT_NEAR(path.length(k), delta.norm(), 1e-15);
    EXPECT_TRUE(test::near_relative(path.direction(k), delta / delta.norm(), 0, 1e-12));
    // (6): R(r_k, theta_k) n_k = n_{k+1}, r_k unit and perpendicular to both
    EXPECT_TRUE(
        test::near_relative(rotate(path.rotation_axis(k), path.rotation_angle(k), path.normal(k)),
                            path.normal(k + 1), 0, 1e-12, "segment " + std::to_string(k)));
    EXPECT_NEAR(path.rotation_axis(k).norm(), 1.0, 1e-12);
    // (9): n_m is a unit vector perpendicular to e_k
    EXPECT_NEAR(path.plane_normal(k).norm(), 1.0, 1e-12);
    EXPECT_NEAR(path.plane_normal(k).dot(path.direction(k)), 0.0, 1e-12);
  }
}

TEST(PathGeometry, InterpolationEndpoints) {
  // (7): n_dt = n_{d,k} at lambda = 0 and n_{d,k+1} at lambda = dp_k
  std::mt19937 rng(11);
  const Path path = test::random_curved_path(rng, Eigen::Vector3d::Zero(), 30, 2e-3, 0.3);
  for (int k = 0; k < path.segment_count(); ++k) {
    const std::string where = "segment " + std::to_string(k);
    EXPECT_TRUE(
        test::near_relative(path.interpolated_normal(k, 0.0), path.normal(k), 0, 1e-14, where));
    EXPECT_TRUE(test::near_relative(path.interpolated_normal(k, path.length(k)), path.normal(k + 1),
                                    0, 1e-12, where));
    // clamped outside the segment (docs/paper-notes.md)
    EXPECT_TRUE(
        test::near_relative(path.interpolated_normal(k, -1.0), path.normal(k), 0, 1e-14, where));
    EXPECT_TRUE(
        test::near_relative(path.interpolated_normal(k, 1.0), path.normal(k + 1), 0, 1e-12, where));
    // halfway the angle to each end is theta / 2
    const Eigen::Vector3d mid = path.interpolated_normal(k, 0.5 * path.length(k));
    EXPECT_NEAR(std::acos(std::clamp(mid.dot(path.normal(k)), -1.0, 1.0)),
                0.5 * path.rotation_angle(k), 1e-7);
  }
}

TEST(PathGeometry, ParallelNormalsHaveZeroAngle) {
  const Path path = straight_path(5, 1e-3);
  for (int k = 0; k < path.segment_count(); ++k) {
    EXPECT_EQ(path.rotation_angle(k), 0.0);
    EXPECT_TRUE(test::near_relative(path.interpolated_normal(k, 3e-4), path.normal(k), 0, 0));
  }
}

TEST(PathGeometry, PlaneOffsetIsTheDistanceToThePlane) {
  // (10)-(11): p - p_Pi is perpendicular to e_k and n_m,k; p_Pi lies in the plane
  std::mt19937 rng(5);
  const Path path = test::random_curved_path(rng, Eigen::Vector3d::Zero(), 20, 1e-3, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const int k = std::uniform_int_distribution<int>(0, path.last_segment())(rng);
    const Eigen::Vector3d p = path.point(k) + 5e-3 * test::random_unit(rng);
    const Eigen::Vector3d off = path.plane_offset(k, p);
    EXPECT_NEAR(off.dot(path.direction(k)), 0.0, 1e-15);
    EXPECT_NEAR(off.dot(path.plane_normal(k)), 0.0, 1e-15);
    // the plane's normal direction w = e_k x n_m,k carries all of it
    const Eigen::Vector3d w = path.direction(k).cross(path.plane_normal(k));
    EXPECT_NEAR(off.norm(), std::abs(w.dot(p - path.point(k))), 1e-15);
  }
}

TEST(ClosestSegment, AdvancesAndStopsAtTheLastSegment) {
  const Path path = straight_path(6, 1e-3);  // 5 segments
  SegmentLocation loc = path.closest_segment(Eigen::Vector3d(2.5e-3, 1e-4, 0), 0);
  EXPECT_EQ(loc.k, 2);
  EXPECT_NEAR(loc.lambda, 0.5e-3, 1e-15);
  // beyond the end: bounded at the last segment (docs/paper-notes.md), lambda past its length
  loc = path.closest_segment(Eigen::Vector3d(9e-3, 0, 0), 0);
  EXPECT_EQ(loc.k, path.last_segment());
  EXPECT_NEAR(loc.lambda, 9e-3 - 4e-3, 1e-15);
  // never goes back: behind k0 it stays at k0 with a negative lambda
  loc = path.closest_segment(Eigen::Vector3d(0.5e-3, 0, 0), 3);
  EXPECT_EQ(loc.k, 3);
  EXPECT_LT(loc.lambda, 0.0);
}

TEST(ClosestSegment, FollowsAFigureEightThroughItsCrossing) {
  const int points = 401;
  const double a = 0.02;
  const Path path = figure_eight(points, a);
  // a tool moving along the same curve with a small lateral offset, ten samples per segment
  int k = 0, crossings = 0;
  for (int s = 0; s <= 10 * (points - 1); ++s) {
    const double t = 2 * M_PI * s / (10.0 * (points - 1)) + 0.1;
    const Eigen::Vector3d on(a * std::sin(t), a * std::sin(t) * std::cos(t), 0);
    const Eigen::Vector3d tangent(a * std::cos(t), a * std::cos(2 * t), 0);
    const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(tangent).normalized();
    const Eigen::Vector3d p = on + 1e-4 * side + Eigen::Vector3d(0, 0, 2e-4);
    const SegmentLocation loc = path.closest_segment(p, k);
    ASSERT_GE(loc.k, k) << "segment index decreased at sample " << s;
    // the segment the sample really lies on (its parameter), within one
    const int expected = std::min(s / 10, path.last_segment());
    ASSERT_LE(std::abs(loc.k - expected), 1) << "sample " << s << " at t = " << t;
    if (std::abs(on.x()) < 5e-4 && std::abs(on.y()) < 5e-4 && loc.k != k) ++crossings;
    k = loc.k;
  }
  EXPECT_EQ(k, path.last_segment());
  EXPECT_GT(crossings, 0) << "the samples never went through the crossing";

  // at the crossing (t = pi, segment 193, and t = 2 pi, segment 393) a global
  // nearest-segment search is ambiguous; Algorithm 1 started a few segments
  // before the first pass takes the first pass, and from after it the second
  const Eigen::Vector3d near_origin(1e-5, -1e-5, 0);
  const SegmentLocation first = path.closest_segment(near_origin, 185);
  EXPECT_GE(first.k, 192);
  EXPECT_LE(first.k, 195);
  const SegmentLocation second = path.closest_segment(near_origin, 385);
  EXPECT_GE(second.k, 392);
  EXPECT_LE(second.k, 395);
}

}  // namespace
}  // namespace ppfc
