#include <cstdio>
#include <iostream>
#include <memory>

#include "check/check.hpp"
#include "check/check_report.hpp"
#include "cli/command.hpp"
#include "common/data_dir.hpp"
#include "report/table.hpp"

namespace ppfc::app::cli {

namespace {

// ppfc-sim check: the regression gate
struct CheckCommand {
  std::string baselines;  // empty: the data folder's
  std::string junit, out;
  CheckOptions o;
  ScenarioFlags flags;
  bool rewrite = false;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand("check", "the regression gate on the error metrics");
    c->add_option(
        "baselines", baselines,
        "baselines file (default: the data folder's scenarios/regression/baselines.yaml)");
    c->add_option("--only", o.only, "run only these scenarios of the file, comma separated")
        ->delimiter(',');
    c->add_option("--junit", junit, "write JUnit XML for CI dashboards");
    c->add_option("--out", out, "write check.csv, summary.md and check.png into this folder");
    c->add_option("--jobs", o.jobs, "parallel scenarios (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    c->add_flag("--rewrite", rewrite,
                "replace the baselines with this run's values (scripts/rebaseline.sh)");
    add_scenario_flags(c, flags);
    return c;
  }

  int operator()() {
    const std::string file =
        baselines.empty() ? data_dir() + "/scenarios/regression/baselines.yaml" : baselines;
    o.overlays = flags.overlays;
    o.sets = flags.sets;
    if (!flags.quiet) {
      o.on_scenario = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    }
    const CheckResult r = run_check(file, o);
    std::cout << check_table(r);
    if (!junit.empty()) write_junit(r, junit);
    if (!out.empty()) {
      write_check_files(r, out);
      std::printf("%s/%s, %s/%s, %s/%s\n", out.c_str(), kCheckCsv, out.c_str(), kSummaryMd,
                  out.c_str(), kCheckPng);
    }
    if (!rewrite) return r.passed ? 0 : 1;
    rewrite_baselines(file, r);
    std::printf("rewrote %s\n", file.c_str());
    return 0;
  }
};

}  // namespace

std::vector<Command> check_commands(CLI::App& app) {
  const auto check = std::make_shared<CheckCommand>();
  return {{check->add(app), [check] { return (*check)(); }}};
}

}  // namespace ppfc::app::cli
