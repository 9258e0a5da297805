#pragma once

// The wound as a print region: where the skin lies deeper than a threshold
// below a smooth fit of the skin around it, on whatever surface the planner
// sees (the scan, or the exact skin).
//
// The skin's height z along the skin frame's z is sampled on a square grid
// around the search centre. The fit b keeps the skin as it is outside the
// depression and spans the depression with a thin plate: b = z at every
// node outside, and inside b minimises the plate's bending
//
//   sum (b_xx^2 + 2 b_xy^2 + b_yy^2)   (second differences on the grid)
//
// so that b meets the skin around with its height and slope. The
// depression's extent is found with the fit: first the plate spans the
// whole square but a border of rim_margin; then it spans the part deeper
// than rim_fraction of the threshold that holds the node at the centre
// (else the largest part), grown by rim_margin, again and again until that
// part stops changing. The depth is b - z; the region is the part of that
// extent deeper than the threshold that holds the centre (else the
// largest), its edge the contour at the threshold (grid_contour.hpp),
// placed between grid nodes by interpolation. Bumps and the skin's own
// curvature outside the depression are the skin, never a depth.
//
// A scan's noise read by those differences is carried across the span just
// as well: with WoundSearch::smoothing the heights are first smoothed over
// that length (the least squares of the heights plus the same third-order
// bending, which keeps the skin's curvature and damps the noise).
//
// The grid is never finer than the surface's facets: its spacing is the
// larger of grid_spacing and the median length (in the frame's xy plane) of
// the edges of the faces over the square. The plate meets the skin with its
// height, slope and curvature, read by its third differences from the three
// rows of known nodes at the rim, and carries them across the whole span.
// On a mesh sampled inside its facets those differences read the facets,
// not the skin: a mesh of 1 mm cells sampled every 0.5 mm has, along a row,
// a second difference of zero on a facet and twice the skin's at a kink, and
// the plate carries that error across the depression (on the generated
// forearm scanned every 1 mm: the fit's depth at the centre 0.55 mm instead
// of 1.05, the region 67 mm^2 instead of 156). Nodes one facet apart sit at
// the same place in every cell of a regular mesh, so the differences span
// whole cells and read the skin's own curvature.

#include <Eigen/Core>

#include "toolpath/grid_contour.hpp"
#include "toolpath/region.hpp"
#include "toolpath/skin_chart.hpp"

namespace ppfc::app {

struct WoundSearch {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // skin frame, m
  double search_radius = 0.02;                       // half the searched square's side, m
  double threshold = 0.3e-3;                         // deeper than this below the fit, m
  double grid_spacing = 0.5e-3;     // m, the finest; never finer than the surface's facets
  double rim_margin = 4e-3;         // the fit spans the depression and this much skin around it, m
  double rim_fraction = 1.0 / 3.0;  // the depression: deeper than this fraction of the threshold
  int max_iterations = 30;
  // m: the sampled heights smoothed over this length before the fit (a
  // noisy scan's), by the plate's own bending so that the skin's curvature
  // stays; 0: as sampled
  double smoothing = 0.0;
};

struct FoundWound {
  PrintRegion region;
  // the searched grid (skin frame xy) and the depth below the fit at its
  // nodes over the depression (m; 0 outside it and where no skin was found)
  Grid2 grid;
  Eigen::VectorXd depth;
  double max_depth = 0.0;     // below the fit, in the region, m
  int iterations = 0;         // of the reweighting
  int nodes = 0;              // grid nodes over the skin
  int missed = 0;             // grid nodes with no skin under them (left out of the fit)
  double facet_size = 0.0;    // the surface's facets over the square (median edge), m
  double grid_spacing = 0.0;  // the grid's, the larger of WoundSearch's and facet_size, m
};

// Throws ppfc::Error on bad settings, when no part of the skin within the
// square lies deeper than the threshold, or when the deepest part reaches
// the square's edge (the search radius is too small).
FoundWound find_wound(const SkinChart& chart, const WoundSearch& search);

}  // namespace ppfc::app
