#pragma once

// The regression gate's baselines file (scenarios/regression/baselines.yaml):
//
//   scenarios:
//     plus_raster:                      # a name for the table (check --only NAME)
//       file: raster.yaml               # relative to the baselines file
//       overlays: [../tuned/plus.yaml]  # optional, laid over it in order, under --set
//       metrics:
//         tracking_rms_mm: {value: 0.00526, tolerance: 0.000263}
//         nozzle_contacts: {value: 0, tolerance: 0}
//
// Read with the sweep files' reader (yaml/document.hpp): an unknown or
// repeated key, a tag, a file over 1 MiB, a metric that is no metric of
// metrics.json or one that depends on the machine throws ScenarioError
// naming file, line, column and key.

#include <string>
#include <vector>

#include "metrics/metric_list.hpp"

namespace ppfc::app {

struct BaselineMetric {
  MetricId metric = MetricId::tracking_rms_mm;
  double value = 0, tolerance = 0;
};

struct BaselineEntry {
  std::string name;
  std::string file, file_as_written;  // file: absolute
  std::vector<std::string> overlays, overlays_as_written;
  std::vector<BaselineMetric> metrics;
};

std::vector<BaselineEntry> read_baselines(const std::string& file);

// the file's text with these entries; each tolerance is the metric's rule
// (metrics/metric_facts.hpp) for its value
std::string baselines_text(const std::vector<BaselineEntry>& entries, const std::string& date);

}  // namespace ppfc::app
