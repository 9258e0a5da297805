#pragma once

// ppfc-sim's command-line pieces for the window: the view command, and the
// options run --view shares with it (--look, --screenshot, --at).

#include <CLI/CLI.hpp>
#include <string>

#include "view/view.hpp"

namespace ppfc::app {

// adds --look, --screenshot and --at (with at_help) to c, into o
void add_window_options(CLI::App* c, ViewOptions& o, const std::string& at_help);

// ppfc-sim view: a finished run replayed in a window
struct ViewCommand {
  std::string run_dir;
  ViewOptions options;

  CLI::App* add(CLI::App& app);
  int operator()() const;
};

}  // namespace ppfc::app
