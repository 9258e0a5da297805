#pragma once

// The metrics of a print over a region, in pieces (run/region_plan.hpp;
// their rows in metrics/metric_list.hpp, computed by run/region_outputs.cpp):
// what the region got, measured on the true skin in the skin frame, and how
// the print went piece by piece. A run of today's single pattern has no
// region: its region metrics are NaN (null in metrics.json, "n/a" in
// tables), and it is one piece without travel.
//
// - region_coverage, overfill_fraction: the region's area covered by the
//   deposited bead (each sample as wide as its volume spreads at its gap),
//   and the bead's area outside the region over the region's area;
// - region_coverage_floor, overfill_floor: the same for a perfect
//   controller, the bead of the nominal width along the achievable tool path
//   carried along its normals onto the true skin (what the calibration error
//   alone leaves, as position_floor_*);
// - wound_coverage, wound_overfill_fraction (a wound): the same two
//   measures against the true wound, the region the same search finds on the
//   exact skin: what the patient got when the scan or the calibration put
//   the region elsewhere;
// - line_spacing_*: neighbouring infill lines' spacing along the true skin,
//   from their deposit points, against path.line_spacing_mm;
// - region_area_mm2, region_perimeter_mm: the region on the skin the planner
//   saw; region_edge_rms_mm (a wound): the rms distance between its edge and
//   the edge the same search finds on the exact skin;
// - pieces, travel_mm (the nozzle's path between pieces), print_time_s (from
//   the first extruding step to the last, travel included).

#include <string>

#include "metrics/metrics.hpp"

namespace ppfc::app {

// the region's metrics NaN: a run without a region
void clear_region_metrics(RunMetrics& m);

// one line for `ppfc-sim run`: "the region: 146.0 mm^2 (perimeter 42.7 mm, ...), coverage ..."
std::string region_text(const RunMetrics& m);

}  // namespace ppfc::app
