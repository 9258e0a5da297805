#include <cstdint>
#include <cstdio>
#include <memory>
#include <tuple>

#include "cli/command.hpp"
#include "report/table.hpp"
#include "sweep/merge.hpp"
#include "sweep/study.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_report.hpp"

namespace ppfc::app::cli {

namespace {

// ppfc-sim sweep: Monte-Carlo trials
struct SweepCommand {
  std::string file, out, shard = "0/1";
  int trials = 0, jobs = 0;
  std::uint64_t seed = 0;
  bool resume = false, restart = false, keep_runs = false;
  ScenarioFlags flags;
  CLI::App* cmd = nullptr;

  CLI::App* add(CLI::App& app) {
    cmd = app.add_subcommand("sweep", "Monte-Carlo trials over scenario keys");
    cmd->add_option("sweep", file, "sweep YAML (scenarios/sweeps/)")->required();
    cmd->add_option("--out", out, "output folder")->required();
    cmd->add_option("--trials", trials, "number of trials (default: the file's)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--jobs", jobs, "parallel trials (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--seed", seed, "sweep seed (default: the file's)");
    cmd->add_option("--shard", shard, "run only trials t with t % N == I")->capture_default_str();
    cmd->add_flag("--resume", resume, "continue the sweep already in --out");
    cmd->add_flag("--restart", restart, "start the sweep in --out over");
    cmd->add_flag("--keep-runs", keep_runs, "keep each trial's run folder");
    add_scenario_flags(cmd, flags);
    return cmd;
  }

  int operator()() const {
    SweepSpec spec = load_sweep(file);
    spec.command_line_overlays = flags.overlays;
    spec.command_line_sets = flags.sets;
    SweepOptions o;
    o.out_dir = out;
    if (cmd->count("--trials")) o.trials = trials;
    if (cmd->count("--seed")) o.seed = seed;
    o.jobs = jobs;
    std::tie(o.shard_index, o.shard_count) = parse_shard(shard);
    o.resume = resume;
    o.restart = restart;
    o.keep_runs = keep_runs;
    o.quiet = flags.quiet;
    const SweepOutcome r = run_sweep(spec, o);
    std::printf("%s: %d trials run, %d already done, %d failed in %s/trials.csv, %.1f s\n",
                spec.name.c_str(), r.runs, r.skipped, r.failures, out.c_str(), r.wall_time_s);
    std::printf("summary in %s/%s, histograms in %s/%s\n", out.c_str(), kSummaryMd, out.c_str(),
                kSweepPng);
    print_summary(r.summary, flags.quiet);
    return r.failures == 0 ? 0 : 1;
  }
};

// ppfc-sim merge: the shard folders of one study into one
struct MergeCommand {
  std::vector<std::string> dirs;
  std::string out;
  bool partial = false;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand("merge", "merge the shard folders of one sweep");
    c->add_option("dirs", dirs, "shard folders (or merged ones)")->required();
    c->add_option("--out", out, "merged folder")->required();
    c->add_flag("--partial", partial,
                "merge although shards or trials are missing (summary.json lists them)");
    c->footer(
        "Refused with exit code 2, before anything is written: a folder without trials.csv\n"
        "or sweep.json, folders of different studies (sweep file bytes, seed, trial count,\n"
        "shard count, trial 0's scenario), a shard given twice, and, without --partial, a\n"
        "missing shard or a shard that did not finish.");
    return c;
  }

  int operator()() const {
    const MergeOutcome m = merge_sweeps(dirs, out, partial);
    std::printf("merged %zu folder%s into %s: %d of %d trials of %s\n", dirs.size(),
                dirs.size() == 1 ? "" : "s", out.c_str(), m.trials, m.study.trials,
                describe(m.study).c_str());
    if (!m.missing.empty()) std::printf("partial: %s\n", m.missing.c_str());
    return 0;
  }
};

}  // namespace

std::vector<Command> sweep_commands(CLI::App& app) {
  const auto sweep = std::make_shared<SweepCommand>();
  const auto merge = std::make_shared<MergeCommand>();
  return {{sweep->add(app), [sweep] { return (*sweep)(); }},
          {merge->add(app), [merge] { return (*merge)(); }}};
}

}  // namespace ppfc::app::cli
