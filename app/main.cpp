// ppfc-sim: the testbed's command line.
//
//   ppfc-sim run SCENARIO --out DIR [--set key.path=value ...] [--quiet]
//   ppfc-sim validate SCENARIO [--set ...]
//   ppfc-sim keys
//
// Exit codes: 0 success, 1 a run that did not complete, 2 bad input.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "ppfc/error.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "sim/mujoco_handles.hpp"

namespace {

using namespace ppfc::app;

int run_command(const std::string& file, const std::vector<std::string>& sets,
                const std::string& out, bool quiet) {
  const Scenario scenario = load_scenario(file, sets);
  const World world = build_world(scenario);
  const RunResult result = run_world(world, {out, quiet, false});
  const RunMetrics& m = result.metrics;
  std::printf("%s: %s, path %.1f %%, position rms %.4f mm, angle rms %.4f deg, layer height rms "
              "%.4f mm (max %.4f), solve %.3f ms mean / %.3f p99, %.1fx real time\n",
              scenario.name.c_str(), m.outcome.c_str(), 100 * m.path_completion,
              m.position_rms_mm, m.angle_rms_deg, m.layer_height_rms_error_mm,
              m.layer_height_max_error_mm, m.solve_time_mean_ms, m.solve_time_p99_ms,
              m.realtime_factor);
  std::printf("results in %s\n", out.c_str());
  return exit_code(m);
}

int validate_command(const std::string& file, const std::vector<std::string>& sets) {
  const Scenario scenario = load_scenario(file, sets);
  const World world = build_world(scenario);
  std::printf("%s: valid; path of %d points, %.1f mm, normals vary by %.1f deg, %.0f mm^2\n",
              file.c_str(), world.path.size(), world.path.total_length() * 1e3,
              world.plan.max_normal_variation_deg, world.plan.area_mm2);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ppfc-sim: the PPFC testbed (MuJoCo Panda printing on a deformed skin)"};
  app.require_subcommand(1);

  std::string scenario_file, out_dir;
  std::vector<std::string> sets;
  bool quiet = false;

  CLI::App* run = app.add_subcommand("run", "run a scenario in closed loop");
  run->add_option("scenario", scenario_file, "scenario YAML")->required();
  run->add_option("--out", out_dir, "output folder")->required();
  run->add_option("--set", sets, "override a key: key.path=value (a YAML value)");
  run->add_flag("--quiet", quiet, "no progress on stderr");

  CLI::App* validate = app.add_subcommand("validate", "check a scenario without running it");
  validate->add_option("scenario", scenario_file, "scenario YAML")->required();
  validate->add_option("--set", sets, "override a key: key.path=value (a YAML value)");

  CLI::App* keys = app.add_subcommand("keys", "list every scenario key with its type and unit");

  CLI11_PARSE(app, argc, argv);
  install_mujoco_error_handler();
  try {
    if (*run) return run_command(scenario_file, sets, out_dir, quiet);
    if (*validate) return validate_command(scenario_file, sets);
    if (*keys) {
      std::cout << describe_schema();
      return 0;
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
