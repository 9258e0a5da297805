#pragma once

// The summary.md and picture of a study whose rows are grouped by labels
// (compare: scenario and controller; budget: scenario, controller and
// source), from its typed rows: per group the runs, how many completed and
// each metric's mean and spread over the runs; per metric a panel of bars,
// one per category (scenario, or source) and series (controller), each its
// mean with a whisker of one std.

#include <filesystem>
#include <string>
#include <vector>

#include "report/chart.hpp"
#include "report/table.hpp"
#include "study/study_row.hpp"

namespace ppfc::app {

struct GroupReport {
  std::string title;                            // "ppfc-sim compare"
  std::vector<std::string> by;                  // the label columns of a group
  std::vector<MetricId> metrics;                // the metrics shown (those a row has a value of)
  std::vector<std::string> categories, series;  // the picture's: columns of `by`
  std::string png;                              // the picture's name in the folder
};

// the metrics of report that some row has a value of
std::vector<MetricId> shown_metrics(const StudyRows& rows, const GroupReport& report);

// one row per group: its labels, its runs, those completed, "mean ± std" of each metric
Table group_summary_table(const StudyRows& rows, const GroupReport& report);

// one panel per metric
Chart group_chart(const StudyRows& rows, const GroupReport& report);

// summary.md and the picture in dir; summary.md's text
std::string write_group_report(const std::filesystem::path& dir, const StudyRows& rows,
                               const GroupReport& report);

}  // namespace ppfc::app
