#pragma once

// The checks that involve more than one key, and the files a scenario names.
// Internal to ppfc_scenario.

#include <map>
#include <string>

#include "scenario/scenario.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app::detail {

// where a key was set, and when (a later order was applied later)
struct Origin {
  SourceMark mark;
  int order = 0;
};
using Origins = std::map<std::string, Origin>;

// throws ScenarioError; a rule that fails blames the key set last among the
// keys it involves, at the place it was set (fallback if it was never set)
void check_scenario(const Scenario& s, const Origins& origins, const SourceMark& fallback);

}  // namespace ppfc::app::detail
