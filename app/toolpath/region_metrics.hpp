#pragma once

// The geometric metrics of a print over a region, measured on a skin (the
// true one, for a run), that need no closed loop:
//
// - coverage: the bead is every point of the skin within half a bead width
//   (in space; along the skin that differs by w^3 k^2 / 24 on a skin of
//   curvature k) of a bead centre line, the width the bead's own there. The skin over the region
//   and around it is sampled on a grid of the skin frame's plane, each sample weighted by its area
//   on the skin (the cell's over the cosine of the skin's tilt): coverage is the covered share of
//   the region's area, overfill the bead's area outside the region over the region's area.
// - line spacing: for each point of a line (not within end_margin of its
//   ends), the distance along the skin to the foot of its perpendicular on
//   the neighbouring line (the chord c between them lengthened to the arc
//   c (a / 2) / sin(a / 2), a the angle between the skin's normals at both
//   ends: exact across a cylinder), its mean and rms error against a target.

#include <Eigen/Core>
#include <vector>

#include "toolpath/region.hpp"
#include "toolpath/skin_chart.hpp"

namespace ppfc::app {

struct Coverage {
  double region_area = 0.0;    // on the skin, m^2
  double covered_area = 0.0;   // of the region, m^2
  double overfill_area = 0.0;  // bead outside the region, m^2
  double coverage = 0.0;       // covered / region
  double overfill_fraction = 0.0;
};

// a bead's centre line on the skin (skin frame, m) and its width at each
// point (m; between points it changes linearly, 0: no bead there)
struct BeadLine {
  Eigen::Matrix3Xd points;
  std::vector<double> widths;
};

// The skin over the region and the beads sampled on a grid of the skin
// frame's plane (cell centres `sample_spacing` apart); a sample is covered
// when it lies within half the bead's width there of a segment of a bead
// (each segment marks the samples around it). Throws ppfc::Error on a
// spacing <= 0 or widths that do not match their points.
Coverage bead_coverage(const PrintRegion& region, const std::vector<BeadLine>& beads,
                       const SkinChart& skin, double sample_spacing);
// beads all bead_width wide
Coverage bead_coverage(const PrintRegion& region, const std::vector<Eigen::Matrix3Xd>& beads,
                       const SkinChart& skin, double bead_width, double sample_spacing);

struct LineSpacing {
  double mean = 0.0;       // m
  double rms_error = 0.0;  // against the target, m
  int samples = 0;
};

// levels[k]: the lines of level k on the skin (skin frame); neighbouring
// levels are neighbouring lines
LineSpacing line_spacing(const std::vector<std::vector<Eigen::Matrix3Xd>>& levels,
                         const SkinChart& skin, double target, double end_margin);

}  // namespace ppfc::app
