// What the skin got, in the skin's frame: bead placement along the skin, the
// intended bead's area covered, the true gap and the true angle, on synthetic
// geometry whose answers are known.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>

#include "metrics/skin_metrics.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

constexpr double mm = 1e-3;
constexpr double target_gap = 0.8 * mm;
const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();

using Curve = std::function<Eigen::Vector3d(double)>;

// the default sampling's lateral resolution as a fraction of the width: a
// bead edge along the path lands within half a bin of a bin's centre
const double half_bin = 0.5 / BeadOnTargetSampling{}.lateral_bins;

// points of curve(s) from s0 to s1, spacing apart (the last at s1)
Eigen::Matrix3Xd points_along(const Curve& curve, double s0, double s1, double spacing) {
  const int n = static_cast<int>(std::ceil((s1 - s0) / spacing - 1e-9)) + 1;
  Eigen::Matrix3Xd p(3, n);
  for (int k = 0; k < n; ++k) p.col(k) = curve(std::min(s1, s0 + k * spacing));
  return p;
}

// a path on the flat skin z = 0 (normals up), a point every 0.5 mm
IntendedPath flat_path(const Curve& curve, double length) {
  IntendedPath path;
  path.points = points_along(curve, 0, length, 0.5 * mm);
  path.normals = up.replicate(1, path.points.cols());
  return path;
}

Eigen::Vector3d along_x(double s) { return {s, 0, 0}; }

// a bead sample with the nozzle along -up at the target gap
BeadSample sample_at(const Eigen::Vector3d& p, double width, double t = 0) {
  BeadSample s;
  s.t = t;
  s.point = p;
  s.axis = -up;
  s.gap = target_gap;
  s.width = width;
  return s;
}

// a bead laid along curve(s) from s0 to s1, a sample every 0.05 mm (a 400 mm
// path at 8000 samples)
std::vector<BeadSample> bead_along(const Curve& curve, double s0, double s1, double width) {
  const Eigen::Matrix3Xd p = points_along(curve, s0, s1, 0.05 * mm);
  std::vector<BeadSample> bead;
  for (Eigen::Index k = 0; k < p.cols(); ++k) bead.push_back(sample_at(p.col(k), width, 0.01 * k));
  return bead;
}

// a point of a polyline at arc length s
Eigen::Vector3d point_at_arc(const Eigen::Matrix3Xd& v, double s) {
  for (Eigen::Index k = 0; k + 1 < v.cols(); ++k) {
    const double len = (v.col(k + 1) - v.col(k)).norm();
    if (s <= len || k + 2 == v.cols()) {
      return v.col(k) + std::min(1.0, s / len) * (v.col(k + 1) - v.col(k));
    }
    s -= len;
  }
  return v.col(v.cols() - 1);
}

double polyline_length(const Eigen::Matrix3Xd& v) {
  double len = 0;
  for (Eigen::Index k = 0; k + 1 < v.cols(); ++k) len += (v.col(k + 1) - v.col(k)).norm();
  return len;
}

TEST(SkinMetrics, SidewaysOffsetOnAFlatSkin) {
  // 1 mm intended bead along a 40 mm straight path; the bead as wide, e beside it
  const double w = 1 * mm, length = 40 * mm;
  const IntendedPath path = flat_path(along_x, length);
  for (double e : {0.0, 0.1 * mm, 0.3 * mm, 0.55 * mm, 0.8 * mm, 1.0 * mm, 1.3 * mm}) {
    const auto beside = [e](double s) { return Eigen::Vector3d(s, e, 0); };
    const SkinMetrics m = skin_metrics(bead_along(beside, 0, length, w), path, target_gap, w);
    EXPECT_NEAR(m.bead_placement_rms_mm, e / mm, 1e-9) << "e " << e / mm << " mm";
    EXPECT_NEAR(m.bead_placement_max_mm, e / mm, 1e-9) << "e " << e / mm << " mm";
    const double expected = std::max(0.0, (w - e) / w);
    EXPECT_NEAR(m.bead_on_target, expected, half_bin + 1e-9) << "e " << e / mm << " mm";
    std::cout << "offset " << e / mm << " mm: bead_on_target " << m.bead_on_target << " (exact "
              << expected << ")\n";
    // lifted off the plane by 0.1 mm along the normal: placement unchanged
    const auto lifted = [e](double s) { return Eigen::Vector3d(s, e, 0.1 * mm); };
    const SkinMetrics l = skin_metrics(bead_along(lifted, 0, length, w), path, target_gap, w);
    EXPECT_NEAR(l.bead_placement_rms_mm, e / mm, 1e-9) << "lifted, e " << e / mm << " mm";
    EXPECT_NEAR(l.bead_placement_max_mm, e / mm, 1e-9) << "lifted, e " << e / mm << " mm";
  }
}

