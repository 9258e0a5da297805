#pragma once

// Off-screen pictures of a finished run with MuJoCo's own renderer on an
// OSMesa context (no display, no GPU): the arm in its final pose, the true
// skin, the deposited bead (capsules along deposit.csv, coloured by the
// layer-height error, with a legend) and the intended path (where the plan
// meant to print on the patient) as a thin line, all moved with the skin
// (replay_scene.hpp draws them; video.hpp replays the run as a video).
//
// Cameras: "closeup" looks down at the print area, "wide" shows the arm and
// the forearm; "all" renders both.

#include <string>
#include <vector>

namespace ppfc::app {

struct RenderOptions {
  std::string camera = "all";  // closeup, wide or all
  int width = 1600, height = 1200;
  std::string out;  // PNG file (one camera) or "" for RUN_DIR/render_<camera>.png
};

// the camera names render_run accepts
const std::vector<std::string>& camera_names();

// Renders run_dir (a ppfc-sim run folder: scenario.yaml, trace.csv,
// deposit.csv, path.csv); returns the files written. Throws ppfc::Error
// naming the file for a folder that is not a finished run, an unknown camera
// or an OSMesa failure.
std::vector<std::string> render_run(const std::string& run_dir, const RenderOptions& options);

}  // namespace ppfc::app
