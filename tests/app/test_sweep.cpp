// Monte-Carlo sweeps: draws that depend on (seed, trial) alone, sweep files
// refused with their line and key, shards that merge into the single run,
// --resume after a crash, and one writer per folder.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "metrics/metric_facts.hpp"
#include "ppfc/error.hpp"
#include "scenario/sweep_spec.hpp"
#include "sweep/merge.hpp"
#include "sweep/sweep.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) { return test::fresh_dir("sweep", name); }

std::string read(const fs::path& file) { return test::read_text(file); }

// a sweep over the short CI scenario, written next to the test's files
fs::path write_sweep(const fs::path& dir, const std::string& body, int trials = 3) {
  const fs::path file = dir / "sweep.yaml";
  std::ofstream(file) << "name: probe\nbase: " << PPFC_SOURCE_DIR << "/scenarios/short.yaml\n"
                      << "seed: 11\ntrials: " << trials << "\n"
                      << body;
  return file;
}

const char* kParameters =
    "set:\n  path.area_mm2: 30\nparameters:\n"
    "  calibration.translation_mm: {distribution: ball, min: 1.0, max: 3.0}\n"
    "  calibration.rotation_deg: {distribution: ball, max: 2.0}\n"
    "  rangefinder.noise_std_mm: {distribution: uniform, min: 0.0, max: 0.01}\n"
    "  seed: {distribution: integer, min: 1, max: 5}\n";

// trials.csv without the columns that depend on the clock
std::string without_timing(const fs::path& file) {
  std::istringstream in(read(file));
  std::string line, out;
  std::vector<bool> keep;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (header) {
      for (const std::string& c : cells) keep.push_back(!depends_on_machine(c));
      header = false;
    }
    for (std::size_t i = 0; i < cells.size() && i < keep.size(); ++i) {
      if (keep[i]) out += cells[i] + ",";
    }
    out += "\n";
  }
  return out;
}

TEST(SweepSpec, DrawsDependOnTheSeedAndTrialAlone) {
  const fs::path dir = temp_dir("draws");
  const SweepSpec spec = load_sweep(write_sweep(dir, kParameters, 500).string());
  ASSERT_EQ(spec.parameters.size(), 4u);
  EXPECT_EQ(parameter_columns(spec).size(), 8u);  // two 3-vectors and two scalars
  double longest = 0, shortest = 1e9;
  for (int t = 0; t < 500; ++t) {
    const TrialDraw a = draw_trial(spec, t), b = draw_trial(spec, t);
    ASSERT_EQ(a.assignments, b.assignments);
    ASSERT_EQ(a.cells.size(), 8u);
    const double length =
        std::hypot(std::stod(a.cells[0]), std::stod(a.cells[1]), std::stod(a.cells[2]));
    longest = std::max(longest, length);
    shortest = std::min(shortest, length);
    const double rotation =
        std::hypot(std::stod(a.cells[3]), std::stod(a.cells[4]), std::stod(a.cells[5]));
    ASSERT_LE(rotation, 2.0 + 1e-12);
    const double noise = std::stod(a.cells[6]);
    ASSERT_TRUE(noise >= 0 && noise <= 0.01);
    const int seed = std::stoi(a.cells[7]);
    ASSERT_TRUE(seed >= 1 && seed <= 5) << seed;
  }
  // the lengths fill [1, 3]
  EXPECT_GE(shortest, 1.0 - 1e-12);
  EXPECT_LE(longest, 3.0 + 1e-12);
  EXPECT_GT(longest, 2.9);
  EXPECT_LT(shortest, 1.1);
  EXPECT_NE(draw_trial(spec, 0).assignments, draw_trial(spec, 1).assignments);
  // the trial's scenario carries the draw
  const TrialDraw d = draw_trial(spec, 7);
  const Scenario s = trial_scenario(spec, d);
  EXPECT_DOUBLE_EQ(s.calibration.translation_mm[0], std::stod(d.cells[0]));
  EXPECT_EQ(s.seed, std::stoull(d.cells[7]));
  EXPECT_DOUBLE_EQ(s.path.area_mm2, 30.0);
}