TEST(SkinMetrics, ABeadThatLagsLosesOnlyTheEnd) {
  // the bead starts at the start but ends 5 mm short: it lies on the path
  // (placement 0); uncovered is the last 5 mm less the round end's half disc
  const double w = 1 * mm, length = 40 * mm, lag = 5 * mm;
  const IntendedPath path = flat_path(along_x, length);
  const SkinMetrics m = skin_metrics(bead_along(along_x, 0, length - lag, w), path, target_gap, w);
  EXPECT_NEAR(m.bead_placement_rms_mm, 0.0, 1e-12);
  EXPECT_NEAR(m.bead_placement_max_mm, 0.0, 1e-12);
  const double expected = 1 - (lag * w - M_PI * w * w / 8) / (length * w);
  EXPECT_NEAR(m.bead_on_target, expected, 1e-3);
  std::cout << "lag 5 mm: bead_on_target " << m.bead_on_target << " (exact " << expected << ")\n";
}

// a cylinder of radius 40 mm about the x axis
constexpr double radius = 40 * mm;
Eigen::Vector3d radial(double angle) { return {0, std::sin(angle), std::cos(angle)}; }

TEST(SkinMetrics, AcrossACylinderTheNormalPartIsRemoved) {
  // the intended path: a circle across the cylinder (-60 to 60 deg, a point
  // every 0.5 mm of arc), normals radial
  const double w = 1 * mm, arc = radius * 2 * M_PI / 3;
  const Curve circle = [](double s) -> Eigen::Vector3d {
    return radius * radial(s / radius - M_PI / 3);
  };
  IntendedPath path;
  path.points = points_along(circle, 0, arc, 0.5 * mm);
  path.normals.resize(3, path.points.cols());
  for (Eigen::Index k = 0; k < path.points.cols(); ++k) {
    path.normals.col(k) = path.points.col(k).normalized();
  }
  // sideways on the surface is along the cylinder's axis; the bead lies on the
  // true circle (off the intended chords by up to their sagitta, 0.8 um) and
  // is lifted h = 0.1 mm along the radius. Between vertices the interpolated
  // normal turns away from the chord's own by up to half the angle between
  // vertices, a = 0.5 mm / R / 2, so up to h a of the lift is left along the
  // skin, at right angles to e: placement is e + (h a)^2 / (2 e) at most.
  const double h = 0.1 * mm, a = 0.5 * mm / radius / 2;
  for (double e : {0.2 * mm, 0.5 * mm}) {
    const Curve lifted = [e, h](double s) -> Eigen::Vector3d {
      return Eigen::Vector3d(e, 0, 0) + (radius + h) * radial(s / radius - M_PI / 3);
    };
    const SkinMetrics m = skin_metrics(bead_along(lifted, 0, arc, w), path, target_gap, w);
    const double second_order = std::pow(h * a, 2) / (2 * e);
    EXPECT_GE(m.bead_placement_rms_mm, e / mm - 1e-12) << "e " << e / mm << " mm";
    EXPECT_LE(m.bead_placement_max_mm, (e + second_order) / mm + 1e-12) << "e " << e / mm << " mm";
    // on the surface (not lifted) it covers as on a flat skin
    const Curve on = [e](double s) -> Eigen::Vector3d {
      return Eigen::Vector3d(e, 0, 0) + radius * radial(s / radius - M_PI / 3);
    };
    const SkinMetrics c = skin_metrics(bead_along(on, 0, arc, w), path, target_gap, w);
    EXPECT_NEAR(c.bead_on_target, (w - e) / w, half_bin + 1e-9) << "e " << e / mm << " mm";
  }
}

