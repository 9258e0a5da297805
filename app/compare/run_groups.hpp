#pragma once

// The runs of ppfc-sim compare and ppfc-sim budget grouped as their tables
// show them (by scenario, controller and budget's source), and the
// statistics over a group that compare.md and budget.md print.

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "metrics/metric_facts.hpp"
#include "study/study_row.hpp"

namespace ppfc::app {

// the sum of one integer metric (limit violations, contacts) over the rows that ran
long long metric_total(const std::vector<const StudyRow*>& group, MetricId id);

double mean_of(const std::vector<double>& v);  // NaN when empty

// "%.4g", or "n/a" when not finite
std::string number_text(double v);

// "mean (max worst)", the worst seed by the metric's direction: the largest
// where lower is better, the smallest where higher is ("(min worst)"), both
// ends where neither is ("(low to high)"); one value alone, "n/a" without any
std::string mean_and_worst(const std::vector<double>& v, Better better);

// the rows by scenario, controller and source (budget's; "" without a
// source column), each label in the order it first appears
struct RunGroups {
  std::vector<std::string> scenarios, controllers, sources;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const StudyRow*>> runs;
  std::map<std::string, std::vector<const StudyRow*>> by_controller;

  // rows must outlive the groups
  explicit RunGroups(const StudyRows& rows);

  bool has_controller(const std::string& controller) const;
  // the runs of one group, nullptr when there are none
  const std::vector<const StudyRow*>* find(const std::string& scenario,
                                           const std::string& controller,
                                           const std::string& source = "") const;
  // one metric's values over a group (none without the group)
  std::vector<double> values(const std::string& scenario, const std::string& controller,
                             const std::string& source, MetricId id) const;
};

// "5/5 completed", "3/5 completed, 2 lost_path"
std::string outcome_counts(const std::vector<const StudyRow*>& group);

}  // namespace ppfc::app
