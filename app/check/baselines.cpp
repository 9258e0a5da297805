#include "check/baselines.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "metrics/metric_facts.hpp"
#include "yaml/document.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using namespace detail;

// the metrics the gate may compare: every one of metrics.json but the machine's
const MetricFacts& gated_metric(const std::string& name, const Site& key_site) {
  const MetricFacts* m = find_metric(name);
  if (!m) {
    std::vector<std::string> known;
    for (const MetricFacts& f : metric_facts()) {
      if (!f.machine_dependent) known.push_back(f.name);
    }
    const std::string hint = closest(name, known);
    fail(key_site.mark, key_site.key,
         "not a numeric metric of metrics.json" +
             (hint.empty() ? std::string() : ", did you mean '" + hint + "'?"));
  }
  if (m->machine_dependent) {
    fail(key_site.mark, key_site.key,
         "expected a metric the machine does not change, found a wall-clock timing (the gate "
         "compares no timing)");
  }
  return *m;
}

BaselineMetric read_metric(const MapEntry& m) {
  BaselineMetric x;
  x.metric = gated_metric(m.name, {m.key_mark, m.site.key, m.site.base_dir}).id;
  bool has_value = false, has_tolerance = false;
  for (const MapEntry& f : map_entries(m.value, m.site, {"value", "tolerance"})) {
    if (f.name == "value") {
      x.value = read_number(f.value, f.site, any_number());
      has_value = true;
    } else {
      x.tolerance = read_number(f.value, f.site, non_negative());
      has_tolerance = true;
    }
  }
  if (!has_value || !has_tolerance)
    fail(m.site.mark, m.site.key, "expected {value: X, tolerance: T}");
  return x;
}

// the sweep files' spelling, a list, is the one spelling
[[noreturn]] void refuse_overlay(const MapEntry& o) {
  const std::string written = o.value.IsScalar() ? o.value.Scalar() : "FILE";
  fail(o.key_mark, o.site.key,
       "expected 'overlays:' (a list, as sweep files spell it), found 'overlay:'; write "
       "'overlays: [" +
           written + "]'");
}

BaselineEntry read_entry(const MapEntry& s) {
  BaselineEntry e;
  e.name = s.name;
  bool has_metrics = false;
  for (const MapEntry& f :
       map_entries(s.value, s.site, {"file", "overlays", "metrics", "overlay"})) {
    if (f.name == "file") {
      e.file = read_existing_file(f.value, f.site, "scenario file");
      e.file_as_written = f.value.Scalar();
    } else if (f.name == "overlays") {
      e.overlays = read_existing_files(f.value, f.site, "overlay file");
      for (const YAML::Node& o : f.value) e.overlays_as_written.push_back(o.Scalar());
    } else if (f.name == "metrics") {
      for (const MapEntry& m : map_entries(f.value, f.site, {}))
        e.metrics.push_back(read_metric(m));
      if (e.metrics.empty()) fail(f.site.mark, f.site.key, "expected at least one metric");
      has_metrics = true;
    } else {
      refuse_overlay(f);
    }
  }
  if (e.file.empty() || !has_metrics) {
    fail(s.site.mark, s.site.key, "expected {file: SCENARIO, metrics: {name: {value, tolerance}}}");
  }
  return e;
}

}  // namespace

std::vector<BaselineEntry> read_baselines(const std::string& file) {
  const YAML::Node root = read_yaml_file(file, "a baselines file");
  Site top;
  top.mark = SourceMark{file, 1, 1};
  top.base_dir = fs::absolute(file).parent_path().string();
  if (!root.IsMap()) fail(top.mark, "", "expected a map 'scenarios:', found " + describe(root));
  std::vector<BaselineEntry> out;
  for (const MapEntry& scenarios : map_entries(root, top, {"scenarios"})) {
    for (const MapEntry& s : map_entries(scenarios.value, scenarios.site, {}))
      out.push_back(read_entry(s));
  }
  if (out.empty()) fail(top.mark, "scenarios", "expected at least one scenario");
  return out;
}

std::string baselines_text(const std::vector<BaselineEntry>& entries, const std::string& date) {
  std::ostringstream y;
  y << "# Baselines of the regression gate (ppfc-sim check). Rewritten on purpose by\n"
    << "# scripts/rebaseline.sh on " << date << ". Each tolerance is its metric's rule\n"
    << "# (app/metrics/metric_facts.cpp): 5 % of the value with a floor far below it,\n"
    << "# a path's part within 0.005, no change for safety counts. Edit a tolerance by\n"
    << "# hand when it needs a reason.\n"
    << "scenarios:\n";
  for (const BaselineEntry& e : entries) {
    y << "  " << e.name << ":\n    file: " << e.file_as_written << "\n";
    if (!e.overlays.empty()) y << "    overlays: [" << join(e.overlays_as_written, ", ") << "]\n";
    y << "    metrics:\n";
    for (const BaselineMetric& x : e.metrics) {
      const double tolerance = gate_tolerance(metric(x.metric), x.value);
      y << "      " << metric(x.metric).name << ": {value: " << format_number(x.value)
        << ", tolerance: " << format_number(tolerance) << "}\n";
    }
  }
  return y.str();
}

}  // namespace ppfc::app