TEST(SkinMetrics, AroundACylinderPlacementIsTheSineOfTheArc) {
  // the intended path along the cylinder's top line; the bead offset around
  // the circumference by an arc e. Along the skin it is R sin(e / R) from the
  // path, e less e^3 / (6 R^2): the chord (2 R sin(e / 2R)), which keeps the
  // part along the normal, would read more
  const double w = 1 * mm, length = 40 * mm;
  IntendedPath path = flat_path([](double s) { return Eigen::Vector3d(s, 0, radius); }, length);
  for (double e : {0.5 * mm, 2 * mm, 5 * mm}) {
    const Curve around = [e](double s) -> Eigen::Vector3d {
      return Eigen::Vector3d(s, 0, 0) + radius * radial(e / radius);
    };
    const SkinMetrics m = skin_metrics(bead_along(around, 0, length, w), path, target_gap, w);
    const double along_skin = radius * std::sin(e / radius);
    EXPECT_NEAR(m.bead_placement_rms_mm, along_skin / mm, 1e-9) << "e " << e / mm << " mm";
    EXPECT_NEAR(m.bead_placement_max_mm, along_skin / mm, 1e-9) << "e " << e / mm << " mm";
    // the 1e-9 mm above tells the sine from the chord and from the arc, which
    // lie 1e-5 mm and more from it at the smallest e
    const double chord = 2 * radius * std::sin(e / (2 * radius));
    EXPECT_GT(std::abs(m.bead_placement_rms_mm - chord / mm), 1e3 * 1e-9) << "e " << e / mm;
    EXPECT_GT(std::abs(m.bead_placement_rms_mm - e / mm), 1e3 * 1e-9) << "e " << e / mm;
  }
}

TEST(SkinMetrics, HalfTheWidthCoversHalfAndAnInterruptionLosesItsArea) {
  const double w = 1 * mm, length = 40 * mm;
  const IntendedPath path = flat_path(along_x, length);
  EXPECT_NEAR(bead_on_target(bead_along(along_x, 0, length, 0.5 * w), path, w), 0.5, 1e-9);

  // no samples from 20 to 22 mm: the 2 mm gap less the two round ends' half discs
  std::vector<BeadSample> bead = bead_along(along_x, 0, 20 * mm, w);
  const std::vector<BeadSample> after = bead_along(along_x, 22 * mm, length, w);
  bead.insert(bead.end(), after.begin(), after.end());
  const double expected = 1 - (2 * mm * w - M_PI * w * w / 4) / (length * w);
  const double interrupted = bead_on_target(bead, path, w);
  EXPECT_NEAR(interrupted, expected, 1e-3);
  std::cout << "2 mm interruption: bead_on_target " << interrupted << " (exact " << expected
            << ")\n";

  // the same with samples there of zero width: they cover nothing and break the bead
  std::vector<BeadSample> dry = bead_along(along_x, 0, length, w);
  for (BeadSample& s : dry) {
    if (s.point.x() > 20 * mm + 1e-9 && s.point.x() < 22 * mm - 1e-9) s.width = 0;
  }
  EXPECT_NEAR(bead_on_target(dry, path, w), interrupted, 1e-12);
}

