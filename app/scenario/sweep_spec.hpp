#pragma once

// A Monte-Carlo sweep (scenarios/sweeps/*.yaml): a base scenario, fixed
// overrides, and a distribution for any scenario key. Trial i draws its
// values from a generator seeded by the sweep seed and i alone, so any split
// into shards or jobs gives the same trials.
//
//   name: calibration
//   base: ../nominal.yaml          # relative to this file
//   seed: 7
//   trials: 200
//   set:                           # applied to every trial
//     path.area_mm2: 100
//   parameters:
//     calibration.translation_mm: {distribution: ball, max: 3.0}
//     calibration.rotation_deg: {distribution: ball, max: 2.0}
//     rangefinder.noise_std_mm: {distribution: uniform, min: 0.0, max: 0.02}
//     seed: {distribution: integer, min: 1, max: 1000000}
//   limits:                        # optional: each trial's pass criteria
//     tracking_max_mm: {max: 0.3}
//     nozzle_contacts: {max: 0}
//   trial_seeds: per_trial         # or common (see TrialSeeds)
//
// Distributions: uniform {min, max}; normal {mean, std}; integer {min, max}
// (inclusive); choice {values: [...]} (YAML values; a file name resolves
// against the sweep file's folder, as in set:); ball {max[, min]}: a
// 3-vector in a uniformly random direction whose length is uniform in
// [min, max] (min defaults to 0). Limits (scenario/metric_limits.hpp) are
// {max: X} and/or {min: X} on a numeric metric of metrics.json: the sweep's
// summary counts the trials that break each, and its picture draws each on
// the metric's histogram. Malformed files throw ScenarioError naming
// file, line, column and key.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/metric_limits.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

// How the trials' scenarios are seeded (the scenario's seed: its sensor
// noise, skin, scan, patient and robot draws):
// - per_trial (the default): each trial a seed of its own, derive_seed(draw
//   seed, 0), the draw seed being derive_seed(sweep seed, trial): the
//   Monte-Carlo reading, every random draw of the scenario varies with the
//   parameters. A drawn `seed` parameter is the trial's seed instead.
// - common: every trial keeps the base scenario's seed (common random
//   numbers): the trials differ only in the parameters drawn, the right
//   reading for a parameter's effect. A drawn `seed` contradicts it, and so
//   does a `seed` in set: with per_trial written out (both refused); a file
//   that does not say which and sets `seed` is common.
enum class TrialSeeds { per_trial, common };

struct SweepParameter {
  enum class Kind { uniform, normal, integer, choice, ball };
  std::string key;  // scenario key path
  Kind kind = Kind::uniform;
  double min = 0.0, max = 0.0;      // uniform, integer, ball (length)
  double mean = 0.0, std = 0.0;     // normal
  std::vector<std::string> values;  // choice: YAML texts
  SourceMark mark;                  // where it was defined
};

struct SweepSpec {
  std::string file;       // absolute path of the sweep file
  std::string spec_hash;  // its bytes' fingerprint (common/hash.hpp): an edit is another study
  std::string name;
  std::string base;  // absolute path of the base scenario
  // overlay files (scenario/overlay.hpp) laid over the base in order, before set
  std::vector<std::string> overlays;
  std::uint64_t seed = 1;
  int trials = 100;
  TrialSeeds trial_seeds = TrialSeeds::per_trial;
  std::vector<std::string> set;  // "key=value" applied to every trial
  std::vector<SweepParameter> parameters;
  std::vector<MetricLimit> limits;  // in the file's order
  // ppfc-sim sweep's --overlay files and --set assignments, laid over every
  // trial after its draw (empty as load_sweep reads the file)
  std::vector<std::string> command_line_overlays, command_line_sets;
};

// one trial's draw: its seed, the overrides, and the numbers for trials.csv
struct TrialDraw {
  int trial = 0;
  std::uint64_t seed = 0;  // the seed of the draw (sweep seed, trial)
  // the trial's scenario seed (per_trial), before set: and the draws
  std::optional<std::uint64_t> scenario_seed;
  std::vector<std::string> assignments;  // "key=value", after SweepSpec::set
  std::vector<std::string> columns;      // "calibration.translation_mm[0]", ...
  std::vector<std::string> cells;        // their values as text
};

// Reads and checks a sweep file; a dry run applies the draws of the first
// trials to the base scenario, so a value the key does not take is refused
// here, naming the sweep file's line.
SweepSpec load_sweep(const std::string& file);

TrialDraw draw_trial(const SweepSpec& spec, int trial);

// the trial's scenario: the base with the fixed overrides and the draw
Scenario trial_scenario(const SweepSpec& spec, const TrialDraw& draw);

// the parameter columns of trials.csv, in order
std::vector<std::string> parameter_columns(const SweepSpec& spec);

}  // namespace ppfc::app
