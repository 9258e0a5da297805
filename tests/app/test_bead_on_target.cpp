// bead_on_target measures each stretch of the intended bead against the bead
// laid for it (the samples whose segment lies within kCorrespondence of arc
// of it), as placement does: a print shifted by one raster line lands on the
// neighbouring line, and that is not on target.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "metrics/skin_metrics.hpp"

namespace ppfc::app {
namespace {

constexpr double mm = 1e-3;

// a raster on the flat skin z = 0 (normals up): `lines` lines of `length`
// along x, `spacing` apart in y, joined at alternate ends by a straight step
// along y, a point every 0.5 mm
IntendedPath flat_raster(int lines, double length, double spacing) {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < lines; ++i) {
    const double y = i * spacing, start = i % 2 ? length : 0.0;
    corners.emplace_back(start, y, 0.0);
    corners.emplace_back(length - start, y, 0.0);
  }
  std::vector<Eigen::Vector3d> points{corners.front()};
  for (std::size_t c = 1; c < corners.size(); ++c) {
    const Eigen::Vector3d a = corners[c - 1], b = corners[c];
    const int n = static_cast<int>(std::lround((b - a).norm() / (0.5 * mm)));
    for (int k = 1; k <= n; ++k) points.push_back(a + (b - a) * k / n);
  }
  IntendedPath path;
  path.points.resize(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k) {
    path.points.col(static_cast<Eigen::Index>(k)) = points[k];
  }
  path.normals = Eigen::Vector3d::UnitZ().replicate(1, path.points.cols());
  return path;
}

// the bead a robot lays while it follows the raster, `shift` off it on the
// skin: ten samples per segment, each naming the segment it was laid for
std::vector<BeadSample> bead_for(const IntendedPath& path, const Eigen::Vector3d& shift,
                                 double width) {
  std::vector<BeadSample> bead;
  for (Eigen::Index k = 0; k + 1 < path.points.cols(); ++k) {
    for (int i = 0; i < 10; ++i) {
      BeadSample s;
      s.t = 0.01 * static_cast<double>(bead.size());
      s.point =
          path.points.col(k) + (path.points.col(k + 1) - path.points.col(k)) * i / 10.0 + shift;
      s.axis = -Eigen::Vector3d::UnitZ();
      s.gap = 0.8 * mm;
      s.width = width;
      s.segment = static_cast<int>(k);
      bead.push_back(s);
    }
  }
  return bead;
}

TEST(BeadOnTarget, APrintShiftedByOneLineSpacingIsNotOnTarget) {
  // the nominal raster's shape: 14 lines of 28 mm, 2 mm apart, a 0.8 mm bead
  const IntendedPath path = flat_raster(14, 28 * mm, 2 * mm);
  const double w = 0.8 * mm;
  // on its lines: all of it
  EXPECT_NEAR(bead_on_target(bead_for(path, Eigen::Vector3d::Zero(), w), path, w), 1.0, 0.01);
  // one line spacing across: every line's bead on its neighbour's place.
  // Only where a line's end and the next line's start lie within
  // kCorrespondence of arc of each other is the neighbour's bead taken for
  // the line's own: a sample d before line i's end lies on line i + 1's
  // place 2 d + 2 mm of arc further on, within the 5 mm (and a segment's
  // 0.5 mm either side) for d up to 2 mm, then the bead's half width; at 13
  // line ends of the 418 mm raster that is 7.5 % at most
  const double shifted = bead_on_target(bead_for(path, Eigen::Vector3d(0, 2 * mm, 0), w), path, w);
  EXPECT_LT(shifted, 13 * (2.0 + 0.4) * mm / (14 * 28 * mm + 13 * 2 * mm));
  std::printf("shifted by one line spacing: on target %.4f\n", shifted);
  // half a width across: half of every line, and the steps between lines
  // (2 mm each, shifted along themselves) whole, as before
  const double lines = 14 * 28 * mm, steps = 13 * 2 * mm;
  EXPECT_NEAR(bead_on_target(bead_for(path, Eigen::Vector3d(0, 0.4 * mm, 0), w), path, w),
              (0.5 * lines + steps) / (lines + steps), 0.01);
}

TEST(BeadOnTarget, ASampleWithoutItsSegmentCountsAgainstTheWholePath) {
  // the same shifted print with no segments named: its bead covers the
  // neighbouring lines as any bead would: all but the first line, and of
  // the steps between lines (shifted off their places) what the lines' ends cover
  const IntendedPath path = flat_raster(14, 28 * mm, 2 * mm);
  const double w = 0.8 * mm, lines = 14 * 28 * mm, steps = 13 * 2 * mm;
  std::vector<BeadSample> bead = bead_for(path, Eigen::Vector3d(0, 2 * mm, 0), w);
  for (BeadSample& s : bead) s.segment = -1;
  const double covered = bead_on_target(bead, path, w);
  EXPECT_GT(covered, (lines - 28 * mm - steps) / (lines + steps));
  EXPECT_LT(covered, (lines + steps - 28 * mm) / (lines + steps));
}

}  // namespace
}  // namespace ppfc::app
