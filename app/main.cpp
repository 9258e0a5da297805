// ppfc-sim: the testbed's command line.
//
//   ppfc-sim run SCENARIO --out DIR [--overlay FILE ...] [--set key.path=value ...] [--quiet]
//                [--render] [--video FILE.mp4 [--camera C] [--size WxH] [--fps F] [--speed S]]
//                [--view [--look AZ,EL,DIST] [--screenshot PNG --at SECONDS]]
//   ppfc-sim validate SCENARIO [--overlay FILE ...] [--set ...] [--quiet]
//   ppfc-sim keys
//   ppfc-sim metrics [--json | --markdown [--full]]
//   ppfc-sim sweep SWEEP --out DIR [--trials N] [--jobs J] [--seed S] [--shard I/N]
//                  [--resume | --restart] [--keep-runs] [--overlay ...] [--set ...] [--quiet]
//   ppfc-sim merge DIR... --out DIR [--partial]
//   ppfc-sim render RUN_DIR [--out PNG] [--camera closeup|wide|all] [--size WxH]
//   ppfc-sim render RUN_DIR --video FILE.mp4 [--camera closeup|wide|follow] [--size WxH]
//                   [--fps F] [--speed S] [--quiet]
//   ppfc-sim view RUN_DIR [--camera C] [--look AZ,EL,DIST] [--speed S]
//                 [--screenshot PNG [--at SECONDS]]
//   ppfc-sim check [BASELINES] [--only NAME,...] [--junit FILE] [--out DIR] [--jobs J] [--rewrite]
//                  [--overlay ...] [--set ...] [--quiet]
//   ppfc-sim compare SCENARIO... --controllers paper,plus,clik [--seeds N] [--jobs J]
//                    [--resume | --restart] --out DIR [--overlay ...] [--set ...] [--quiet]
//                    [--video [--camera C] [--size WxH] [--fps F] [--speed S]]
//   ppfc-sim budget SCENARIO... --preset FILE --controllers paper,plus,clik --seeds N --out DIR
//                   [--jobs J] [--resume | --restart] [--overlay ...] [--set ...] [--quiet]
//   ppfc-sim tune TUNE --out DIR [--resume | --restart] [--jobs J] [--max-evaluations N]
//                 [--overlay ...] [--set ...] [--quiet]
//
// Exit codes: 0 success, 1 a run that did not complete, 2 bad input.
// The subcommands themselves are in app/cli/ (cli/command.hpp).
// The default baselines, --controllers plus and the scripts come from
// the data folder (common/data_dir.hpp: PPFC_DATA_DIR, an installed
// <prefix>/share/ppfc, else the source tree); --help names it.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "common/data_dir.hpp"
#include "common/heap.hpp"
#include "ppfc/error.hpp"
#include "sim/mujoco_handles.hpp"

using namespace ppfc::app;
using namespace ppfc::app::cli;

int main(int argc, char** argv) {
  ppfc::app::keep_freed_memory();
  CLI::App app{"ppfc-sim: the PPFC testbed (MuJoCo Panda printing on a deformed skin)"};
  app.require_subcommand(1);
  app.footer([] {
    try {
      return "Data folder (scenes, assets, scenarios, scripts): " + data_dir();
    } catch (const ppfc::Error& e) {
      return std::string(e.what());
    }
  });
  std::vector<Command> commands = scenario_commands(app);
  for (auto* group :
       {&sweep_commands, &check_commands, &compare_commands, &budget_commands, &tune_commands}) {
    for (Command& c : (*group)(app)) commands.push_back(std::move(c));
  }
  // bad options are bad input (exit 2) like every other; --help is not
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  install_mujoco_error_handler();
  try {
    for (const Command& c : commands) {
      if (*c.app) return c.run();
    }
  } catch (const ppfc::Error& e) {
    std::fprintf(stderr, "ppfc-sim: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppfc-sim: unexpected error: %s\n", e.what());
    return 2;
  }
  return 0;
}
