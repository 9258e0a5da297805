#pragma once

// How flush a filled wound ends: the top surface (skin plus bead) against a
// reference surface (the intact skin) over a region of the grid (the
// wound), the fill_* metrics.
//
// At each node of the region the error is the top's height over the
// reference's, taken along the reference's normal (the height difference
// times the cosine of the reference's slope there, from central
// differences), and the node stands for its share of the reference's area
// (the node's square over that cosine). Volumes are the heights' integrals
// over the grid's plane, exact volumes between graphs.

#include <Eigen/Core>
#include <vector>

#include "deposit/deposited_surface.hpp"
#include "deposit/height_grid.hpp"

namespace ppfc::app {

struct FillTolerances {
  double band = 0.1e-3;     // m: fill_under/over_fraction count the area beyond -/+ this
  double within = 0.15e-3;  // m: within_fraction counts the area inside +- this
};

struct FillError {
  double rms = 0.0, max = 0.0;  // m: the error's rms over the region's area, its largest |.|
  Eigen::Vector2d max_at = Eigen::Vector2d::Zero();  // where the largest is (local xy, m)
  double under_fraction = 0.0;   // of the region's area more than band below the reference
  double over_fraction = 0.0;    // ... more than band above it
  double within_fraction = 0.0;  // ... within +- within of it
  // the bead's volume in the region over the volume between the skin and the
  // reference where the reference is above the skin (0 when that is 0)
  double volume_ratio = 0.0;
  double area = 0.0;              // m^2 of reference surface in the region
  double deposited_volume = 0.0;  // m^3 of bead in the region
  double wound_volume = 0.0;      // m^3 between skin and reference in the region
};

// the heights the error is taken of, per node (local z, m; the bead's
// thickness, m): a deposited surface's, or a top computed for comparison
struct FillHeights {
  const std::vector<double>& skin;
  const std::vector<double>& top;
  const std::vector<double>& bead;
};

// reference: its local z at every node (NaN: not measured there); region:
// the nodes to measure (those without skin or reference are left out).
// Throws ppfc::Error when the sizes do not match the grid. An empty region
// gives all zeros.
FillError fill_error(const DepositedSurface& surface, const std::vector<double>& reference,
                     const NodeMask& region, const FillTolerances& tolerances = {});
// the same for heights on grid g; throws ppfc::Error when a size does not match it
FillError fill_error(const GridGeometry& g, const FillHeights& heights,
                     const std::vector<double>& reference, const NodeMask& region,
                     const FillTolerances& tolerances = {});
// the error fill_error measures at each node of the region (m, along the
// reference's normal), NaN elsewhere and where a height is missing
std::vector<double> fill_error_field(const DepositedSurface& surface,
                                     const std::vector<double>& reference, const NodeMask& region);

// What one layer laid over its region (layers.csv): the thickness it added
// at each node of the region (the top after it less the top before it,
// along the grid's z), its mean and rms error against the target, and the
// part of the region's nodes it covered with more than half the target.
struct LayerOutcome {
  double thickness_mean = 0.0;       // m
  double thickness_rms_error = 0.0;  // m, against the target
  double coverage = 0.0;             // 0 to 1
  int nodes = 0;                     // of the region, with skin
};
// Throws ppfc::Error when the sizes do not match the grid; an empty region gives zeros.
LayerOutcome layer_outcome(const DepositedSurface& surface, const std::vector<double>& top_before,
                           const NodeMask& region, double target);
// the same from the top after the layer (a later layer laid since)
LayerOutcome layer_outcome(const std::vector<double>& top_before, const std::vector<double>& top,
                           const NodeMask& region, double target);

}  // namespace ppfc::app
