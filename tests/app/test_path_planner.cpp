// The three print patterns on the nominal skin: spacing, normals and the
// area they cover, the raster's turns, the figure eight, and the planner's
// errors.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "ppfc/error.hpp"
#include "surface/mesh_io.hpp"
#include "surface/path_planner.hpp"
#include "surface/patterns.hpp"
#include "surface/skin.hpp"
#include "surface/surface_query.hpp"
#include "surface/triangle.hpp"
#include "temp_files.hpp"
#include "test_support.hpp"

namespace ppfc::app {
namespace {

using ppfc::test::error_of;

// ---------------------------------------------------------------- paths

// the nominal set-up: true skin, its pose, the perceived (miscalibrated) skin
struct Scene {
  SkinParams skin;
  Eigen::Isometry3d true_frame;
  Eigen::Isometry3d perceived_frame;
  SurfaceQuery perceived;

  static Scene nominal(const PathPatternParams& path) {
    const SkinParams skin;
    const TriangleMesh local = generate_skin(skin, 1);
    const Eigen::Isometry3d pose = skin_pose(skin);
    const SurfaceQuery truth(local.transformed(pose));
    const Eigen::Vector2d centre(path.centre_mm[0], path.centre_mm[1]);
    const Eigen::Vector3d pivot = surface_below(truth, pose, centre).value().point;
    const Eigen::Isometry3d perceived = calibration_error(CalibrationErrorParams(), pivot) * pose;
    return Scene{skin, pose, perceived, SurfaceQuery(local.transformed(perceived))};
  }
};

PathPatternParams path_of(Pattern pattern) {
  PathPatternParams path;
  path.pattern = pattern;
  return path;
}

// the points in the skin frame's xy plane, mm
Eigen::Matrix2Xd planar_mm(const PlannedPath& p, const Eigen::Isometry3d& frame) {
  return 1e3 * (frame.inverse() * p.points).topRows<2>();
}

// area within half a line spacing of the planar polyline, on a 0.05 mm grid
double covered_area_mm2(const Eigen::Matrix2Xd& xy, double width) {
  const double cell = 0.05, r = width / 2;
  const Eigen::Vector2d lo = xy.rowwise().minCoeff().array() - r,
                        hi = xy.rowwise().maxCoeff().array() + r;
  const int nx = static_cast<int>((hi.x() - lo.x()) / cell) + 1,
            ny = static_cast<int>((hi.y() - lo.y()) / cell) + 1;
  std::vector<char> covered(static_cast<std::size_t>(nx) * ny, 0);
  for (Eigen::Index k = 0; k + 1 < xy.cols(); ++k) {
    const Eigen::Vector2d a = xy.col(k), b = xy.col(k + 1);
    const int i0 = std::max(0, static_cast<int>((std::min(a.x(), b.x()) - r - lo.x()) / cell));
    const int i1 =
        std::min(nx - 1, static_cast<int>((std::max(a.x(), b.x()) + r - lo.x()) / cell) + 1);
    const int j0 = std::max(0, static_cast<int>((std::min(a.y(), b.y()) - r - lo.y()) / cell));
    const int j1 =
        std::min(ny - 1, static_cast<int>((std::max(a.y(), b.y()) + r - lo.y()) / cell) + 1);
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j) {
        const Eigen::Vector2d c = lo + cell * Eigen::Vector2d(i + 0.5, j + 0.5);
        const double s = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        if ((a + s * (b - a) - c).norm() <= r) covered[static_cast<std::size_t>(i) * ny + j] = 1;
      }
    }
  }
  return cell * cell * static_cast<double>(std::count(covered.begin(), covered.end(), 1));
}

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const auto side = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                       const Eigen::Vector2d& r) {
    const Eigen::Vector2d u = q - p, v = r - p;
    return u.x() * v.y() - u.y() * v.x();
  };
  return side(a, b, c) * side(a, b, d) < 0.0 && side(c, d, a) * side(c, d, b) < 0.0;
}

class EachPattern : public ::testing::TestWithParam<Pattern> {};

TEST_P(EachPattern, SpacedOnTheSurfaceWithInwardNormalsCoveringTheArea) {
  const PathPatternParams path = path_of(GetParam());
  const Scene scene = Scene::nominal(path);
  const PlannedPath p = plan_path(path, scene.perceived, scene.perceived_frame);
  const int n = static_cast<int>(p.points.cols());
  ASSERT_GT(n, 100);
  ASSERT_EQ(p.normals.cols(), n);
  ASSERT_EQ(static_cast<int>(p.arc_length.size()), n);
  const double spacing = 1e-3 * path.point_spacing_mm;
  const Eigen::Vector3d up = scene.perceived_frame.linear().col(2);
  for (int k = 0; k < n; ++k) {
    if (k > 0) {
      const double d = (p.points.col(k) - p.points.col(k - 1)).norm();
      ASSERT_NEAR(d, spacing, 0.01 * spacing) << "point " << k;
      ASSERT_NEAR(p.arc_length[k] - p.arc_length[k - 1], d, 1e-15);
    }
    const SurfaceHit on = scene.perceived.closest(p.points.col(k));
    ASSERT_LT(on.distance, 1e-9) << "point " << k;
    ASSERT_NEAR(p.normals.col(k).norm(), 1.0, 1e-12) << "point " << k;
    ASSERT_LT(p.normals.col(k).dot(up), -0.5) << "point " << k << " is not inward";
    ASSERT_LT((p.normals.col(k) + on.normal).norm(), 1e-6) << "point " << k;
  }
  const Eigen::Matrix2Xd xy = planar_mm(p, scene.perceived_frame);
  double area;
  if (GetParam() == Pattern::figure_eight) {
    const Eigen::Vector2d extent = xy.rowwise().maxCoeff() - xy.rowwise().minCoeff();
    area = extent.x() * extent.y();
  } else {
    area = covered_area_mm2(xy, path.line_spacing_mm);
  }
  EXPECT_NEAR(area / path.area_mm2, 1.0, 0.15)
      << pattern_name(GetParam()) << ": " << area << " mm^2";
  EXPECT_NEAR(p.area_mm2 / path.area_mm2, 1.0, 0.15) << p.area_mm2 << " mm^2";
  // the figure-eight is only half as wide as it is long
  if (GetParam() != Pattern::figure_eight) {
    EXPECT_GT(p.max_normal_variation_deg, 30.0);
  }
  std::printf(
      "%s: %d points, %.1f mm, covered %.0f mm^2 (reported %.0f), normals vary by %.1f deg\n",
      pattern_name(GetParam()).c_str(), n, 1e3 * p.arc_length.back(), area, p.area_mm2,
      p.max_normal_variation_deg);
}

