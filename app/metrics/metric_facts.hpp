#pragma once

// The metric registry: what the tools know about each metric of
// metrics.json beside its value. Its name, unit, which way is better,
// whether it depends on the machine, the tolerance the regression gate
// allows it, and the text tables show (a short label and what it measures).
// One entry per metric of the metric list (metrics/metric_list.hpp, which
// also makes the members of RunMetrics), read by everything that compares or
// prints metrics:
// the gate (app/check), compare and budget (app/compare), merge and the
// sweep's summary (app/sweep), `ppfc-sim metrics` and through its --json the
// Python scripts; README.md's and docs/usage.md's metric tables are
// generated from it (metrics/metric_tables.hpp).

#include <string>
#include <vector>

#include "metrics/metric_list.hpp"

namespace ppfc::app {

enum class Better { lower, higher, neither };

// the gate's tolerance for a baseline value v: max(floor, relative * |v|)
struct GateTolerance {
  double relative = 0.0;
  double floor = 0.0;  // in the metric's unit
};

struct MetricFacts {
  MetricId id;
  std::string name;  // the key of metrics.json
  std::string unit;  // "mm", "mm^2", "deg", "mm/s", "ms", "us", "s", "1" (a ratio), "count"
  Better better = Better::lower;
  // wall-clock timings: they vary with the machine and its load, so no
  // comparison of runs (the gate, a sweep's merge) looks at them
  bool machine_dependent = false;
  GateTolerance gate;
  std::string label;        // a table's column: "tracking rms"
  std::string description;  // what it measures, shared by a family (rms, std, max)
};

// every numeric metric of metrics.json, in its order ("seed" aside)
const std::vector<MetricFacts>& metric_facts();

// the entry of name, nullptr when it is none
const MetricFacts* find_metric(const std::string& name);

// the entry of name; a ppfc::Error naming it when it is none
const MetricFacts& metric(const std::string& name);

// the entry of id
const MetricFacts& metric(MetricId id);

// name is a metric that depends on the machine (false for any other name)
bool depends_on_machine(const std::string& name);

// the tolerance the gate gives a baseline of `value`
double gate_tolerance(const MetricFacts& metric, double value);

// "lower", "higher", "neither"
const char* better_text(Better better);

// a column title: "tracking rms (mm)"; the label alone for a ratio or a count
std::string metric_title(const MetricFacts& metric);

// the values a metric takes, which its axes show: a fraction on [0, 1] (a
// ratio "1" that is a part of a whole), a non-negative amount (an error's
// rms or max, a count, a length, a time, a ratio that is no part), or any
// sign (a speed along the path, which goes back when the tool does)
enum class MetricScale { fraction, non_negative, any };
MetricScale metric_scale(const MetricFacts& metric);

// a is better than b by the metric's direction (never for Better::neither)
bool is_better(Better better, double a, double b);

}  // namespace ppfc::app