TEST(SkinMetrics, TrueGapAndTrueAngle) {
  // the axis tilted by 2 deg about the lateral direction (y); gaps 0.9 and 0.7 mm
  const double w = 1 * mm, length = 40 * mm;
  const IntendedPath path = flat_path(along_x, length);
  std::vector<BeadSample> bead = bead_along(along_x, 0, length, w);
  const Eigen::Vector3d tilted =
      Eigen::AngleAxisd(2 * M_PI / 180, Eigen::Vector3d::UnitY()) * (-up);
  for (size_t i = 0; i < bead.size(); ++i) {
    bead[i].axis = tilted;
    bead[i].gap = i % 2 ? 0.7 * mm : 0.9 * mm;
  }
  const SkinMetrics m = skin_metrics(bead, path, target_gap, w);
  EXPECT_NEAR(m.true_angle_rms_deg, 2.0, 1e-9);
  EXPECT_NEAR(m.true_angle_max_deg, 2.0, 1e-9);
  EXPECT_NEAR(m.true_gap_rms_error_mm, 0.1, 1e-9);
  EXPECT_NEAR(m.true_gap_max_error_mm, 0.1, 1e-9);
  EXPECT_NEAR(m.bead_placement_max_mm, 0.0, 1e-12);

  // a nozzle 0.2 mm inside the skin is 1 mm from the target
  bead[0].gap = -0.2 * mm;
  EXPECT_NEAR(skin_metrics(bead, path, target_gap, w).true_gap_max_error_mm, 1.0, 1e-9);
}

// a raster of `lines` lines `length` long, `pitch` apart, joined at
// alternate ends, a vertex every 0.5 mm
Eigen::Matrix3Xd raster(int lines, double length, double pitch) {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < lines; ++i) {
    const double y = i * pitch, x0 = i % 2 ? length : 0, x1 = i % 2 ? 0 : length;
    corners.emplace_back(x0, y, 0);
    corners.emplace_back(x1, y, 0);
  }
  std::vector<Eigen::Vector3d> v{corners.front()};
  for (size_t c = 1; c < corners.size(); ++c) {
    const Eigen::Vector3d a = corners[c - 1], b = corners[c];
    const int n = static_cast<int>(std::round((b - a).norm() / (0.5 * mm)));
    for (int k = 1; k <= n; ++k) v.push_back(a + (b - a) * k / n);
  }
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(v.size()));
  for (size_t k = 0; k < v.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = v[k];
  return out;
}

TEST(SkinMetrics, ARasterFollowedExactly) {
  // 5 lines of 20 mm, 2 mm apart; the bead on the raster's polyline, through
  // its corners. The turns cost nothing: the round joints cover the strips'
  // overlap inside each turn (counted twice, covered twice), and the square
  // wedge outside a turn is not intended area.
  const double w = 1 * mm;
  IntendedPath path;
  path.points = raster(5, 20 * mm, 2 * mm);
  path.normals = up.replicate(1, path.points.cols());
  const Curve on = [&](double s) { return point_at_arc(path.points, s); };
  const double length = polyline_length(path.points);
  const SkinMetrics m = skin_metrics(bead_along(on, 0, length, w), path, target_gap, w);
  EXPECT_NEAR(m.bead_placement_rms_mm, 0.0, 1e-12);
  EXPECT_NEAR(m.bead_placement_max_mm, 0.0, 1e-12);
  EXPECT_NEAR(m.bead_on_target, 1.0, 1e-12);
}

TEST(SkinMetrics, ASampleThatNamesItsSegmentIsNotTakenForTheNextLine) {
  // a bead 1.2 mm off the first line of a raster 2 mm apart, towards the
  // second: the nearest line is the second (0.8 mm), the one it was printing
  // the first (1.2 mm)
  IntendedPath path;
  path.points = raster(3, 20 * mm, 2 * mm);
  path.normals = up.replicate(1, path.points.cols());
  std::vector<BeadSample> bead;
  for (int k = 8; k < 32; ++k) {
    BeadSample s = sample_at(path.points.col(k) + Eigen::Vector3d(0, 1.2 * mm, 0), 0.8 * mm);
    bead.push_back(s);
    bead.back().segment = k;
  }
  EXPECT_NEAR(skin_metrics(bead, path, target_gap, 0.8 * mm).bead_placement_rms_mm, 1.2, 1e-9);
  for (BeadSample& s : bead) s.segment = -1;
  EXPECT_NEAR(skin_metrics(bead, path, target_gap, 0.8 * mm).bead_placement_rms_mm, 0.8, 1e-9);
}

