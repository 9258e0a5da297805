#pragma once

// The regression gate: short scenarios (scenarios/regression/) run in closed
// loop and their error metrics compared with a baselines file. A metric
// fails when it moves from its baseline by more than its tolerance, in
// either direction: an unexplained improvement is as suspect as a
// regression, and both call for a deliberate rebaseline
// (scripts/rebaseline.sh).
//
// baselines.yaml:
//   scenarios:
//     raster:                       # a name for the table
//       file: raster.yaml           # relative to the baselines file
//       overlay: ../tuned/plus.yaml # optional (scenario/overlay.hpp), under --set
//       metrics:
//         tracking_rms_mm: {value: 0.255, tolerance: 0.013}
//         nozzle_contacts: {value: 0, tolerance: 0}

#include <string>
#include <vector>

namespace ppfc::app {

struct CheckRow {
  std::string scenario, metric;
  double baseline = 0, now = 0, tolerance = 0;
  bool pass = true;
  std::string verdict;  // "ok", "WORSE", "CHANGED (better)", "FAILED: ..."
};

struct CheckResult {
  std::vector<CheckRow> rows;
  bool passed = true;
  double wall_time_s = 0;
};

// runs every scenario of the baselines file (with overrides applied to each,
// for experiments) on up to `jobs` threads; throws ScenarioError naming the
// file, line and key for a malformed baselines file
CheckResult run_check(const std::string& baselines_file,
                      const std::vector<std::string>& overrides = {}, int jobs = 0);

// scenario, metric, baseline, now, tolerance, verdict
std::string check_table(const CheckResult& result);

// JUnit XML: one test suite, one test case per scenario and metric
void write_junit(const CheckResult& result, const std::string& file);

// the baselines file with every value replaced by the run's (tolerances
// recomputed: 5 % of the value, at least the metric's floor); the old and
// new values are in `result`
void rewrite_baselines(const std::string& baselines_file, const CheckResult& result);

}  // namespace ppfc::app
