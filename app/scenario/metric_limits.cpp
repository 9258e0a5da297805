#include "scenario/metric_limits.hpp"

#include <map>

#include "metrics/metric_facts.hpp"
#include "yaml/document.hpp"

namespace ppfc::app {

using namespace detail;

MetricId read_metric_name(const std::string& name, const Site& key_site) {
  if (const MetricFacts* m = find_metric(name)) return m->id;
  std::vector<std::string> known;
  for (const MetricFacts& m : metric_facts()) known.push_back(m.name);
  const std::string hint = closest(name, known);
  fail(key_site.mark, key_site.key,
       "expected a numeric metric of metrics.json" +
           (hint.empty() ? std::string() : ", did you mean '" + hint + "'?"));
}

MetricLimit read_limit(MetricId metric, const YAML::Node& node, const Site& site) {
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
