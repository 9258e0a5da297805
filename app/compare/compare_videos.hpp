#pragma once

// ppfc-sim compare --video: the side-by-side video of each scenario and seed
// of a finished compare (render/video.hpp), one tile per controller.

#include <string>
#include <vector>

#include "compare/compare.hpp"
#include "render/video.hpp"

namespace ppfc::app {

// into DIR/videos/<scenario stem>_seed_<k>.mp4, one file per group of
// compare_groups(); the files written
std::vector<std::string> render_compare_videos(const CompareOptions& compare, VideoOptions options,
                                               bool quiet);

}  // namespace ppfc::app
