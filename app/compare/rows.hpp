#pragma once

// The runs of ppfc-sim compare and ppfc-sim budget as their tables see them:
// one row per run (its labels, folder and metrics.json), the CSV of the rows,
// and the statistics over a group of rows that compare.md and budget.md
// print.

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "metrics/metric_facts.hpp"
#include "metrics/metrics.hpp"

namespace ppfc::app {

struct RunRow {
  std::string scenario;  // the file's stem
  std::string controller;
  std::string source;  // budget's error source ("" in compare)
  int seed = 0;
  std::string run_dir;                // relative to the batch's folder
  std::optional<RunMetrics> metrics;  // the run's; none when it did not run
  std::string error;                  // why not
};

// label columns, then every metric of metrics.json but seed and scenario, in
// its (sorted) order
std::vector<std::string> run_columns(const std::vector<std::string>& labels);

// the row's cells of these label columns (scenario, controller, source,
// seed, run_dir)
std::vector<std::string> label_cells(const RunRow& row, const std::vector<std::string>& labels);

// the values of one metric over the rows that ran
std::vector<double> metric_values(const std::vector<const RunRow*>& group, MetricId id);

// the sum of one integer metric (limit violations, contacts) over the rows that ran
long long metric_total(const std::vector<const RunRow*>& group, MetricId id);

double mean_of(const std::vector<double>& v);  // NaN when empty

// "%.4g", or "n/a" when not finite
std::string number_text(double v);

// "mean (max worst)", the worst seed by the metric's direction: the largest
// where lower is better, the smallest where higher is ("(min worst)"), both
// ends where neither is ("(low to high)"); one value alone, "n/a" without any
std::string mean_and_worst(const std::vector<double>& v, Better better);

// the rows by scenario, controller and source (budget's; "" in compare),
// each label in the order it first appears
struct RunGroups {
  std::vector<std::string> scenarios, controllers, sources;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const RunRow*>> runs;
  std::map<std::string, std::vector<const RunRow*>> by_controller;

  explicit RunGroups(const std::vector<RunRow>& rows);

  bool has_controller(const std::string& controller) const;
  // the runs of one group, nullptr when there are none
  const std::vector<const RunRow*>* find(const std::string& scenario, const std::string& controller,
                                         const std::string& source = "") const;
  // one metric's values over a group (none without the group)
  std::vector<double> values(const std::string& scenario, const std::string& controller,
                             const std::string& source, MetricId id) const;
};

// "5/5 completed", "3/5 completed, 2 lost_path"
std::string outcome_counts(const std::vector<const RunRow*>& group);

}  // namespace ppfc::app
