#include "metrics/print_region.hpp"

#include <cmath>
#include <cstdio>

namespace ppfc::app {

void clear_region_metrics(RunMetrics& m) {
  const double none = std::nan("");
  m.region_coverage = m.overfill_fraction = none;
  m.region_coverage_floor = m.overfill_floor = none;
  m.wound_coverage = m.wound_overfill_fraction = none;
  m.line_spacing_rms_error_mm = m.line_spacing_mean_mm = none;
  m.region_area_mm2 = m.region_perimeter_mm = m.region_edge_rms_mm = none;
}

std::string region_text(const RunMetrics& m) {
  char text[512];
  int n = 0;
  if (std::isfinite(m.region_coverage)) {
    n = std::snprintf(text, sizeof text, "the region: %.1f mm^2 (perimeter %.1f mm",
                      m.region_area_mm2, m.region_perimeter_mm);
    if (std::isfinite(m.region_edge_rms_mm)) {
      n += std::snprintf(text + n, sizeof text - n, ", edge %.3f mm rms from the exact skin's",
                         m.region_edge_rms_mm);
    }
    n += std::snprintf(text + n, sizeof text - n,
                       "), coverage %.2f %% (floor %.2f %%), overfill %.2f %% (floor %.2f %%), "
                       "line spacing %.3f mm (rms error %.4f mm); ",
                       100 * m.region_coverage, 100 * m.region_coverage_floor,
                       100 * m.overfill_fraction, 100 * m.overfill_floor, m.line_spacing_mean_mm,
                       m.line_spacing_rms_error_mm);
    if (std::isfinite(m.wound_coverage)) {
      n += std::snprintf(text + n, sizeof text - n,
                         "the true wound: coverage %.2f %%, overfill %.2f %%; ",
                         100 * m.wound_coverage, 100 * m.wound_overfill_fraction);
    }
  } else {
    n = std::snprintf(text, sizeof text, "the print: ");
  }
  std::snprintf(text + n, sizeof text - n, "%d pieces, travel %.1f mm, print time %.1f s", m.pieces,
                m.travel_mm, m.print_time_s);
  return text;
}

}  // namespace ppfc::app