// a sweep may draw text keys too: the controller itself
TEST(SweepSpec, DrawsTheControllerKind) {
  const fs::path dir = temp_dir("kind");
  const SweepSpec spec = load_sweep(
      write_sweep(
          dir, "parameters:\n  controller.kind: {distribution: choice, values: [ppfc, clik]}\n", 40)
          .string());
  int clik = 0;
  for (int t = 0; t < 40; ++t) {
    const TrialDraw d = draw_trial(spec, t);
    ASSERT_EQ(d.cells.size(), 1u);
    const Scenario s = trial_scenario(spec, d);
    EXPECT_EQ(s.controller.kind == ControllerKind::clik, d.cells[0] == "clik") << d.cells[0];
    clik += d.cells[0] == "clik";
  }
  // both are drawn (40 fair draws give fewer than 5 of either once in 10^6)
  EXPECT_GE(clik, 5);
  EXPECT_LE(clik, 35);
  // a kind the key does not take is refused at its line
  try {
    load_sweep(
        write_sweep(dir,
                    "parameters:\n  controller.kind: {distribution: choice, values: [ppfc, mpc]}\n")
            .string());
    ADD_FAILURE() << "mpc was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.yaml:6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mpc"), std::string::npos) << e.what();
  }
}

// overlays (ppfc-sim compare's controllers) lie under set: and the draws
TEST(SweepSpec, OverlaysLieOverTheBaseBeforeSet) {
  const fs::path dir = temp_dir("overlays");
  std::ofstream(dir / "plus.yaml") << "controller:\n  k_d: 1.0e+07\n  k_a: 5000\n";
  const SweepSpec spec =
      load_sweep(write_sweep(dir,
                             "overlays: [plus.yaml]\nset:\n  controller.k_a: 7000\nparameters:\n"
                             "  seed: {distribution: integer, min: 1, max: 5}\n")
                     .string());
  ASSERT_EQ(spec.overlays.size(), 1u);
  const Scenario s = trial_scenario(spec, draw_trial(spec, 0));
  EXPECT_EQ(s.controller.k_d, 1.0e7);  // the overlay's
  EXPECT_EQ(s.controller.k_a, 7000);   // set: over the overlay
  // a missing overlay is refused at its line
  try {
    load_sweep(write_sweep(dir, "overlays: [missing.yaml]\n").string());
    ADD_FAILURE() << "a missing overlay was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.yaml:5:12: key 'overlays'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos) << e.what();
  }
}

