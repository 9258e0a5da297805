#pragma once

// A sweep's summary.md and sweep.png, from its typed rows and their analysis
// (sweep/sweep_analysis.hpp):
// - what holds: for each limit and each swept magnitude or scalar, a
//   sentence ("bead placement rms <= 0.3 mm holds at p95 up to 0.41 mm of
//   registration translation error, magnitude (95 % interval 0.33-0.52 mm)")
//   and a table of the same;
// - which parameter moves which metric: for each metric, the parameters in
//   the order of their first-order index (of |rho| where the trials do not
//   allow the index), in words, and the table of Spearman's rho and the index;
// - the statistics over the trials of each metric shown (trials with a
//   value, mean, std, p5, p50, p95, max), its limit and the trials beyond it;
// - sweep.png (sweep/sweep_figure.hpp).

#include <filesystem>
#include <string>
#include <vector>

#include "report/table.hpp"
#include "scenario/metric_limits.hpp"
#include "study/study_row.hpp"
#include "sweep/sweep_analysis.hpp"
#include "sweep/sweep_figure.hpp"

namespace ppfc::app {

// one row per metric: trials with a value, mean, std, p5, p50, p95, max,
// the limit and the trials beyond it
Table sweep_summary_table(const StudyRows& trials, const std::vector<MetricLimit>& limits);

// one row per limit and magnitude or scalar: where p95 leaves the limit and its interval
Table reach_table(const SweepAnalysis& analysis);

// one row per metric, a column per parameter: "rho / S"
Table influence_table(const SweepAnalysis& analysis);

// "bead placement rms <= 0.3 mm holds at p95 up to 0.41 mm of ..."
std::string reach_sentence(const SweepAnalysis& analysis, const LimitReachOf& reach);

// "bead placement rms (mm): registration translation error, magnitude (S 0.61,
// rho +0.83), then ..."
std::string ranking_sentence(const SweepAnalysis& analysis, MetricId metric);

// the sweep.png chart of these trials (their analysis made here)
Chart sweep_chart(const StudyRows& trials, const std::vector<MetricLimit>& limits,
                  const std::string& title);

// summary.md and sweep.png in dir; summary.md's text
std::string write_sweep_report(const std::filesystem::path& dir, const StudyRows& trials,
                               const std::string& name, const std::vector<MetricLimit>& limits,
                               const SweepAnalysis& analysis);

}  // namespace ppfc::app
