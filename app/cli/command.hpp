#pragma once

// The subcommands of ppfc-sim (app/main.cpp), one struct each, in a file per
// subcommand folder: the scenario's own (run, validate, render, view, keys,
// metrics), sweep and merge, check, compare, budget and tune. Each file
// registers its subcommands on the application and hands back what runs
// each.

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace ppfc::app::cli {

// a registered subcommand and what it does when given (its exit code)
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

// the flags every subcommand that runs scenarios has, meaning the same on
// each: --overlay files laid over every scenario after what the subcommand
// itself lays over it, then --set, then the checks between keys; --quiet
struct ScenarioFlags {
  std::vector<std::string> overlays, sets;
  bool quiet = false;
};

inline void add_scenario_flags(CLI::App* c, ScenarioFlags& f) {
  c->add_option("--overlay", f.overlays,
                "lay an overlay file over every scenario before --set (scenarios/tuned/plus.yaml)");
  c->add_option("--set", f.sets, "override a key: key.path=value (a YAML value), after --overlay");
  c->add_flag("--quiet", f.quiet, "no progress on stderr");
}

// a study's summary.md as the study wrote it (its text, from memory), unless quiet
inline void print_summary(const std::string& summary, bool quiet) {
  if (quiet) return;
  std::cout << '\n' << summary << std::flush;
}

std::vector<Command> scenario_commands(
    CLI::App& app);                                    // run, render, validate, view, keys, metrics
std::vector<Command> sweep_commands(CLI::App& app);    // sweep, merge
std::vector<Command> check_commands(CLI::App& app);    // check
std::vector<Command> compare_commands(CLI::App& app);  // compare
std::vector<Command> budget_commands(CLI::App& app);   // budget
std::vector<Command> tune_commands(CLI::App& app);     // tune

}  // namespace ppfc::app::cli
