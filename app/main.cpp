// ppfc-sim: the testbed's command line.
//
//   ppfc-sim run SCENARIO --out DIR [--set key.path=value ...] [--quiet]
//   ppfc-sim validate SCENARIO [--set ...]
//   ppfc-sim keys
//   ppfc-sim sweep SWEEP --out DIR [--trials N] [--jobs J] [--seed S] [--shard I/N]
//                  [--resume] [--keep-runs] [--quiet]
//   ppfc-sim merge DIR... --out DIR
//   ppfc-sim render RUN_DIR [--out PNG] [--camera closeup|wide|all] [--width W --height H]
//                   [--frames N]
//   ppfc-sim check [BASELINES] [--junit FILE] [--set ...] [--jobs J] [--rewrite]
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
#include "check/check.hpp"
#include "render/render.hpp"
#include "sweep/sweep.hpp"

namespace {

using namespace ppfc::app;

int run_command(const std::string& file, const std::vector<std::string>& sets,
                const std::string& out, bool quiet) {
  const Scenario scenario = load_scenario(file, sets);
  const World world = build_world(scenario);
  const RunResult result = run_world(world, {out, quiet, false, {}});
  const RunMetrics& m = result.metrics;
  std::printf("%s: %s, path %.1f %% printed (coverage %.1f %%), tracking rms %.4f mm (max %.4f), "
              "position rms %.4f mm (floor %.4f), angle rms %.4f deg, layer height rms %.4f mm "
              "(max %.4f), speed along the path p50 %.2f / max %.2f mm/s, backtrack %.3f mm, "
              "solve %.3f ms mean / %.3f p99, %.1fx real time\n",
              scenario.name.c_str(), m.outcome.c_str(), 100 * m.path_completion,
              100 * m.path_coverage, m.tracking_rms_mm, m.tracking_max_mm, m.position_rms_mm,
              m.position_floor_rms_mm, m.angle_rms_deg, m.layer_height_rms_error_mm,
              m.layer_height_max_error_mm, m.speed_along_path_p50_mm_s,
              m.speed_along_path_max_mm_s, m.backtrack_mm, m.solve_time_mean_ms,
              m.solve_time_p99_ms, m.realtime_factor);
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

struct SweepArgs {
  std::string file, out, shard = "0/1";
  int trials = 0, jobs = 0;
  std::uint64_t seed = 0;
  bool resume = false, keep_runs = false;
};

int sweep_command(const SweepArgs& a, bool quiet, CLI::App& cmd) {
  const SweepSpec spec = load_sweep(a.file);
  SweepOptions o;
  o.out_dir = a.out;
  if (cmd.count("--trials")) o.trials = a.trials;
  if (cmd.count("--seed")) o.seed = a.seed;
  o.jobs = a.jobs;
  std::tie(o.shard_index, o.shard_count) = parse_shard(a.shard);
  o.resume = a.resume;
  o.keep_runs = a.keep_runs;
  o.quiet = quiet;
  const SweepOutcome r = run_sweep(spec, o);
  std::printf("%s: %d trials run, %d already done, %d failed in %s/trials.csv, %.1f s\n",
              spec.name.c_str(), r.trials_run, r.trials_skipped, r.failures, a.out.c_str(),
              r.wall_time_s);
  return r.failures == 0 ? 0 : 1;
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
  bool render_after = false;
  run->add_flag("--render", render_after, "render the finished run (both cameras)");

  std::string render_dir;
  RenderOptions render_options;
  CLI::App* render = app.add_subcommand("render", "off-screen pictures of a finished run");
  render->add_option("run_dir", render_dir, "a ppfc-sim run folder")->required();
  render->add_option("--out", render_options.out, "PNG file (one camera)");
  render->add_option("--camera", render_options.camera, "closeup, wide or all")
      ->capture_default_str();
  render->add_option("--width", render_options.width, "pixels")->capture_default_str();
  render->add_option("--height", render_options.height, "pixels")->capture_default_str();
  render->add_option("--frames", render_options.frames, "also a frame sequence in RUN_DIR/frames/")
      ->check(CLI::NonNegativeNumber);

  CLI::App* validate = app.add_subcommand("validate", "check a scenario without running it");
  validate->add_option("scenario", scenario_file, "scenario YAML")->required();
  validate->add_option("--set", sets, "override a key: key.path=value (a YAML value)");

  CLI::App* keys = app.add_subcommand("keys", "list every scenario key with its type and unit");

  SweepArgs sweep_args;
  CLI::App* sweep = app.add_subcommand("sweep", "Monte-Carlo trials over scenario keys");
  sweep->add_option("sweep", sweep_args.file, "sweep YAML (scenarios/sweeps/)")->required();
  sweep->add_option("--out", sweep_args.out, "output folder")->required();
  sweep->add_option("--trials", sweep_args.trials, "number of trials (default: the file's)")
      ->check(CLI::PositiveNumber);
  sweep->add_option("--jobs", sweep_args.jobs, "parallel trials (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  sweep->add_option("--seed", sweep_args.seed, "sweep seed (default: the file's)");
  sweep->add_option("--shard", sweep_args.shard, "run only trials t with t % N == I")
      ->capture_default_str();
  sweep->add_flag("--resume", sweep_args.resume, "continue the sweep already in --out");
  sweep->add_flag("--keep-runs", sweep_args.keep_runs, "keep each trial's run folder");
  sweep->add_flag("--quiet", quiet, "no progress on stderr");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* merge = app.add_subcommand("merge", "merge sweep shard folders");
  merge->add_option("dirs", merge_dirs, "shard folders")->required();
  merge->add_option("--out", merge_out, "merged folder")->required();

  std::string baselines = std::string(PPFC_SOURCE_DIR) + "/scenarios/regression/baselines.yaml";
  std::string junit;
  std::vector<std::string> check_sets;
  int check_jobs = 0;
  bool rewrite = false;
  CLI::App* check = app.add_subcommand("check", "the regression gate on the error metrics");
  check->add_option("baselines", baselines, "baselines file")->capture_default_str();
  check->add_option("--junit", junit, "write JUnit XML for CI dashboards");
  check->add_option("--set", check_sets, "override a key in every scenario (experiments)");
  check->add_option("--jobs", check_jobs, "parallel scenarios (default: all cores)");
  check->add_flag("--rewrite", rewrite,
                  "replace the baselines with this run's values (scripts/rebaseline.sh)");

  CLI11_PARSE(app, argc, argv);
  install_mujoco_error_handler();
  try {
    if (*run) {
      const int code = run_command(scenario_file, sets, out_dir, quiet);
      if (render_after) {
        for (const std::string& f : render_run(out_dir, {})) std::printf("rendered %s\n", f.c_str());
      }
      return code;
    }
    if (*render) {
      for (const std::string& f : render_run(render_dir, render_options)) {
        std::printf("rendered %s\n", f.c_str());
      }
      return 0;
    }
    if (*validate) return validate_command(scenario_file, sets);
    if (*sweep) return sweep_command(sweep_args, quiet, *sweep);
    if (*check) {
      const CheckResult r = run_check(baselines, check_sets, check_jobs);
      std::cout << check_table(r);
      if (!junit.empty()) write_junit(r, junit);
      if (rewrite) {
        rewrite_baselines(baselines, r);
        std::printf("rewrote %s\n", baselines.c_str());
        return 0;
      }
      return r.passed ? 0 : 1;
    }
    if (*merge) {
      merge_sweeps(merge_dirs, merge_out);
      std::printf("merged %zu folders into %s\n", merge_dirs.size(), merge_out.c_str());
      return 0;
    }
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
