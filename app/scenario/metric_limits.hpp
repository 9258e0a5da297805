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

#include "metrics/metric_list.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

struct MetricLimit {
  MetricId metric = MetricId::tracking_rms_mm;
  bool has_min = false, has_max = false;
  double min = 0, max = 0;
};

// the metric a study file names (a sweep's or a tune's limits, a tune's
// objective), looked up in the registry (metrics/metric_facts.hpp) when the
// file is read; a name that is none is a ScenarioError at key_site (file,
// line, column, key) naming the closest one
MetricId read_metric_name(const std::string& name, const detail::Site& key_site);

// one entry of a limits: map, {max: X} and/or {min: X} (min <= max)
MetricLimit read_limit(MetricId metric, const YAML::Node& node, const detail::Site& site);

// v lies outside the limit
bool breaks(const MetricLimit& limit, double v);

}  // namespace ppfc::app