std::string pattern_test_name(const ::testing::TestParamInfo<Pattern>& p) {
  return pattern_name(p.param);
}

INSTANTIATE_TEST_SUITE_P(Patterns, EachPattern,
                         ::testing::Values(Pattern::raster, Pattern::spiral, Pattern::figure_eight),
                         pattern_test_name);

// turning angle between consecutive chords of length s on a circle of radius R
double chord_turn(double s, double radius) {
  return 2.0 * std::asin(std::min(1.0, s / (2.0 * radius)));
}

TEST(PathPlanner, RasterTurnsNoSharperThanItsSemicircles) {
  const PathPatternParams path = path_of(Pattern::raster);
  const Scene scene = Scene::nominal(path);
  const PlannedPath p = plan_path(path, scene.perceived, scene.perceived_frame);
  const Eigen::Matrix2Xd xy = planar_mm(p, scene.perceived_frame);
  // in the plane the chords are at most s long, on circles of radius w / 2
  const double limit = chord_turn(path.point_spacing_mm, path.line_spacing_mm / 2);
  double worst_plane = 0.0, worst_space = 0.0;
  for (Eigen::Index k = 1; k + 1 < xy.cols(); ++k) {
    const Eigen::Vector2d u = xy.col(k) - xy.col(k - 1), v = xy.col(k + 1) - xy.col(k);
    worst_plane =
        std::max(worst_plane, std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v)));
    const Eigen::Vector3d a = p.points.col(k) - p.points.col(k - 1),
                          b = p.points.col(k + 1) - p.points.col(k);
    worst_space = std::max(worst_space, std::atan2(a.cross(b).norm(), a.dot(b)));
  }
  EXPECT_LE(worst_plane, limit + 1e-6);
  EXPECT_GT(worst_plane, 0.5 * limit);  // the semicircles are there
  // on the sloped surface the circle becomes an ellipse, a little tighter
  EXPECT_LE(worst_space, 1.2 * limit);
}

TEST(PathPlanner, FigureEightCrossesItself) {
  const PathPatternParams path = path_of(Pattern::figure_eight);
  const Scene scene = Scene::nominal(path);
  const Eigen::Matrix2Xd xy =
      planar_mm(plan_path(path, scene.perceived, scene.perceived_frame), scene.perceived_frame);
  int crossings = 0;
  for (Eigen::Index i = 0; i + 1 < xy.cols(); ++i) {
    for (Eigen::Index j = i + 2; j + 1 < xy.cols(); ++j) {
      if (segments_cross(xy.col(i), xy.col(i + 1), xy.col(j), xy.col(j + 1))) ++crossings;
    }
  }
  EXPECT_EQ(crossings, 1);
}

TEST(PathPlanner, NominalRasterNormalsVaryByMoreThan30Degrees) {
  const PathPatternParams path;  // raster, 800 mm^2, lines 2 mm apart
  const Scene scene = Scene::nominal(path);
  const PlannedPath p = plan_path(path, scene.perceived, scene.perceived_frame);
  EXPECT_GT(p.max_normal_variation_deg, 30.0);
  std::printf("nominal raster: %d points, %.1f mm, normals vary by %.2f deg\n",
              static_cast<int>(p.points.cols()), 1e3 * p.arc_length.back(),
              p.max_normal_variation_deg);
}

TEST(PathPlanner, ErrorsNameThePointOrTheParameter) {
  PathPatternParams path;
  const Scene scene = Scene::nominal(path);
  path.centre_mm = {50.0, 0.0};  // runs off the end of the arm
  const std::string off =
      error_of([&] { plan_path(path, scene.perceived, scene.perceived_frame); });
  EXPECT_NE(off.find("path point "), std::string::npos) << off;
  EXPECT_NE(off.find("leaves the mesh"), std::string::npos) << off;
  path = PathPatternParams();
  path.area_mm2 = std::nan("");
  EXPECT_NE(
      error_of([&] { plan_path(path, scene.perceived, scene.perceived_frame); }).find("area_mm2"),
      std::string::npos);
  path = PathPatternParams();
  path.pattern = Pattern::figure_eight;
  path.point_spacing_mm = 500.0;
  EXPECT_NE(error_of([&] {
              plan_path(path, scene.perceived, scene.perceived_frame);
            }).find("fewer than 2"),
            std::string::npos);
}

TEST(PathPlanner, MaxAngleBetweenVectors) {
  Eigen::Matrix3Xd n(3, 3);
  n.col(0) = Eigen::Vector3d::UnitZ();
  n.col(1) = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  n.col(2) = Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(max_angle_between_deg(n), 0.5 * 180.0 / M_PI, 1e-12);
}

}  // namespace
}  // namespace ppfc::app
