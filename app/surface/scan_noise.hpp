#pragma once

// The normal noise a scan leaves in the planned path, and whether the
// controllers follow it.
//
// The planner's plane fit over a disk of radius r at grid spacing s holds
// about N = pi r^2 / s^2 samples; a plane fit to N samples of depth noise sz
// over a patch of width L = sqrt(3) r tilts by sz sqrt(12 / N) / L per axis,
// sqrt(2) times that in all (surface/scan.hpp).
//
// What the controllers follow, measured (docs/realism.md, "The scan"): on
// the nominal raster at 6 mm/s, with no calibration error, both the paper's
// PPFC and PPFC+ complete at 2.7 deg of this estimate (noise 0.3 mm, spacing
// 0.5 mm, radius 2.25 mm) and fail at 3.4 deg (radius 2.0 mm: the paper's
// stalls, PPFC+ loses the path; noise 0.6 mm at radius 2.83 mm: PPFC+ loses
// it). kFollowableNormalNoiseDeg lies between: an estimate from that sweep,
// not a bound derived from the controllers.

#include <string>

#include "surface/params.hpp"

namespace ppfc::app {

inline constexpr double kFollowableNormalNoiseDeg = 3.0;

// the plane fits' estimated normal noise, deg (0 without depth noise)
double estimated_normal_noise_deg(const ScanParams& scan);

// the samples each plane fit holds, about
double samples_per_fit(const ScanParams& scan);

// "" when the estimate is within kFollowableNormalNoiseDeg (or the scan is
// off), else a warning that names the keys and the smallest radius that
// keeps the estimate within it
std::string scan_noise_warning(const ScanParams& scan);

}  // namespace ppfc::app
