// The simulated depth scan and the surface rebuilt from it: a noise-free scan
// plans the exact skin's path, normal errors follow the plane-fit estimate,
// grazing and hidden views give no samples, the noise is seeded, and a
// camera that sees no skin is refused with the reason.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "metrics/polyline_distance.hpp"
#include "ppfc/error.hpp"
#include "surface/path_planner.hpp"
#include "surface/scan.hpp"
#include "surface/skin.hpp"
#include "surface/surface_query.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;
constexpr std::uint64_t kSkinSeed = 1;

// the true skin in the robot base frame, as run/world.cpp builds it
struct Skin {
  explicit Skin(const SkinParams& s = SkinParams{})
      : section(s),
        frame(skin_pose(s)),
        truth(std::make_unique<SurfaceQuery>(generate_skin(s, kSkinSeed).transformed(frame))) {}

  SkinParams section;
  Eigen::Isometry3d frame;
  std::unique_ptr<SurfaceQuery> truth;
};

// the angle between two vectors, degrees
double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg;
}

Eigen::Vector3d camera_of(const ScanParams& scan) {
  return kMm * Eigen::Vector3d(scan.camera_mm[0], scan.camera_mm[1], scan.camera_mm[2]);
}

// the angle between the reversed camera ray to p and the normal n, degrees
double incidence_deg(const ScanParams& scan, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  return angle_deg(camera_of(scan) - p, n);
}

ScanParams noise_free(double radius_mm = 1.0) {
  ScanParams scan;
  scan.enabled = true;
  scan.normal_radius_mm = radius_mm;
  return scan;
}

// the true skin under (x, y) m in the skin frame, seen from above
std::optional<SurfaceHit> skin_below(const Skin& skin, double x, double y) {
  const Eigen::Vector3d above = skin.frame * Eigen::Vector3d(x, y, 0.1);
  return skin.truth->ray(above, -skin.frame.linear().col(2), 0.2);
}

using ppfc::test::error_of;

// ---------------------------------------------------------------- the rebuilt surface

TEST(Scan, NominalScanCountsEveryNodeOnceAndIsAMeshHitFromAbove) {
  const Skin skin;
  for (double r : {2.5, 5.0}) {
    const auto start = std::chrono::steady_clock::now();
    const SkinScan s = scan_skin(noise_free(r), *skin.truth, skin.frame, 3);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const std::string at = "r" + std::to_string(r).substr(0, 3);
    RecordProperty("scan_ms_" + at, std::to_string(ms));
    RecordProperty("vertices_" + at, s.surface.vertex_count());
    // 120 x 70 mm at 1 mm: 121 x 71 nodes, each counted once
    EXPECT_EQ(s.grid_nodes, 121 * 71);
    EXPECT_EQ(s.grid_nodes, s.samples + s.grazing + s.occluded + s.missed);
    // from 400 mm above, the silhouette is 0.1 mm in from the rim: only the
    // rim rows (y = +-35 mm, the side walls' tops) are hidden behind it
    EXPECT_EQ(s.occluded, 2 * 121);
    EXPECT_GT(s.samples, 0.8 * s.grid_nodes);
    EXPECT_LE(s.surface.vertex_count(), s.samples);
    const SurfaceQuery rebuilt(s.surface);  // validates the mesh
    // faces wound outward, like their vertex normals
    for (int f = 0; f < s.surface.face_count(); ++f) {
      const Eigen::Vector3d n = s.surface.face_cross(f);
      for (int j = 0; j < 3; ++j) {
        ASSERT_GT(n.dot(s.surface.normals.col(s.surface.faces(j, f))), 0.0) << "face " << f;
      }
      ASSERT_GT(n.dot(skin.frame.linear().col(2)), 0.0) << "face " << f << " faces down";
    }
  }
}

// the grid nodes within r of a node (r in spacings): how many, and their mean dy^2
struct Disk {
  int count = 0;
  double mean_square = 0.0;
};

