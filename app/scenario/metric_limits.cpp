#include "scenario/metric_limits.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "metrics/metrics.hpp"
#include "yaml/document.hpp"

namespace ppfc::app {

using namespace detail;

std::vector<std::string> numeric_metrics() {
  std::vector<std::string> out;
  const nlohmann::json metrics = to_json(RunMetrics{});
  for (const auto& [name, value] : metrics.items()) {
    if (value.is_number() && name != "seed") out.push_back(name);
  }
  return out;
}

void check_metric(const std::string& name, const Site& key_site) {
  const std::vector<std::string> known = numeric_metrics();
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  const std::string hint = closest(name, known);
  fail(key_site.mark, key_site.key,
       "expected a numeric metric of metrics.json" +
           (hint.empty() ? std::string() : ", did you mean '" + hint + "'?"));
}

MetricLimit read_limit(const std::string& metric, const YAML::Node& node, const Site& site) {
  std::map<std::string, MapEntry> f;
  for (const MapEntry& e : map_entries(node, site, {"min", "max"})) f.emplace(e.name, e);
  MetricLimit l;
  l.metric = metric;
  if (f.empty()) fail(site.mark, site.key, "expected {max: X} or {min: X}");
  if ((l.has_min = f.count("min")))
    l.min = read_number(f.at("min").value, f.at("min").site, any_number());
  if ((l.has_max = f.count("max")))
    l.max = read_number(f.at("max").value, f.at("max").site, any_number());
  if (l.has_min && l.has_max && l.max < l.min) {
    fail(f.at("max").site.mark, f.at("max").site.key,
         "expected at least min (" + format_number(l.min) + "), found " + format_number(l.max));
  }
  return l;
}

bool breaks(const MetricLimit& l, double v) {
  return (l.has_max && v > l.max) || (l.has_min && v < l.min);
}

}  // namespace ppfc::app
