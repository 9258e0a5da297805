#pragma once

// The score of one evaluation of ppfc-sim tune: its (scenario, seed) runs
// against the tune file's limits and objective.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "metrics/metrics.hpp"
#include "tune/optimizer.hpp"
#include "tune/tune_spec.hpp"

namespace ppfc::app {

// one run of an evaluation: its scenario file and seed, and its metrics or
// why it has none
struct TuneRun {
  std::string scenario;
  std::uint64_t seed = 0;
  std::optional<RunMetrics> metrics;
  std::string error;
};

// the score of an evaluation's runs: infeasible when a run broke a limit
// (objective infeasible_objective(violation)), else the weighted sum of the
// aggregated objective metrics over their scales; recorded as in
// recorded_metrics(spec)
Evaluation score_runs(const TuneSpec& spec, const std::vector<TuneRun>& runs);

// tune.json's "runs": [{"scenario", "seed", "metrics": metrics.json's} or {.., "error"}]
nlohmann::json runs_json(const std::vector<TuneRun>& runs);

}  // namespace ppfc::app
