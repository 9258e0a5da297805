#pragma once

// Limits on a run's metrics, as tune and sweep files give them:
//
//   limits:
//     nozzle_contacts: {max: 0}
//     path_coverage: {min: 0.95}
//
// A tune makes an evaluation whose run breaks one infeasible; a sweep counts
// the trials that break each and draws it on the metric's histogram.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "yaml/values.hpp"

namespace ppfc::app {

struct MetricLimit {
  std::string metric;
  bool has_min = false, has_max = false;
  double min = 0, max = 0;
};

// the numeric metrics of metrics.json, in its order ("seed" aside)
std::vector<std::string> numeric_metrics();

// name is a numeric metric of metrics.json; else a ScenarioError at key_site
// naming the closest one
void check_metric(const std::string& name, const detail::Site& key_site);

// one entry of a limits: map, {max: X} and/or {min: X} (min <= max)
MetricLimit read_limit(const std::string& metric, const YAML::Node& node, const detail::Site& site);

// v lies outside the limit
bool breaks(const MetricLimit& limit, double v);

}  // namespace ppfc::app
