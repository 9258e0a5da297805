#pragma once

// Overlay files: a partial scenario (nested sections, like a scenario file)
// laid over a scenario, as ppfc-sim compare's controllers and ppfc-sim tune's
// results are written:
//
//   # written by ppfc-sim tune ...
//   controller:
//     k_d: 8.0e+07
//     k_a: 6.0e+05
//
// Each key is applied with apply_override, its origin the file, line and
// column where it is written, so an unknown or malformed key throws the
// usual ScenarioError naming them; then the scenario is validated.

#include <string>

#include "scenario/scenario.hpp"

namespace ppfc::app {

// relative file names in the overlay resolve against its folder
void apply_overlay(Scenario& scenario, const std::string& file);

}  // namespace ppfc::app
