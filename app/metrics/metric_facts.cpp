#include "metrics/metric_facts.hpp"

#include <algorithm>
#include <cmath>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// the registry's entries, one per line of the metric list, in its order
std::vector<MetricFacts> table() {
  return {
#define PPFC_METRIC_FACTS(owner, member, type, unit, better, machine, relative, floor, label, \
                          description)                                                        \
  {MetricId::member, #member, unit, Better::better, machine, {relative, floor}, label, description},
      PPFC_METRICS(PPFC_METRIC_FACTS)
#undef PPFC_METRIC_FACTS
  };
}

}  // namespace

const std::vector<MetricFacts>& metric_facts() {
  static const std::vector<MetricFacts> facts = table();
  return facts;
}

const MetricFacts* find_metric(const std::string& name) {
  const std::vector<MetricFacts>& facts = metric_facts();
  const auto it = std::find_if(facts.begin(), facts.end(),
                               [&](const MetricFacts& m) { return m.name == name; });
  return it == facts.end() ? nullptr : &*it;
}

const MetricFacts& metric(MetricId id) { return metric_facts()[static_cast<std::size_t>(id)]; }

const MetricFacts& metric(const std::string& name) {
  const MetricFacts* m = find_metric(name);
  if (!m) throw Error("'" + name + "' is not a metric of the registry (ppfc-sim metrics)");
  return *m;
}

bool depends_on_machine(const std::string& name) {
  const MetricFacts* m = find_metric(name);
  return m && m->machine_dependent;
}

double gate_tolerance(const MetricFacts& metric, double value) {
  return std::max(metric.gate.floor, metric.gate.relative * std::abs(value));
}

const char* better_text(Better better) {
  switch (better) {
    case Better::lower:
      return "lower";
    case Better::higher:
      return "higher";
    case Better::neither:
      break;
  }
  return "neither";
}

std::string metric_title(const MetricFacts& metric) {
  if (metric.unit == "1" || metric.unit == "count") return metric.label;
  return metric.label + " (" + metric.unit + ")";
}

MetricScale metric_scale(const MetricFacts& m) {
  using M = MetricId;
  if (m.unit == "mm/s") return MetricScale::any;
  // the ratios that are no part of a whole
  const bool no_part =
      m.id == M::bead_volume_cv || m.id == M::fill_volume_ratio || m.id == M::realtime_factor;
  return m.unit == "1" && !no_part ? MetricScale::fraction : MetricScale::non_negative;
}

bool is_better(Better better, double a, double b) {
  return better == Better::lower ? a < b : better == Better::higher && a > b;
}

}  // namespace ppfc::app
