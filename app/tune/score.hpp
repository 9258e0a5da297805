#pragma once

// The score of one evaluation of ppfc-sim tune: its (scenario, seed) runs
// against the tune file's limits and objective.

#include <nlohmann/json.hpp>

#include "tune/optimizer.hpp"
#include "tune/tune_spec.hpp"

namespace ppfc::app {

// the score of an evaluation's runs: infeasible when a run broke a limit
// (objective infeasible_objective(violation)), else the weighted sum of the
// aggregated objective metrics over their scales; recorded as in
// recorded_metrics(spec). Each run is {"scenario", "seed", "metrics":
// metrics.json's} or {.., "error"}.
Evaluation score_runs(const TuneSpec& spec, const nlohmann::json& runs);

}  // namespace ppfc::app