Disk grid_disk(double r) {
  Disk d;
  const int w = static_cast<int>(std::floor(r));
  for (int dj = -w; dj <= w; ++dj) {
    for (int di = -w; di <= w; ++di) {
      if (di * di + dj * dj > r * r * (1.0 + 1e-9)) continue;
      ++d.count;
      d.mean_square += dj * dj;
    }
  }
  d.mean_square /= d.count;
  return d;
}

TEST(Scan, PlaneProjectionMovesPointsInwardAsTheHeaderSays) {
  // an elliptic cylinder: curvature radius a^2 / b across the top, none along it
  SkinParams section;
  section.bumps = 0;
  section.wound_depth_mm = 0.0;
  const Skin skin(section);
  const double radius_of_curvature =
      section.semi_axis_y_mm * section.semi_axis_y_mm / section.semi_axis_z_mm;
  for (double r : {2.5, 5.0}) {
    const SkinScan s = scan_skin(noise_free(r), *skin.truth, skin.frame, 3);
    // the vertex over the top centre, and how far it lies under the skin
    int v = 0;
    for (int k = 0; k < s.surface.vertex_count(); ++k) {
      const Eigen::Vector2d a = (skin.frame.inverse() * s.surface.vertices.col(k)).head<2>();
      const Eigen::Vector2d b = (skin.frame.inverse() * s.surface.vertices.col(v)).head<2>();
      if (a.norm() < b.norm()) v = k;
    }
    const SurfaceHit truth = skin.truth->closest(s.surface.vertices.col(v));
    const double depth_mm = (truth.point - s.surface.vertices.col(v)).dot(truth.normal) / kMm;
    // the neighbours lie dy^2 / (2 R) under the tangent plane, their plane by their mean
    const double expected_mm = grid_disk(r).mean_square / (2.0 * radius_of_curvature);
    RecordProperty("inward_mm_r" + std::to_string(r).substr(0, 3), std::to_string(depth_mm));
    EXPECT_NEAR(depth_mm, expected_mm, 0.1 * expected_mm) << "r " << r;
    // and the header's r^2 / (8 R), a disk's mean y^2 (r^2 / 4) where the
    // grid's lies 3.6 % (r 2.5) and 3.9 % (r 5) above it
    const double header_mm = r * r / (8.0 * radius_of_curvature);
    EXPECT_NEAR(depth_mm, header_mm, 0.1 * header_mm) << "r " << r;
  }
}

// ---------------------------------------------------------------- 1. noise-free

