#pragma once

// Where ppfc-sim's data lives: the folder that holds scenes/, assets/,
// scenarios/ and scripts/ (the default baselines file, the overlay of
// --controllers plus, scripts/plot_run.py). Scenario files named on the
// command line are not looked up here: they stay relative to the working
// directory, and their own references relative to themselves.

#include <filesystem>
#include <string>

namespace ppfc::app {

// The first of: the folder env names (PPFC_DATA_DIR; ppfc::Error naming it
// when it is not a folder), exe's ../share/ppfc if that is a folder (an
// installed tree), else compiled_in (the source tree, for the build tree).
// env may be null or empty (unset).
std::filesystem::path resolve_data_dir(const char* env, const std::filesystem::path& exe,
                                       const std::filesystem::path& compiled_in);

// resolve_data_dir for this process: getenv("PPFC_DATA_DIR"), /proc/self/exe
// and the source tree this library was compiled from
std::string data_dir();

}  // namespace ppfc::app
