#pragma once

// The summary.md and picture of a batch of runs grouped by labels (compare:
// scenario and controller; budget: scenario, controller and source), from
// the batch's table (compare.csv, budget.csv): per group the runs, how many
// completed and each metric's mean and spread over the seeds; per metric a
// panel of bars, one per category (scenario, or source) and series
// (controller), each its mean with a whisker of one std.

#include <filesystem>
#include <string>
#include <vector>

#include "report/chart.hpp"
#include "report/table.hpp"

namespace ppfc::app {

struct BatchReport {
  std::string title;              // "ppfc-sim compare"
  std::vector<std::string> by;    // the group columns of the table
  std::vector<MetricId> metrics;  // the metrics shown (those the table has a value of)
  std::vector<std::string> categories, series;  // the picture's: columns of `by`
  std::string png;                              // the picture's name in the folder
};

// the metrics of report that some row has a value of
std::vector<MetricId> shown_metrics(const Table& runs, const BatchReport& report);

// one row per group: its labels, its runs, those completed, "mean ± std" of each metric
Table batch_summary_table(const Table& runs, const BatchReport& report);

// one panel per metric
Chart batch_chart(const Table& runs, const BatchReport& report);

// summary.md and the picture in dir
void write_batch_report(const std::filesystem::path& dir, const Table& runs,
                        const BatchReport& report);

}  // namespace ppfc::app