TEST(Scan, NoiseFreeScanPlansTheExactSkinsPath) {
  const Skin skin;
  const ScanParams scan = noise_free(1.0);  // the four grid neighbours
  const SkinScan s = scan_skin(scan, *skin.truth, skin.frame, 3);
  const PlannedPath exact = plan_path(PathPatternParams{}, *skin.truth, skin.frame);
  const PlannedPath scanned = plan_path(PathPatternParams{}, SurfaceQuery(s.surface), skin.frame);
  const PolylineDistance polyline(exact.points);
  double worst_mm = 0.0, worst_deg = 0.0;
  for (int k = 0; k < scanned.points.cols(); ++k) {
    const PolylinePoint c = polyline.closest(scanned.points.col(k));
    worst_mm = std::max(worst_mm, c.distance / kMm);
    // the exact path's normal at the closest point, interpolated along the segment
    const Eigen::Vector3d a = exact.points.col(c.segment), b = exact.points.col(c.segment + 1);
    const double t = (b - a).squaredNorm() > 0.0
                         ? std::clamp((c.point - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0)
                         : 0.0;
    const Eigen::Vector3d n =
        ((1.0 - t) * exact.normals.col(c.segment) + t * exact.normals.col(c.segment + 1))
            .normalized();
    worst_deg = std::max(worst_deg, angle_deg(scanned.normals.col(k), n));
  }
  RecordProperty("largest_point_error_mm", std::to_string(worst_mm));
  RecordProperty("largest_normal_error_deg", std::to_string(worst_deg));
  EXPECT_LT(worst_mm, 0.05) << "largest distance to the exact path";
  EXPECT_LT(worst_deg, 0.5) << "largest normal error against the exact path";
  EXPECT_GT(scanned.points.cols(), 0.9 * exact.points.cols());
}

// ---------------------------------------------------------------- 2. normal errors

struct NormalErrors {
  double rms_deg = 0.0;       // rebuilt against true normals
  double estimate_deg = 0.0;  // the plane fit's rms tilt from the noise
  int vertices = 0;
};

// over the vertices under the nominal raster (|x|, |y| < 14 mm in the skin frame)
NormalErrors normal_errors(const Skin& skin, const ScanParams& scan, std::uint64_t seed) {
  const SkinScan s = scan_skin(scan, *skin.truth, skin.frame, seed);
  const double n = grid_disk(scan.normal_radius_mm / scan.spacing_mm).count;
  const double width = std::sqrt(3.0) * scan.normal_radius_mm;
  double error2 = 0.0, estimate2 = 0.0;
  NormalErrors out;
  for (int v = 0; v < s.surface.vertex_count(); ++v) {
    const Eigen::Vector3d local = skin.frame.inverse() * s.surface.vertices.col(v);
    if (std::abs(local.x()) >= 14 * kMm || std::abs(local.y()) >= 14 * kMm) continue;
    const SurfaceHit truth = skin.truth->closest(s.surface.vertices.col(v));
    error2 += std::pow(angle_deg(s.surface.normals.col(v), truth.normal), 2);
    // sz along the normal, sz sqrt(12 / N) / L per axis, sqrt(2) of that in all
    const double sz_n =
        scan.noise_std_mm * std::cos(kDeg * incidence_deg(scan, truth.point, truth.normal));
    estimate2 += 2.0 * std::pow(sz_n * std::sqrt(12.0 / n) / width / kDeg, 2);
    ++out.vertices;
  }
  out.rms_deg = std::sqrt(error2 / out.vertices);
  out.estimate_deg = std::sqrt(estimate2 / out.vertices);
  return out;
}

std::string tag(double sz, double r) {
  return "sz" + std::to_string(sz).substr(0, 3) + "_r" + std::to_string(r).substr(0, 3);
}

// the rms normal error with noise sz against the estimate, within a factor
// of 2 either way, and the noise-free error at the same radius below
// `free_share` of the estimate
void expect_plane_fit_estimate(const Skin& skin, const std::string& name, double r, double sz,
                               double free_share) {
  const NormalErrors free = normal_errors(skin, noise_free(r), 3);
  ScanParams scan = noise_free(r);
  scan.noise_std_mm = sz;
  const NormalErrors e = normal_errors(skin, scan, 11);
  const std::string at = name + "_" + tag(sz, r);
  ::testing::Test::RecordProperty(at + "_deg", std::to_string(e.rms_deg));
  ::testing::Test::RecordProperty(at + "_estimate_deg", std::to_string(e.estimate_deg));
  ::testing::Test::RecordProperty(at + "_noise_free_deg", std::to_string(free.rms_deg));
  const std::string what = at + ": rms " + std::to_string(e.rms_deg) + " deg, estimate " +
                           std::to_string(e.estimate_deg) + " deg, noise-free " +
                           std::to_string(free.rms_deg) + " deg over " +
                           std::to_string(e.vertices) + " vertices";
  EXPECT_LT(free.rms_deg, free_share * e.estimate_deg) << what;
  EXPECT_GT(e.rms_deg, 0.5 * e.estimate_deg) << what;
  EXPECT_LT(e.rms_deg, 2.0 * e.estimate_deg) << what;
}

TEST(Scan, NormalErrorsAgreeWithThePlaneFitEstimate) {
  // a flat, smooth top (curvature radius a^2 / b = 750 mm), so that the
  // error is the noise's alone: on the forearm a 5 mm fit has a curvature
  // error of its own as large as the noise's (below)
  SkinParams flat;
  flat.semi_axis_y_mm = 150.0;
  flat.bumps = 0;
  flat.wound_depth_mm = 0.0;
  const Skin skin(flat);
  RecordProperty("flat_skin_vertices", skin.truth->mesh().vertex_count());
  for (double r : {2.5, 5.0}) {
    for (double sz : {0.1, 0.3}) expect_plane_fit_estimate(skin, "flat", r, sz, 0.01);
  }
}

TEST(Scan, CurvedForearmHasANormalErrorOfItsOwnAtLargeRadii) {
  // the wound and the bumps curve on the scale of the plane fit: a wide fit
  // tilts the normal without noise (about r^2 h''' / 12 for a third
  // derivative h'''), four times as much at twice the radius
  const Skin skin;
  // at r = 2.5 mm the noise dominates, and the estimate holds on the forearm too
  for (double sz : {0.1, 0.3}) expect_plane_fit_estimate(skin, "forearm", 2.5, sz, 0.3);
  // at r = 5 mm the skin's own error exceeds the noise's at sz 0.1 mm
  ScanParams wide = noise_free(5.0);
  const NormalErrors free = normal_errors(skin, wide, 3);
  wide.noise_std_mm = 0.1;
  const NormalErrors e = normal_errors(skin, wide, 11);
  RecordProperty("forearm_" + tag(0.1, 5.0) + "_deg", std::to_string(e.rms_deg));
  RecordProperty("forearm_" + tag(0.1, 5.0) + "_estimate_deg", std::to_string(e.estimate_deg));
  RecordProperty("forearm_" + tag(0.1, 5.0) + "_noise_free_deg", std::to_string(free.rms_deg));
  EXPECT_GT(free.rms_deg, e.estimate_deg) << "noise-free " << free.rms_deg << " deg";
  EXPECT_LT(free.rms_deg, 2.0) << "the curvature error of a 5 mm fit";
}

// ---------------------------------------------------------------- 3. grazing views

struct ViewCounts {
  int nodes = 0, samples = 0, grazing = 0, occluded = 0, missed = 0;
};

// every 1 mm node over the nominal forearm's 120 x 70 mm (those on its edge
// 1e-6 mm inside), counted from the truth directly
ViewCounts count_views(const Skin& skin, const ScanParams& scan) {
  ViewCounts c;
  const Eigen::Vector3d camera = camera_of(scan);
  const auto inside = [](double v, double half) {
    return std::clamp(v, -half + 1e-6, half - 1e-6);
  };
  for (int j = 0; j <= 70; ++j) {
    for (int i = 0; i <= 120; ++i) {
      ++c.nodes;
      const auto top = skin_below(skin, kMm * inside(i - 60, 60), kMm * inside(j - 35, 35));
      if (!top) {
        ++c.missed;
        continue;
      }
      const double d = (top->point - camera).norm();
      const auto first = skin.truth->ray(camera, (top->point - camera) / d, d + 1e-6);
      if (first && first->distance < d - 1e-6) {
        ++c.occluded;
      } else if (incidence_deg(scan, top->point, top->normal) > scan.max_incidence_deg) {
        ++c.grazing;
      } else {
        ++c.samples;
      }
    }
  }
  return c;
}

void expect_no_grazing_vertex(const Skin& skin, const ScanParams& scan, const std::string& name) {
  const ViewCounts expected = count_views(skin, scan);
  const SkinScan s = scan_skin(scan, *skin.truth, skin.frame, 3);
  ::testing::Test::RecordProperty(name + "_grazing", s.grazing);
  ::testing::Test::RecordProperty(name + "_occluded", s.occluded);
  ::testing::Test::RecordProperty(name + "_samples", s.samples);
  EXPECT_GT(s.grazing, 0) << name;
  EXPECT_EQ(s.grid_nodes, expected.nodes) << name;
  EXPECT_EQ(s.grazing, expected.grazing) << name;
  EXPECT_EQ(s.occluded, expected.occluded) << name;
  EXPECT_EQ(s.samples, expected.samples) << name;
  EXPECT_EQ(s.missed, expected.missed) << name;
  // every rebuilt vertex in view: the true skin under it within the limit
  double worst = 0.0;
  for (int v = 0; v < s.surface.vertex_count(); ++v) {
    // (a rim vertex may have moved out past the extent onto its plane)
    const Eigen::Vector3d local = skin.frame.inverse() * s.surface.vertices.col(v);
    const auto truth = skin_below(skin, std::clamp(local.x(), -0.06 + 1e-9, 0.06 - 1e-9),
                                  std::clamp(local.y(), -0.035 + 1e-9, 0.035 - 1e-9));
    ASSERT_TRUE(truth) << name << ": no skin under vertex " << v;
    worst = std::max(worst, incidence_deg(scan, truth->point, truth->normal));
  }
  ::testing::Test::RecordProperty(name + "_largest_incidence_deg", std::to_string(worst));
  EXPECT_LE(worst, scan.max_incidence_deg + 0.1) << name << ": a rebuilt vertex out of view";
}

TEST(Scan, GrazingViewsGiveNoSamples) {
  const Skin skin;
  // from above with a narrow limit: the forearm's flanks graze
  ScanParams narrow = noise_free();
  narrow.max_incidence_deg = 30.0;
  expect_no_grazing_vertex(skin, narrow, "above_30deg");
  // low from the side: the far flank is hidden, the top grazes
  ScanParams side = noise_free();
  side.camera_mm = {450.0, 400.0, 200.0};
  expect_no_grazing_vertex(skin, side, "side");
}

// ---------------------------------------------------------------- 4. seeded

TEST(Scan, SameSeedSameMeshBitForBitOtherSeedDiffers) {
  const Skin skin;
  ScanParams scan = noise_free(2.5);
  scan.noise_std_mm = 0.1;
  const SkinScan a = scan_skin(scan, *skin.truth, skin.frame, 7);
  const SkinScan b = scan_skin(scan, *skin.truth, skin.frame, 7);
  const SkinScan c = scan_skin(scan, *skin.truth, skin.frame, 8);
  ASSERT_EQ(a.surface.vertex_count(), b.surface.vertex_count());
  EXPECT_EQ(0, std::memcmp(a.surface.vertices.data(), b.surface.vertices.data(),
                           sizeof(double) * a.surface.vertices.size()));
  EXPECT_EQ(0, std::memcmp(a.surface.normals.data(), b.surface.normals.data(),
                           sizeof(double) * a.surface.normals.size()));
  EXPECT_TRUE(a.surface.faces == b.surface.faces);
  // the same nodes are seen (the noise does not decide that), at other depths
  ASSERT_EQ(a.surface.vertex_count(), c.surface.vertex_count());
  EXPECT_TRUE(a.surface.faces == c.surface.faces);
  EXPECT_GT((a.surface.vertices - c.surface.vertices).cwiseAbs().maxCoeff(), 0.01 * kMm);
}

// ---------------------------------------------------------------- 5. refusals

TEST(Scan, ACameraThatSeesNoSkinIsRefusedWithTheReason) {
  const Skin skin;  // the forearm from z = 150 mm (its flat bottom) to about 180 mm
  ScanParams inside = noise_free();
  inside.camera_mm = {450.0, 0.0, 160.0};
  const std::string a = error_of([&] { scan_skin(inside, *skin.truth, skin.frame, 3); });
  EXPECT_NE(a.find("saw no surface to rebuild"), std::string::npos) << a;
  EXPECT_NE(a.find("faces away from it: the camera is inside"), std::string::npos) << a;

  ScanParams under = noise_free();
  under.camera_mm = {450.0, 0.0, 50.0};
  const std::string b = error_of([&] { scan_skin(under, *skin.truth, skin.frame, 3); });
  EXPECT_NE(b.find("saw no surface to rebuild"), std::string::npos) << b;
  EXPECT_NE(b.find("another part of the skin is in front"), std::string::npos) << b;

  // settings the plane fit cannot work with
  ScanParams small = noise_free();
  small.normal_radius_mm = 0.5;
  const std::string c = error_of([&] { scan_skin(small, *skin.truth, skin.frame, 3); });
  EXPECT_NE(c.find("normal_radius_mm"), std::string::npos) << c;
  RecordProperty("inside", a);
  RecordProperty("under", b);
}

}  // namespace
}  // namespace ppfc::app