TEST(SweepSpec, MalformedFilesNameLineAndKey) {
  const fs::path dir = temp_dir("errors");
  const auto error_of = [&](const std::string& body) -> std::string {
    try {
      load_sweep(write_sweep(dir, body).string());
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string file = (dir / "sweep.yaml").string();
  EXPECT_EQ(error_of("parameter: {}\n"),
            file + ":5:1: key 'parameter': unknown key, did you mean 'parameters'?");
  EXPECT_EQ(error_of("parameters:\n  seed: {distribution: poisson}\n"),
            file +
                ":6:24: key 'parameters.seed.distribution': expected one of uniform, normal, "
                "integer, choice, ball, found 'poisson'");
  EXPECT_EQ(error_of("parameters:\n  path.speed_mm_s: {distribution: uniform, min: 5}\n"),
            file + ":6:20: key 'parameters.path.speed_mm_s': a uniform distribution needs 'max'");
  // a draw the key does not take is refused at load, at the parameter's line
  const std::string bad = error_of(
      "parameters:\n  rangefinder.noise_std_mm: {distribution: uniform, min: -2, max: -1}\n");
  EXPECT_NE(bad.find(file + ":6:29 (trial 0): key 'rangefinder.noise_std_mm': expected a number "
                            ">= 0"),
            std::string::npos)
      << bad;
  EXPECT_NE(error_of("parameters:\n  path.colour: {distribution: choice, values: [red]}\n")
                .find("key 'path.colour': unknown key"),
            std::string::npos);
}

TEST(Sweep, ShardsMergeIntoTheSingleRunAndResumeAfterACrash) {
  const fs::path dir = temp_dir("shards");
  const fs::path file = write_sweep(dir, kParameters, 4);
  const SweepSpec spec = load_sweep(file.string());

  SweepOptions o;
  o.quiet = true;
  o.jobs = 2;
  o.out_dir = (dir / "single").string();
  const SweepOutcome single = run_sweep(spec, o);
  EXPECT_EQ(single.runs, 4);
  EXPECT_EQ(single.failures, 0);

  // two shards, one job each, then merged
  for (int i = 0; i < 2; ++i) {
    SweepOptions s = o;
    s.jobs = 1;
    s.shard_index = i;
    s.shard_count = 2;
    s.out_dir = (dir / ("shard" + std::to_string(i))).string();
    EXPECT_EQ(run_sweep(spec, s).runs, 2);
  }
  const MergeOutcome merged = merge_sweeps({(dir / "shard1").string(), (dir / "shard0").string()},
                                           (dir / "merged").string());
  EXPECT_EQ(merged.missing, "");
  EXPECT_EQ(merged.trials, 4);
  EXPECT_EQ(merged.shards, (std::vector<int>{0, 1}));
  // the merged folder says it is whole: its study, both shards, nothing missing
  const auto summary = nlohmann::json::parse(read(dir / "merged" / "summary.json"));
  EXPECT_EQ(summary.at("missing").dump(), R"({"shards":[],"trials":[]})");
  const auto record = nlohmann::json::parse(read(dir / "merged" / "sweep.json"));
  EXPECT_EQ(record.at("shards").dump(), "[0,1]");
  EXPECT_EQ(record.at("spec_hash"), spec.spec_hash);
  EXPECT_EQ(record.at("seed"), 11);
  EXPECT_EQ(without_timing(dir / "merged" / "trials.csv"),
            without_timing(dir / "single" / "trials.csv"));
  EXPECT_EQ(without_timing(dir / "single" / "trials.csv").find(",error: "), std::string::npos);
  const std::string rows = without_timing(dir / "single" / "trials.csv");
  int completed = 0;
  for (std::size_t at = rows.find(",completed,"); at != std::string::npos;
       at = rows.find(",completed,", at + 1)) {
    ++completed;
  }
  EXPECT_EQ(completed, 4);

  // a crash: the last row half written; --resume finishes the same file
  const fs::path crashed = dir / "crashed";
  fs::create_directories(crashed);
  {
    const std::string all = read(dir / "single" / "trials.csv");
    std::size_t cut = 0;
    for (int lines = 0; lines < 3; ++lines) cut = all.find('\n', cut) + 1;  // header + 2 rows
    std::ofstream(crashed / "trials.csv") << all.substr(0, cut) << all.substr(cut, 40);
  }
  SweepOptions r = o;
  r.out_dir = crashed.string();
  EXPECT_THROW(run_sweep(spec, r), Error);  // not without --resume
  r.resume = true;
  const SweepOutcome resumed = run_sweep(spec, r);
  EXPECT_EQ(resumed.skipped, 2);
  EXPECT_EQ(resumed.runs, 2);
  EXPECT_EQ(without_timing(crashed / "trials.csv"), without_timing(dir / "single" / "trials.csv"));
  EXPECT_TRUE(fs::exists(crashed / "summary.json"));
}

TEST(Sweep, ResumeRefusesAFolderWhoseOverlayWasEdited) {
  const fs::path dir = temp_dir("edited");
  std::ofstream(dir / "plus.yaml") << "controller:\n  k_d: 1.0e+07\n";
  const fs::path file = write_sweep(dir, "overlays: [plus.yaml]\nset:\n  path.area_mm2: 30\n", 1);
  SweepOptions o;
  o.quiet = true;
  o.out_dir = (dir / "out").string();
  EXPECT_EQ(run_sweep(load_sweep(file.string()), o).runs, 1);
  o.resume = true;
  EXPECT_EQ(run_sweep(load_sweep(file.string()), o).skipped, 1);  // the same sweep
  std::ofstream(dir / "plus.yaml") << "controller:\n  k_d: 2.0e+07\n";
  try {
    run_sweep(load_sweep(file.string()), o);
    ADD_FAILURE() << "resumed a sweep whose overlay changed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("holds another sweep"), std::string::npos) << e.what();
  }
}

TEST(Sweep, ASecondWriterIsRefused) {
  const fs::path dir = temp_dir("lock");
  const SweepSpec spec = load_sweep(write_sweep(dir, kParameters, 1).string());
  const fs::path out = dir / "out";
  fs::create_directories(out);
  // another process's lock, as ppfc-sim takes it
  const int fd = ::open((out / ".ppfc.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  SweepOptions o;
  o.quiet = true;
  o.out_dir = out.string();
  // flock locks belong to the open file description: a second open conflicts
  try {
    run_sweep(spec, o);
    ADD_FAILURE() << "a second writer was let in";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is in use by another ppfc-sim"), std::string::npos)
        << e.what();
  }
  ::close(fd);
  EXPECT_FALSE(fs::exists(out / "trials.csv"));
}

TEST(Sweep, ShardTextIsChecked) {
  EXPECT_EQ(parse_shard("1/4"), std::make_pair(1, 4));
  EXPECT_THROW(parse_shard("4/4"), Error);
  EXPECT_THROW(parse_shard("1-4"), Error);
  EXPECT_THROW(parse_shard("a/b"), Error);
}

}  // namespace
}  // namespace ppfc::app
