#pragma once

// The end of a run: the metrics its trace determines, and its files
// (path.csv, achievable_path.csv, deposit.csv, scenario.yaml,
// registration.json, metrics.json; trace.csv is written as the run goes).

#include <string>
#include <vector>

#include "metrics/metrics.hpp"
#include "run/recorder.hpp"
#include "run/world.hpp"

namespace ppfc::app {

// deposit.csv as write_run_outputs writes it; throws ppfc::Error naming the line
std::vector<DepositPoint> read_deposit_csv(const std::string& file);

// every file but trace.csv into dir, each written atomically
void write_run_outputs(const std::string& dir, const World& w, const RunMetrics& m,
                       const std::vector<DepositPoint>& deposit);

// metrics.json alone (the last file write_run_outputs writes)
void write_metrics_json(const std::string& dir, const RunMetrics& m);

}  // namespace ppfc::app