// a bead wavering sideways by 0.2 mm and in width between 0.8 and 1.1 mm
std::vector<BeadSample> wavering_bead(double length) {
  const Curve wave = [](double s) {
    return Eigen::Vector3d(s, 0.2 * mm * std::sin(2 * M_PI * s / (20 * mm)), 0);
  };
  std::vector<BeadSample> bead = bead_along(wave, 0, length, 1 * mm);
  for (BeadSample& s : bead) {
    s.width = (0.95 + 0.15 * std::sin(2 * M_PI * s.point.x() / (7 * mm))) * mm;
  }
  return bead;
}

TEST(SkinMetrics, HalvingTheSamplingChangesLittle) {
  const double w = 1 * mm, length = 40 * mm;
  const IntendedPath path = flat_path(along_x, length);
  const std::vector<BeadSample> bead = wavering_bead(length);
  const BeadOnTargetSampling coarse;
  BeadOnTargetSampling fine = coarse;
  fine.step /= 2;
  fine.lateral_bins *= 2;
  const double a = bead_on_target(bead, path, w, coarse), b = bead_on_target(bead, path, w, fine);
  std::cout << "wavering bead: bead_on_target " << a << ", at half the sampling " << b << "\n";
  EXPECT_NEAR(a, b, 2e-3);
  EXPECT_GT(a, 0.7);
  EXPECT_LT(a, 0.95);
}

// whether q is within r(s) of a segment's point c(s), s sampled finely
bool brute_force_covered(const std::vector<BeadSample>& bead, const Eigen::Vector3d& q,
                         double join) {
  for (size_t i = 0; i < bead.size(); ++i) {
    const BeadSample &a = bead[i], &b = i + 1 < bead.size() ? bead[i + 1] : bead[i];
    if (!(a.width > 0)) continue;
    const bool joined = i + 1 < bead.size() && b.width > 0 && (b.point - a.point).norm() < join;
    const int n = joined ? 400 : 0;
    for (int k = 0; k <= n; ++k) {
      const double f = n ? static_cast<double>(k) / n : 0.0;
      const double r = 0.5 * ((1 - f) * a.width + f * b.width);
      if ((q - (a.point + f * (b.point - a.point))).norm() <= r) return true;
    }
  }
  return false;
}

TEST(SkinMetrics, CoverageMatchesBruteForceOverTaperedSegments) {
  // samples 0.3 to 1.2 mm apart (a fifth of the steps over the join
  // distance) at random places across the path, of random widths up to
  // 1.4 mm or none: the union of discs along each segment (400 of them) on
  // the same grid by brute force, equal to within a sample
  const unsigned seed = 7;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.3 * mm, 1.2 * mm), side(-0.5 * mm, 0.5 * mm),
      width(0, 1.4 * mm);
  const double w = 1 * mm, length = 10 * mm;
  const IntendedPath path = flat_path(along_x, length);
  std::vector<BeadSample> bead;
  for (double x = -0.5 * mm; x < length + 0.5 * mm; x += step(rng)) {
    bead.push_back(
        sample_at(Eigen::Vector3d(x, side(rng), 0), width(rng) > 0.1 * mm ? width(rng) : 0));
  }
  const BeadOnTargetSampling sampling;
  const int pieces = static_cast<int>(std::ceil(0.5 * mm / sampling.step - 1e-9));
  const int bins = sampling.lateral_bins;
  int covered = 0, total = 0;
  for (Eigen::Index k = 0; k + 1 < path.points.cols(); ++k) {
    for (int i = 0; i < pieces; ++i) {
      for (int j = 0; j < bins; ++j) {
        const Eigen::Vector3d p =
            path.points.col(k) + (i + 0.5) / pieces * (path.points.col(k + 1) - path.points.col(k));
        const Eigen::Vector3d q = p + ((j + 0.5) / bins - 0.5) * w * Eigen::Vector3d::UnitY();
        covered += brute_force_covered(bead, q, sampling.join_distance) ? 1 : 0;
        ++total;
      }
    }
  }
  const double expected = static_cast<double>(covered) / total;
  EXPECT_NEAR(bead_on_target(bead, path, w), expected, 1.0 / total) << "seed " << seed;
  EXPECT_GT(expected, 0.3) << "seed " << seed;
  EXPECT_LT(expected, 0.95) << "seed " << seed;
}

