#pragma once

// What the skin got, measured in the skin's own frame (coordinates that move
// with the skin), so that a skin that drifts or breathes under the nozzle is
// judged by where the bead lands on it, not by where the tool went in the
// world. The run loop prepares the inputs; this file only measures them.

#include <Eigen/Core>
#include <vector>

#include "metrics/metric_list.hpp"

namespace ppfc::app {

// the place on the patient where the planner meant to print: the planned path
// carried onto the true skin, in the skin's own frame (m), one point per path
// point, with the true skin's unit OUTWARD normal there
struct IntendedPath {
  Eigen::Matrix3Xd points;
  Eigen::Matrix3Xd normals;
};

// one control step's bead, where the bead lands on the true skin (skin frame, m)
struct BeadSample {
  double t = 0;
  Eigen::Vector3d point;  // where the true nozzle axis meets the true skin
  Eigen::Vector3d axis;   // the true nozzle axis (unit, pointing from the nozzle into the skin)
  // true nozzle-to-skin distance along the axis, m (negative: the nozzle is in the skin)
  double gap = 0;
  double width = 0;  // the bead's width here, m (0: no bead)
  // the plan's segment the robot was following then (Algorithm 1's k_hat),
  // which fixes the part of the intended path this sample is measured
  // against; -1: the whole path
  int segment = -1;
};

// Placement, gap and angle are taken over every sample (its width does not
// enter them); only bead_on_target reads the width. A sample that names its
// segment is measured against the intended path within kCorrespondence of
// arc length of that segment, so that a bead far off its line is not taken
// for a neighbouring raster line's; one that does not, against the whole path. An empty bead gives
// all zeros, bead_on_target included (nothing is covered).
struct SkinMetrics {
  // bead_placement_{rms,max}_mm: from each sample's point to the intended
  // polyline's closest point, along the skin (the part along the intended
  // normal there removed); bead_on_target: 0 to 1, see bead_on_target;
  // true_gap_{rms,max}_error_mm: |gap - target|; true_angle_{rms,max}_deg:
  // the nozzle axis against the inward intended normal at that closest point.
  // The members are the metric list's of owner skin (metrics/metric_list.hpp).
  PPFC_METRIC_MEMBERS(skin)
};

// How bead_on_target samples the intended bead (a strip of the intended width
// centred on the polyline, in each segment's tangent plane: across the
// lateral direction normal x segment direction, the normal interpolated along
// the segment): each segment is cut into equal pieces no longer than `step`,
// and at each piece's midpoint the strip is sampled at the centres of
// `lateral_bins` equal bins across its width, so every sample stands for the
// same area. An edge of the deposited bead that runs along the path is
// resolved to a bin (width / lateral_bins), one across it (an end, an
// interruption) to a step. With the defaults (0.05 mm, 32 bins) a bead offset
// sideways by a constant amount reads within 1/64 of the exact value, and
// halving both moves a wavering bead's value by about 0.001.
struct BeadOnTargetSampling {
  double step = 0.05e-3;  // m along the path
  int lateral_bins = 32;  // across the width
  // consecutive bead samples closer than this are joined by the bead; a
  // longer step (the flow interrupted, samples missing) leaves a gap
  double join_distance = 1e-3;  // m
};

// Every measure (skin_metrics.cpp: one function each, its definition above
// it). Throws ppfc::Error for an intended path of fewer than 2 points,
// normals that do not match its points, or a width <= 0.
// samples (optional) receives each bead sample's placement (mm) and true
// angle (deg), the values the rms and max above are taken over.
inline constexpr double kCorrespondence = 5e-3;  // m of arc either side of a sample's segment
struct SkinSample {
  double placement_mm = 0, true_angle_deg = 0;
};
SkinMetrics skin_metrics(const std::vector<BeadSample>& bead, const IntendedPath& intended,
                         double target_gap, double intended_width,
                         std::vector<SkinSample>* samples = nullptr);

// The fraction of the intended bead's area (intended_width wide, see
// BeadOnTargetSampling) that the deposited bead laid for it covers: each
// segment of the intended path counts only the capsules whose samples name
// a segment within kCorrespondence of arc of it (or name none), so that a
// bead on a neighbouring raster line, or on the other pass of a crossing, is
// not on target (placement's rule, closest_near). The deposited bead
// is the union of the discs centred on its centreline whose radius is half
// the bead's local width: the centreline joins consecutive samples of nonzero width
// closer than join_distance, the width interpolated linearly between them.
// Its ends, its joints and an isolated sample are therefore round (a disc of
// half the sample's width); a sample of zero width covers nothing and breaks
// the centreline. Where the intended strip overlaps itself (inside a turn)
// the overlap counts twice; outside a turn the wedge is not intended area.
double bead_on_target(const std::vector<BeadSample>& bead, const IntendedPath& intended,
                      double intended_width, const BeadOnTargetSampling& sampling = {});

}  // namespace ppfc::app
