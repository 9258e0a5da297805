// The truth on a moving skin (run/truth.hpp) against references of its own:
//   - signed_gap on a slab whose answers are its geometry: positive over it,
//     negative inside it (the way back along the axis), NaN off it;
//   - nozzle_truth: the nozzle taken back to the rest skin by the skin's offset;
//   - MovingAchievablePath on a sloped slab, where a sideways move changes
//     the height under the path: the moved path is the rest one lifted by
//     the slope's rise, computed here;
//   - in closed loop on a drifting, turned skin: every deposit point, the true
//     gap and the bead's placement recomputed from the trace's joint angles
//     (forward kinematics here), the drift (its key, turned into the base
//     frame here) and a brute-force ray cast on the true skin's triangles.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "metrics/polyline_distance.hpp"
#include "ppfc/robot_model.hpp"
#include "run/runner.hpp"
#include "run/truth.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "skin_test_support.hpp"
#include "surface/mesh.hpp"
#include "surface/skin.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app {
namespace {

using Eigen::Vector3d;
constexpr double mm = 1e-3;

// a slab over [-20, 20] mm^2: its top z = slope y (a grid, vertex normals of
// its own), its bottom at z = -10 mm, closed by four walls
TriangleMesh slab(double slope) {
  const int n = 20;
  const double h = 20 * mm, bottom = -10 * mm;
  std::vector<Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  const auto at = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double x = -h + 2 * h * i / n, y = -h + 2 * h * j / n;
      v.emplace_back(x, y, slope * y);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      f.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      f.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  const auto quad = [&](const Vector3d& a, const Vector3d& b, const Vector3d& c,
                        const Vector3d& d) {
    const int first = static_cast<int>(v.size());
    for (const Vector3d& corner : {a, b, c, d}) v.push_back(corner);
    f.emplace_back(first, first + 1, first + 2);
    f.emplace_back(first, first + 2, first + 3);
  };
  const Vector3d t0(-h, -h, -slope * h), t1(h, -h, -slope * h), t2(h, h, slope * h),
      t3(-h, h, slope * h);
  const auto down = [bottom](Vector3d p) { return Vector3d(p.x(), p.y(), bottom); };
  quad(down(t0), down(t3), down(t2), down(t1));
  quad(t0, down(t0), down(t1), t1);
  quad(t1, down(t1), down(t2), t2);
  quad(t2, down(t2), down(t3), t3);
  quad(t3, down(t3), down(t0), t0);
  TriangleMesh m;
  m.vertices.resize(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) m.vertices.col(static_cast<Eigen::Index>(i)) = v[i];
  m.faces.resize(3, static_cast<Eigen::Index>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i) m.faces.col(static_cast<Eigen::Index>(i)) = f[i];
  m.normals = vertex_normals(m.vertices, m.faces);
  return m;
}

TEST(MovingTruth, SignedGapIsPositiveOverTheSkinNegativeInsideAndNaNOffIt) {
  const SurfaceQuery skin(slab(0.0));
  const Vector3d down(0, 0, -1);
  EXPECT_NEAR(signed_gap(skin, Vector3d(1 * mm, 2 * mm, 0.8 * mm), down), 0.8 * mm, 1e-15);
  // inside: the bottom is the first face met, left from inside; the gap is
  // the way back up to the top
  EXPECT_NEAR(signed_gap(skin, Vector3d(1 * mm, 2 * mm, -0.3 * mm), down), -0.3 * mm, 1e-15);
  // a tilted axis: the distance along it
  const Vector3d tilted = Vector3d(0.3, 0, -1).normalized();
  EXPECT_NEAR(signed_gap(skin, Vector3d(0, 0, 0.8 * mm), tilted), 0.8 * mm / -tilted.z(), 1e-15);
  EXPECT_NEAR(signed_gap(skin, Vector3d(0, 0, -0.5 * mm), tilted), -0.5 * mm / -tilted.z(), 1e-15);
  // beside the slab, and pointing away from it
  EXPECT_TRUE(std::isnan(signed_gap(skin, Vector3d(30 * mm, 0, 1 * mm), down)));
  EXPECT_TRUE(std::isnan(signed_gap(skin, Vector3d(0, 0, 1 * mm), -down)));
}

TEST(MovingTruth, TheNozzlesTruthIsTakenBackToTheRestSkinByItsOffset) {
  const SurfaceQuery skin(slab(0.2));
  Eigen::Isometry3d nozzle = Eigen::Isometry3d::Identity();
  nozzle.linear() = Eigen::AngleAxisd(M_PI, Vector3d::UnitX()).toRotationMatrix();  // z down
  nozzle.translation() = Vector3d(2 * mm, 3 * mm, 2 * mm);
  const Vector3d offset(0.5 * mm, -1.5 * mm, 0.4 * mm);
  const NozzleTruth t = nozzle_truth(skin, nozzle, offset);
  EXPECT_NEAR((t.tip - (nozzle.translation() - offset)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((t.axis - Vector3d(0, 0, -1)).norm(), 0.0, 1e-15);
  // the moved skin's top under the nozzle: 0.2 (y - o_y) + o_z
  const double top = 0.2 * (3 * mm - offset.y()) + offset.z();
  EXPECT_NEAR(t.gap, 2 * mm - top, 1e-12);
}

TEST(MovingTruth, TheMovingAchievablePathRisesWithTheSkinUnderIt) {
  // a path along x on the sloped top at y = 2 mm, normals down (into the skin)
  const double slope = 0.2, y = 2 * mm, h = 0.8 * mm;
  const int n = 21;
  Eigen::Matrix3Xd points(3, n), normals(3, n), rest(3, n);
  for (int k = 0; k < n; ++k) {
    points.col(k) = Vector3d(-10 * mm + k * mm, y, slope * y);
    normals.col(k) = Vector3d(0, 0, -1);
    rest.col(k) = points.col(k) - h * normals.col(k);
  }
  const Path path(points, normals);
  const SurfaceQuery skin(slab(slope));
  const MovingAchievablePath moving(path, rest, skin, h);
  // the skin moved by o: under a path point (x, y) its top is slope (y - o_y) + o_z,
  // so the achievable point rises by o_z - slope o_y
  const Vector3d offset(0.7 * mm, 1.0 * mm, -0.3 * mm);
  const double rise = offset.z() - slope * offset.y();
  for (double dz : {0.0, 0.05 * mm, -0.12 * mm}) {
    const Vector3d p(0.35 * mm, y, slope * y + h + rise + dz);
    EXPECT_NEAR(moving.distance(p, offset), std::abs(dz), 1e-12) << "dz " << dz;
    EXPECT_NEAR(moving.distance(p, Vector3d::Zero()), std::abs(rise + dz), 1e-12);
    // taken back by the path's own move: the same place against the rest path
    EXPECT_NEAR((moving.to_rest(p, offset) - (p - Vector3d(0, 0, rise))).norm(), 0.0, 1e-12);
  }
  // a move along the slab's level lines (x) leaves the path where it was
  EXPECT_NEAR(moving.distance(rest.col(5), Vector3d(1.5 * mm, 0, 0)), 0.0, 1e-12);
}

// ---- in closed loop ----

TEST(MovingTruth, OnADriftingSkinTheTruthIsTheTracesNozzleAgainstTheMovedSkin) {
  // PPFC+ on the short raster, no calibration error, the skin turned 20 deg
  // about z and drifting 3 mm/min across the arm and 1 mm/min down (0.6 mm
  // across in the run: a third of the line spacing)
  Scenario s = load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml");
  apply_overlay(s, std::string(PPFC_SOURCE_DIR) + "/scenarios/tuned/plus.yaml");
  for (const char* set : {"calibration.translation_mm=[0,0,0]", "calibration.rotation_deg=[0,0,0]",
                          "skin.orientation_deg=[0,0,20]", "patient.drift_mm_per_min=[0,3,-1]"}) {
    apply_override_string(s, set);
  }
  validate_scenario(s, "test");
  const World w = build_world(s);
  RunOptions options;
  options.quiet = true;
  options.keep_trace = true;
  const RunResult r = run_world(w, options);
  ASSERT_EQ(r.metrics.outcome, Outcome::completed);
  // the drift in the base frame: the skin frame's yaw of 20 deg, turned here
  const double yaw = 20 * M_PI / 180;
  const Vector3d drift_skin(0, 3 * mm / 60, -1 * mm / 60);
  const Vector3d drift(std::cos(yaw) * drift_skin.x() - std::sin(yaw) * drift_skin.y(),
                       std::sin(yaw) * drift_skin.x() + std::cos(yaw) * drift_skin.y(),
                       drift_skin.z());
  // the true skin's triangles near the print (within 10 mm of the path's box)
  Eigen::AlignedBox3d box;
  for (Eigen::Index k = 0; k < w.intended.points.cols(); ++k) box.extend(w.intended.points.col(k));
  box.min() -= Vector3d::Constant(10 * mm);
  box.max() += Vector3d::Constant(10 * mm);
  const std::vector<Eigen::Matrix3d> triangles = test_skin::triangles_in(w.true_skin, box);
  ASSERT_GT(triangles.size(), 100u);
  const RobotModel model = RobotModel::from_urdf_file(s.robot.urdf, "panda_link0", "panda_tool");
  Kinematics kin(model.dof());
  const PolylineDistance intended(w.intended.points);
  double worst_point = 0, worst_gap = 0, gap_sq = 0, across_sq = 0;
  for (const DepositPoint& d : r.deposit) {
    // the drift across the intended line there: where the bead lands off it
    const int k = intended.closest(d.point).segment;
    const Vector3d along = (w.intended.points.col(k + 1) - w.intended.points.col(k)).normalized();
    across_sq +=
        std::pow((drift * d.t).dot(w.intended.normals.col(k).cross(along).normalized()), 2);
    const TraceRow& row = r.trace.at(d.row);
    forward_kinematics(model, row.q, kin);
    const Vector3d tip = kin.p - drift * row.t;  // the nozzle on the skin at rest
    const double gap = test_skin::brute_ray(triangles, tip, kin.n);
    ASSERT_TRUE(std::isfinite(gap)) << "t " << row.t;
    worst_gap = std::max(worst_gap, std::abs(gap - d.gap));
    worst_point = std::max(worst_point, (tip + gap * kin.n - d.point).norm());
    gap_sq += std::pow((gap - s.layer_height.target_mm * mm) / mm, 2);
  }
  ASSERT_GT(r.deposit.size(), 400u);  // 478
  const double gap_rms = std::sqrt(gap_sq / r.deposit.size());
  RecordProperty("recomputed_true_gap_rms_mm", std::to_string(gap_rms));
  RecordProperty("true_gap_rms_error_mm", std::to_string(r.metrics.true_gap_rms_error_mm));
  // the trace's angles to 17 digits, the same triangles: rounding only
  EXPECT_LT(worst_gap, 1e-10);
  EXPECT_LT(worst_point, 1e-10);
  EXPECT_NEAR(r.metrics.true_gap_rms_error_mm, gap_rms, 1e-9);
  // the gap the loop holds on a skin that drops 1 mm/min away: the loop's
  // lag of the drop's rate, 1/60 mm/s / 25 1/s = 0.7 um, under its noise
  // (measured 0.0047 mm)
  EXPECT_LT(gap_rms, 0.007);
  // what the skin got against what the robot believes: the drift across the
  // lines is the bead's placement error (0.6 mm at the end), the robot sees none
  const double across_rms = std::sqrt(across_sq / r.deposit.size()) / mm;
  RecordProperty("drift_across_rms_mm", std::to_string(across_rms));
  RecordProperty("bead_placement_rms_mm", std::to_string(r.metrics.bead_placement_rms_mm));
  RecordProperty("tracking_rms_mm", std::to_string(r.metrics.tracking_rms_mm));
  EXPECT_NEAR(r.metrics.bead_placement_rms_mm, across_rms, 0.1 * across_rms);
  EXPECT_LT(r.metrics.tracking_rms_mm, 0.0071);  // measured 0.0048 mm
}

}  // namespace
}  // namespace ppfc::app
