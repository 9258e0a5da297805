#pragma once

// budget.md from the rows of ppfc-sim budget.

#include <string>
#include <vector>

#include "compare/run_groups.hpp"

namespace ppfc::app {

// one table of budget.md; its title and which seed is the worst come from
// the metric registry (metrics/metric_facts.hpp)
struct BudgetMetric {
  MetricId id;
  // below the table, per controller: the dominant source and whether the
  // sources' increments add up to all's (the skin-frame truth metrics); the
  // others are the robot's view, for contrast
  bool attributed = true;
  // a truth metric with no better direction (a volume ratio): not
  // attributed, and not the robot's view either
  bool robot_view = true;
};

// the skin-frame truth metrics (attributed), then, for contrast, the robot's
// view: tracking rms, angle rms, layer height rms error
const std::vector<BudgetMetric>& budget_metrics();

// one table per metric: a row per scenario and source (in the order of the
// rows: none first, all last), a column per controller, each cell the mean
// over the seeds with the worst seed in brackets; below an attributed
// table, per scenario and controller, the source with the largest mean
// increment over none (among those other than none and all) and the
// root-sum-square of those increments beside all's; then per controller the
// runs completed and the totals of nozzle contacts and limit violations.
// Without a row that ran, a metric gets a line saying so instead of its table.
// A wound filled in layers (fill_volume_ratio above 0 in a row) gets the
// fill's tables after them: fill rms, within, under and over, the volume
// ratio (not attributed) and the perfect controller's floor.
std::string budget_markdown(const StudyRows& rows, const std::vector<BudgetMetric>& metrics,
                            const std::string& preset);

}  // namespace ppfc::app