TEST(SkinMetrics, AnEmptyBeadGivesZeros) {
  const IntendedPath path = flat_path(along_x, 10 * mm);
  const SkinMetrics m = skin_metrics({}, path, target_gap, 1 * mm);
  EXPECT_EQ(m.bead_placement_rms_mm, 0);
  EXPECT_EQ(m.bead_placement_max_mm, 0);
  EXPECT_EQ(m.bead_on_target, 0);
  EXPECT_EQ(m.true_gap_rms_error_mm, 0);
  EXPECT_EQ(m.true_gap_max_error_mm, 0);
  EXPECT_EQ(m.true_angle_rms_deg, 0);
  EXPECT_EQ(m.true_angle_max_deg, 0);
  // samples of zero width: measured, but nothing covered
  std::vector<BeadSample> dry = bead_along(along_x, 0, 10 * mm, 0);
  dry[3].point.y() = 0.3 * mm;
  const SkinMetrics d = skin_metrics(dry, path, target_gap, 1 * mm);
  EXPECT_EQ(d.bead_on_target, 0);
  EXPECT_NEAR(d.bead_placement_max_mm, 0.3, 1e-9);
}

TEST(SkinMetrics, RefusesABadIntendedPath) {
  const std::vector<BeadSample> bead = bead_along(along_x, 0, 10 * mm, 1 * mm);
  IntendedPath path = flat_path(along_x, 10 * mm);
  EXPECT_THROW(skin_metrics(bead, path, target_gap, 0), Error);
  IntendedPath one{path.points.leftCols(1), path.normals.leftCols(1)};
  EXPECT_THROW(skin_metrics(bead, one, target_gap, 1 * mm), Error);
  path.normals = path.normals.leftCols(5).eval();
  EXPECT_THROW(skin_metrics(bead, path, target_gap, 1 * mm), Error);
}

TEST(SkinMetrics, AFourHundredMillimetrePathAtEightThousandSamples) {
  // a 400 mm path, the bead wavering sideways by 0.2 mm over 20 mm at a
  // sample every 0.05 mm (8001): placement rms 0.2 / sqrt(2) mm; covered
  // about 1 - mean |offset| / w = 1 - 0.4 / pi. Its time is printed, not asserted.
  const double w = 1 * mm, length = 400 * mm;
  const IntendedPath path = flat_path(along_x, length);
  const std::vector<BeadSample> bead = [&] {
    std::vector<BeadSample> b = wavering_bead(length);
    for (BeadSample& s : b) s.width = w;
    return b;
  }();
  ASSERT_EQ(bead.size(), 8001u);
  const auto start = std::chrono::steady_clock::now();
  const SkinMetrics m = skin_metrics(bead, path, target_gap, w);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "skin_metrics on 400 mm, " << bead.size() << " samples: " << seconds << " s\n";
  EXPECT_NEAR(m.bead_placement_rms_mm, 0.2 / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(m.bead_placement_max_mm, 0.2, 1e-4);
  EXPECT_NEAR(m.bead_on_target, 1 - 0.4 / M_PI, 5e-3);
}

}  // namespace
}  // namespace ppfc::app
