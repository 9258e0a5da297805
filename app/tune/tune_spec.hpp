#pragma once

// A tune file (scenarios/tune/*.yaml): which scenario keys to tune, within
// which bounds, on which scenarios and seeds, for which objective and under
// which hard limits.
//
//   name: plus
//   scenarios: [../nominal.yaml, ../spiral.yaml]   # relative to this file
//   seeds: [1, 2]
//   set: {controller.horizon: 16}                 # every evaluation (optional)
//   parameters:                                   # scenario keys of real type
//     controller.k_d: {min: 1.0e4, max: 1.0e9, scale: log}
//     layer_height.gain: {min: 1, max: 10, scale: linear}
//   objective:                                    # sum of weight * metric / scale
//     tracking_rms_mm: {weight: 1.0, scale: 0.05}
//   limits:                                       # a run breaking one: infeasible
//     outcome: completed
//     nozzle_contacts: {max: 0}
//   aggregate: mean        # or max, over the (scenario, seed) runs
//   algorithm: bobyqa      # bobyqa, sbplx, neldermead, cobyla (NLopt)
//   max_evaluations: 40
//   initial_step: 0.1      # in the normalised [0, 1] coordinates (optional)
//   seed: 1                # nlopt::srand
//
// Malformed files throw ScenarioError naming file, line, column and key.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metrics/outcome.hpp"
#include "scenario/metric_limits.hpp"
#include "scenario/scenario.hpp"
#include "tune/optimizer.hpp"
#include "yaml/error.hpp"

namespace ppfc::app {

struct TuneParameter {
  std::string key;  // scenario key path ("controller.k_d")
  double min = 0, max = 1;
  bool log = false;  // optimised in log10
  // where the search starts; without it, the first scenario's value (with set:)
  std::optional<double> start;
  SourceMark mark;  // where it was defined
};

struct ObjectiveTerm {
  MetricId metric = MetricId::tracking_rms_mm;
  double weight = 1, scale = 1;
};

enum class Aggregate { mean, max };

struct TuneSpec {
  std::string file;  // absolute path of the tune file
  std::string file_as_given;
  std::string name;
  std::vector<std::string> scenarios;  // absolute paths
  std::vector<std::uint64_t> seeds = {1};
  // key, YAML value and where: applied (in order) before the parameters
  struct Fixed {
    std::string key, value;
    SourceMark mark;
  };
  std::vector<Fixed> set;
  std::vector<TuneParameter> parameters;
  std::vector<ObjectiveTerm> objective;
  std::vector<MetricLimit> limits;
  std::optional<Outcome> required_outcome;  // limits.outcome (none: any)
  Aggregate aggregate = Aggregate::mean;
  Algorithm algorithm = Algorithm::bobyqa;
  int max_evaluations = 40;
  double initial_step = 0.1;
  std::uint64_t seed = 1;
  // ppfc-sim tune's --overlay files and --set assignments, laid over every
  // run after the parameters (empty as load_tune reads the file)
  std::vector<std::string> command_line_overlays, command_line_sets;
};

// Reads and checks a tune file: parameters must be scenario keys of real type
// (an unknown one gets the closest key as a suggestion), bounds ordered and
// taken by the key, metrics known; the scenarios load with the set: keys and
// each bound applied.
TuneSpec load_tune(const std::string& file);

// the bounds and start of the optimiser: the first scenario's value of each
// key after set:, clipped into the bounds
Bounds tune_bounds(const TuneSpec& spec);

// one run's scenario: the file with set:, the seed, the parameter values,
// then --overlay and --set
Scenario tune_scenario(const TuneSpec& spec, const std::string& scenario_file, std::uint64_t seed,
                       const std::vector<double>& values);

// the metrics an evaluation records: the objective's, then the limits' that
// are not among them
std::vector<MetricId> recorded_metric_ids(const TuneSpec& spec);

// history.csv's columns after the objective: the names of
// recorded_metric_ids, then runs_not_completed
std::vector<std::string> recorded_metrics(const TuneSpec& spec);

// tuned.yaml's body: the set: keys and the parameters at these values as a
// partial scenario, nested by section (a scenario overlay)
std::string overlay_yaml(const TuneSpec& spec, const std::vector<double>& values);

const char* algorithm_name(Algorithm a);

}  // namespace ppfc::app
