#pragma once

// What a print in pieces (run/region_plan.hpp) leaves: its metrics
// (metrics/print_region.hpp) and its files.
//
// - region_coverage, overfill_fraction: the deposited bead (each sample as
//   wide as the bead model spreads it at its gap, run/runner.cpp's
//   bead_samples) against the region, both on the true skin in the skin
//   frame (the region where the planner meant it: its skin-frame x-y on the
//   skin it saw, carried back through the calibration error, is the same x-y
//   of the true skin frame), sampled every 0.05 mm;
// - line_spacing_*: each infill line (a perimeter ring or a zigzag line) is
//   the deposit points printed while the controller followed a segment of
//   it (a segment of World::path lies on the line when its middle is within
//   a tenth of the spacing of it in the plan); neighbouring lines' spacing
//   along the true skin against path.line_spacing_mm, their ends (a spacing
//   of arc) left out;
// - pieces, travel_mm (the trace's tool path over its travel rows),
//   print_time_s (first extruding row to last).
//
// region.csv and pieces.csv (folder/run_folder.hpp) come from add_pieces.

#include <string>
#include <vector>

#include "folder/run_folder.hpp"
#include "metrics/metrics.hpp"
#include "metrics/skin_metrics.hpp"
#include "metrics/trace.hpp"
#include "run/world.hpp"

namespace ppfc::app {

// the region metrics of metrics/print_region.hpp (NaN without a region)
void region_metrics(const World& w, const std::vector<TraceRow>& trace,
                    const std::vector<BeadSample>& bead, RunMetrics& m);

// World::path's link segments (one flag per segment; empty without pieces)
std::vector<char> link_segments(const World& w);

// the region's edge on the true skin and the pieces, into the run's setup
// (nothing without pieces)
void add_pieces(const World& w, RunSetup& setup);

}  // namespace ppfc::app
