#pragma once

// A sweep's summary.md and sweep.png, from its typed rows: for each metric
// of interest (the ones its limits check first) the statistics over the
// trials and how many trials break each limit, and the metric's histogram
// with each limit drawn on it as a vertical line.

#include <filesystem>
#include <string>
#include <vector>

#include "report/chart.hpp"
#include "report/table.hpp"
#include "scenario/metric_limits.hpp"
#include "study/study_row.hpp"

namespace ppfc::app {

inline constexpr const char* kSweepPng = "sweep.png";

// the metrics shown: the limits' in their order, then the error metrics of interest
std::vector<MetricId> sweep_metrics(const std::vector<MetricLimit>& limits);

// one row per metric: trials with a value, mean, std, p5, p50, p95, max,
// the limit and the trials beyond it
Table sweep_summary_table(const StudyRows& trials, const std::vector<MetricLimit>& limits);

// one histogram per metric, each limit a vertical line in kLimitColour
Chart sweep_chart(const StudyRows& trials, const std::vector<MetricLimit>& limits,
                  const std::string& title);

// summary.md and sweep.png in dir; summary.md's text
std::string write_sweep_report(const std::filesystem::path& dir, const StudyRows& trials,
                               const std::string& name, const std::vector<MetricLimit>& limits);

}  // namespace ppfc::app
