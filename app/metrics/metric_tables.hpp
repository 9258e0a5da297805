#pragma once

// The metric registry (metrics/metric_facts.hpp) as `ppfc-sim metrics`
// prints it: a plain table, JSON for scripts, and the two Markdown tables
// that README.md and docs/usage.md hold between their
// `<!-- metrics:begin -->` and `<!-- metrics:end -->` comments
// (scripts/metric_tables.py writes them there; ctest's metric_tables fails
// when a document differs).

#include <nlohmann/json.hpp>
#include <string>

#include "metrics/metric_facts.hpp"

namespace ppfc::app {

// {"metrics": [{name, unit, better, machine_dependent, gate: {relative,
// floor}, label, description}, ...]} in the registry's order
nlohmann::json metrics_json();

// one line per metric: name, unit, better, the gate's tolerance, label
std::string metrics_text();

// README.md's table, "| metric | unit | what it measures |": a row per
// family (consecutive metrics of one unit and description, named
// `position_{rms,std,max}_mm`), and one per run of consecutive counts
std::string metrics_readme_markdown();

// docs/usage.md's table: a row per metric with its label, unit, better,
// gate tolerance and what it measures
std::string metrics_full_markdown();

// the gate's tolerance in words: "5 %, at least 0.0001", "exact", "not
// compared (machine)"
std::string gate_text(const MetricFacts& metric);

}  // namespace ppfc::app
