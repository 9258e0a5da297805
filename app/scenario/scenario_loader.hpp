#pragma once

// Loading, overriding, validating and writing scenarios (scenarios/*.yaml).
// Every key is optional; its default is the one in scenario.hpp. Anything
// malformed throws one ScenarioError naming the file, line, column, key,
// what was expected and what was found:
//   nominal.yaml:12:12: key 'path.pattern': expected one of raster, spiral,
//   figure_eight, found 'hexagon'

#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "yaml/error.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

// reads a scenario file and applies `key.path=value` overrides (the values
// are YAML: `path.pattern=spiral`, `calibration.translation_mm=[1,0,-2]`);
// relative file names resolve against the file's folder, name defaults to
// the file's stem
Scenario load_scenario(const std::string& file, const std::vector<std::string>& overrides = {});

// one layer laid over a scenario: an overlay file (all of it, or only some of
// its top-level sections), or, when file is "", key.path=value assignments
// (relative file names against the working directory), named origin in
// messages ("--set", "--controllers clik")
struct ScenarioLayer {
  std::string file;
  std::vector<std::string> sections;  // empty: the whole file
  std::vector<std::string> sets;
  std::string origin = "--set";
};

// the one way a scenario is composed: the file, checked; then each layer in
// order, each followed by the checks between keys. A rule that fails blames
// the key set last among its keys, where it was set (a layer's file and
// line, or its origin), so one mistake names one key in every command.
Scenario compose_layers(const std::string& file, const std::vector<ScenarioLayer>& layers);

// the scenario a command runs (ppfc-sim run, validate, check): the file,
// checked; each overlay laid over it in order (apply_overlay), checked; then
// the `key.path=value` assignments of --set; then the checks between keys.
// A rule that fails blames the key set last among its keys, where it was set
// (an overlay's line, "--set"), so one mistake names one key in every command.
Scenario compose_scenario(const std::string& file, const std::vector<std::string>& overlays,
                          const std::vector<std::string>& sets);

// the same from text; source_name is used in messages, as source_file, for
// the default name (its stem) and for relative paths (its folder)
Scenario load_scenario_string(const std::string& yaml, const std::string& source_name,
                              const std::vector<std::string>& overrides = {});

// sets one key (or a whole section, given a YAML map) from a YAML value,
// checking its type and range; origin names the source in messages ("--set",
// "sweep.yaml:12:5"); relative paths resolve against base_dir (default: the
// working directory). Call validate_scenario once all overrides are applied.
void apply_override(Scenario& scenario, const std::string& key_path, const std::string& yaml_value,
                    const std::string& origin, const std::string& base_dir = "");

// applies a `key.path=value` string, as given to --set; a relative file name
// resolves against base_dir (default: the working directory)
void apply_override_string(Scenario& scenario, const std::string& assignment,
                           const std::string& origin = "--set", const std::string& base_dir = "");

// a file named by a study file's value for a key (a sweep's set: or choice,
// a tune file's set:): when the key is a file key and the value names a
// file, the file must be there, resolved against site.base_dir; refused
// naming the study file's line and the key otherwise
void check_named_file(const std::string& key, const YAML::Node& value, const detail::Site& site);

// the checks that involve more than one key (spacings, ranges, time steps)
// and the files a scenario names; errors name origin as their source
void validate_scenario(const Scenario& scenario, const std::string& origin);

// the resolved scenario, every key in schema order; load_scenario_string
// reads it back to the same settings
std::string to_yaml(const Scenario& scenario);

// 16 hex digits, FNV-1a 64 of to_yaml() without source_file and with paths
// relative to the scenario's folder: the same tree elsewhere hashes equally
std::string scenario_hash(const Scenario& scenario);

// every schema key equal (source_file is not compared)
bool same_settings(const Scenario& a, const Scenario& b);

// one line per key: path, type, range, unit, default, description
std::string describe_schema();

}  // namespace ppfc::app
