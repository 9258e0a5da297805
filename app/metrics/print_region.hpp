#pragma once

// The metrics of a print over a region, in pieces (run/region_plan.hpp):
// what the region got, measured on the true skin in the skin frame, and how
// the print went piece by piece. A run of today's single pattern has no
// region: the run sets its region metrics to NaN (null in metrics.json, "n/a"
// in tables; the defaults here are numbers so that the tools know their
// type), and it is one piece without travel.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/metric_facts.hpp"

namespace ppfc::app {

struct PrintRegionMetrics {
  // the region's area covered by the deposited bead (each sample as wide as
  // its volume spreads at its gap), and the bead's area outside the region
  // over the region's area, on the true skin
  double region_coverage = 0;
  double overfill_fraction = 0;
  // the same for a perfect controller: the bead (of the nominal width) along
  // the achievable tool path, the plan carried along its normals onto the
  // true skin (what the calibration error alone leaves, as position_floor)
  double region_coverage_floor = 0;
  double overfill_floor = 0;
  // neighbouring infill lines' spacing along the true skin, from their
  // deposit points, against path.line_spacing_mm
  double line_spacing_rms_error_mm = 0;
  double line_spacing_mean_mm = 0;
  // the region on the skin the planner saw: its area and perimeter on the
  // skin, and (a wound) the rms distance between its edge and the edge the
  // same search finds on the exact skin
  double region_area_mm2 = 0;
  double region_perimeter_mm = 0;
  double region_edge_rms_mm = 0;
  int pieces = 1;
  double travel_mm = 0;     // the nozzle's path between pieces (the trace's travel rows)
  double print_time_s = 0;  // from the first extruding step to the last, travel included
};

// its entries of metrics.json, added to j
void add_region_json(const PrintRegionMetrics& m, nlohmann::json& j);

// its entries of the metric registry (metrics/metric_facts.hpp)
std::vector<MetricFacts> region_metric_facts();

// the region's metrics NaN: a run without a region
void clear_region_metrics(PrintRegionMetrics& m);

// one line for `ppfc-sim run`: "region 146.0 mm^2 (perimeter 42.7 mm): coverage 99.6 %, ..."
std::string region_text(const PrintRegionMetrics& m);

}  // namespace ppfc::app
