#pragma once

// What a run hands its folder (folder/run_folder.hpp) besides its record:
// its set-up, taken from the world it was built from.

#include <functional>

#include "folder/run_folder.hpp"
#include "run/world.hpp"

namespace ppfc::app {

// the path, the achievable and intended paths, the skin's mesh and the
// scene of w, as the folder writes them (and a live window draws them)
RunSetup run_setup(const World& w);

// a printing row's tracking error (mm) as tracking_rms_mm measures it
// (printed.csv's tracking_mm), for a window that shows a run in progress
std::function<double(const TraceRow&)> tracking_of(const World& w);

}  // namespace ppfc::app
