#include "cli/view_cli.hpp"

#include <cstdio>
#include <vector>

#include "view/playback.hpp"

namespace ppfc::app {

// the window's options shared by view and run --view
void add_window_options(CLI::App* c, ViewOptions& o, const std::string& at_help) {
  c->add_option_function<std::vector<double>>(
       "--look",
       [&o](const std::vector<double>& v) {
         o.look = Look{v[0], v[1], v[2]};
       },
       "AZIMUTH,ELEVATION,DISTANCE: where the start camera looks from (deg, deg, m)")
      ->expected(3)
      ->delimiter(',');
  c->add_option("--screenshot", o.screenshot,
                "draw one moment (--at) in the window, save it, close");
  c->add_option("--at", o.at, at_help)->check(CLI::NonNegativeNumber);
  c->add_option("--close-after", o.close_after,
                "s: close the window after this much wall time (it prints its frame rate)")
      ->check(CLI::PositiveNumber);
}

CLI::App* ViewCommand::add(CLI::App& app) {
  CLI::App* c = app.add_subcommand(
      "view", "replay a finished run in a window (keys and mouse as in MuJoCo's simulate)");
  c->add_option("run_dir", run_dir, "a ppfc-sim run folder")->required();
  c->add_option("--camera", options.camera, "start preset: closeup, wide or follow")
      ->capture_default_str();
  c->add_option("--speed", options.speed, "sim seconds per wall second (up/down change it)")
      ->capture_default_str()
      ->check(CLI::Range(Playback::kSlowest, Playback::kFastest));
  add_window_options(c, options,
                     "s: where the replay starts (default 0), the screenshot's (default: the end)");
  c->add_flag("--draft", options.draft,
              "frames without anti-aliasing, shadows or the floor's reflection: about a third of "
              "the time");
  return c;
}

int ViewCommand::operator()() const {
  view_run(run_dir, options);
  if (!options.screenshot.empty()) std::printf("saved %s\n", options.screenshot.c_str());
  return 0;
}

}  // namespace ppfc::app
