#include "metrics/print_region.hpp"

#include <cmath>
#include <cstdio>

namespace ppfc::app {

void add_region_json(const PrintRegionMetrics& m, nlohmann::json& j) {
  j["region_coverage"] = m.region_coverage;
  j["overfill_fraction"] = m.overfill_fraction;
  j["region_coverage_floor"] = m.region_coverage_floor;
  j["overfill_floor"] = m.overfill_floor;
  j["line_spacing_rms_error_mm"] = m.line_spacing_rms_error_mm;
  j["line_spacing_mean_mm"] = m.line_spacing_mean_mm;
  j["region_area_mm2"] = m.region_area_mm2;
  j["region_perimeter_mm"] = m.region_perimeter_mm;
  j["region_edge_rms_mm"] = m.region_edge_rms_mm;
  j["pieces"] = m.pieces;
  j["travel_mm"] = m.travel_mm;
  j["print_time_s"] = m.print_time_s;
}

void clear_region_metrics(PrintRegionMetrics& m) {
  const double none = std::nan("");
  m.region_coverage = m.overfill_fraction = none;
  m.region_coverage_floor = m.overfill_floor = none;
  m.line_spacing_rms_error_mm = m.line_spacing_mean_mm = none;
  m.region_area_mm2 = m.region_perimeter_mm = m.region_edge_rms_mm = none;
}

std::vector<MetricFacts> region_metric_facts() {
  const char* const coverage = "the deposited bead against the print region, on the true skin";
  const char* const floor =
      "the same for a perfect controller's bead (the achievable tool path): the calibration "
      "error's floor";
  const char* const spacing = "neighbouring infill lines' spacing along the true skin";
  const char* const region = "the print region on the skin the planner saw";
  // clang-format off
  return {
      {"region_coverage", "1", Better::higher, false, {0.0, 2e-3}, "region coverage", coverage},
      {"overfill_fraction", "1", Better::lower, false, {0.0, 2e-3}, "overfill", coverage},
      {"region_coverage_floor", "1", Better::higher, false, {0.0, 2e-3}, "region coverage floor", floor},
      {"overfill_floor", "1", Better::lower, false, {0.0, 2e-3}, "overfill floor", floor},
      {"line_spacing_rms_error_mm", "mm", Better::lower, false, {0.05, 1e-3}, "line spacing rms error", spacing},
      {"line_spacing_mean_mm", "mm", Better::neither, false, {0.01, 1e-3}, "line spacing mean", spacing},
      {"region_area_mm2", "mm^2", Better::neither, false, {0.01, 0.1}, "region area", region},
      {"region_perimeter_mm", "mm", Better::neither, false, {0.01, 0.1}, "region perimeter", region},
      {"region_edge_rms_mm", "mm", Better::lower, false, {0.05, 1e-3}, "region edge rms", "its edge against the edge the same search finds on the exact skin"},
      {"pieces", "count", Better::neither, false, {0.0, 0.0}, "pieces", "extruding pieces of the print, travel between them"},
      {"travel_mm", "mm", Better::lower, false, {0.05, 0.1}, "travel", "the nozzle's path between pieces, the extruder off"},
      {"print_time_s", "s", Better::lower, false, {0.05, 0.01}, "print time", "from the first extruding step to the last, travel included"},
  };
  // clang-format on
}

std::string region_text(const PrintRegionMetrics& m) {
  char text[320];
  std::snprintf(text, sizeof text,
                "the region: %.1f mm^2 (perimeter %.1f mm, edge %.3f mm rms from the exact "
                "skin's), coverage %.2f %% (floor %.2f %%), overfill %.2f %% (floor %.2f %%), line "
                "spacing %.3f mm (rms error "
                "%.4f mm); %d pieces, travel %.1f mm, print time %.1f s",
                m.region_area_mm2, m.region_perimeter_mm, m.region_edge_rms_mm,
                100 * m.region_coverage, 100 * m.region_coverage_floor, 100 * m.overfill_fraction,
                100 * m.overfill_floor, m.line_spacing_mean_mm, m.line_spacing_rms_error_mm,
                m.pieces, m.travel_mm, m.print_time_s);
  return text;
}

}  // namespace ppfc::app
