#pragma once

// The regression gate: short scenarios (scenarios/regression/) run in closed
// loop and their error metrics compared with a baselines file
// (check/baselines.hpp). A metric fails when it moves from its baseline by
// more than its tolerance, in either direction: an unexplained improvement is
// as suspect as a regression, and both call for a deliberate rebaseline
// (scripts/rebaseline.sh).

#include <functional>
#include <string>
#include <vector>

namespace ppfc::app {

struct CheckRow {
  std::string scenario, metric;
  double baseline = 0, now = 0, tolerance = 0;
  bool pass = true;
  // "ok", "WORSE", "CHANGED (better)", "CHANGED" (neither way is better), "FAILED: ..."
  std::string verdict;
};

struct CheckResult {
  std::vector<CheckRow> rows;
  bool passed = true;
  double wall_time_s = 0;
};

struct CheckOptions {
  // --overlay files and --set key.path=value over every scenario, after the
  // entry's own overlays (experiments)
  std::vector<std::string> overlays, sets;
  std::vector<std::string> only;  // the entries to run, by name (empty: all)
  int jobs = 0;                   // parallel scenarios (0: all cores)
  // after each scenario: "plus_raster: 20 checks, 0 failed, 4.1 s (1 of 1)"
  std::function<void(const std::string&)> on_scenario;
};

// runs the baselines file's scenarios and compares their metrics. Every
// scenario is built first: a malformed baselines file, a name of --only it
// does not hold, or a --set any scenario refuses throws ScenarioError (naming
// file, line and key) before anything runs.
CheckResult run_check(const std::string& baselines_file, const CheckOptions& options = {});

// scenario, metric, baseline, now, tolerance, verdict
std::string check_table(const CheckResult& result);

// into dir: check.csv (scenario, metric, baseline, now, tolerance, pass,
// verdict; numbers in full), summary.md (check_table's text) and check.png
// (check/check_report.hpp)
void write_check_files(const CheckResult& result, const std::string& dir);

// JUnit XML: one test suite, one test case per scenario and metric
void write_junit(const CheckResult& result, const std::string& file);

// the baselines file with every value the run measured replaced by the
// run's, and every tolerance the metric's rule for its value
// (metrics/metric_facts.hpp)
void rewrite_baselines(const std::string& baselines_file, const CheckResult& result);

}  // namespace ppfc::app
