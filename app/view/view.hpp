#pragma once

// ppfc-sim view and run --view: a print in a window, as MuJoCo's simulate
// shows a simulation (view/replay_window.hpp has the keys and the mouse).
// `view` replays a finished run from its trace; `run --view` shows a run
// live while it prints, the window drawing the latest step at its own rate
// (view/live_feed.hpp), and replays it when it has finished. With a
// screenshot, the window draws one moment, saves it as a PNG and closes.

#include <functional>
#include <optional>
#include <string>

#include "run/runner.hpp"
#include "run/world.hpp"
#include "view/replay_window.hpp"

namespace ppfc::app {

struct ViewOptions {
  std::string camera = "follow";   // the preset the window starts with (view_names())
  std::optional<Look> look;        // where that preset looks from, if not its own
  double speed = 1.0;              // replay: sim seconds per wall second
  int width = 1280, height = 800;  // the window's size at the start, screen pixels
  std::string screenshot;          // a PNG of the moment `at`; then the window closes
  // s: where the replay starts (default 0) or the screenshot's moment
  // (default: the run's end)
  std::optional<double> at;
  bool draft = false;                 // frames at Quality::draft (render/replay_scene.hpp)
  std::optional<double> close_after;  // s of wall time, then the window closes
};

// Replays run_dir (a ppfc-sim run folder) until the window is closed, or
// saves the screenshot. Throws ppfc::Error for a folder that is not a
// finished run, a time after its end, an unknown camera, or a machine
// without a display (saying what to do instead).
void view_run(const std::string& run_dir, const ViewOptions& options);

// run_world(world, options) on a thread of its own while this thread's
// window shows it; finished (may be empty) is called on the run's thread as
// soon as the run ends, while the window stays open on the finished run
// until it is closed. With a screenshot, the window saves the moment the
// run reaches `at` (its end if it ends before) and closes; the run goes on
// to its end. Closing the window early does not stop the run. Returns the
// run's result, once the run has ended and the window is closed. The window
// opens before the run starts: without a display nothing runs.
RunResult run_viewed(const World& world, RunOptions options, const ViewOptions& view,
                     const std::function<void(const RunResult&)>& finished);

}  // namespace ppfc::app
