// A sweep file chooses how its trials' scenarios are seeded (trial_seeds):
// per_trial, the default, gives each trial a seed of its own drawn from the
// sweep seed and the trial (a Monte-Carlo reading); common keeps the base
// scenario's seed for every trial (common random numbers). Every shipped
// sweep file says which it uses.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "common/random.hpp"
#include "scenario/scenario_loader.hpp"
#include "scenario/sweep_spec.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

// a sweep over the short CI scenario (seed 1) with this body after its head
fs::path write_sweep(const fs::path& dir, const std::string& body) {
  const fs::path file = dir / "seeds.yaml";
  std::ofstream(file) << "name: seeds\nbase: " << PPFC_SOURCE_DIR << "/scenarios/short.yaml\n"
                      << "seed: 11\ntrials: 20\n"
                      << body;
  return file;
}

const char* kCalibration =
    "parameters:\n  calibration.translation_mm: {distribution: ball, max: 1.0}\n";

// every trial's scenario seed
std::vector<std::uint64_t> trial_seeds(const SweepSpec& spec) {
  std::vector<std::uint64_t> out;
  for (int t = 0; t < spec.trials; ++t)
    out.push_back(trial_scenario(spec, draw_trial(spec, t)).seed);
  return out;
}

TEST(SweepSeeds, ASeedPerTrialIsTheDefault) {
  const fs::path dir = test::fresh_dir("sweep_seeds", "default");
  const SweepSpec spec = load_sweep(write_sweep(dir, kCalibration).string());
  EXPECT_EQ(spec.trial_seeds, TrialSeeds::per_trial);
  const std::vector<std::uint64_t> seeds = trial_seeds(spec);
  // twenty trials, twenty seeds, none the base's, each the one documented
  EXPECT_EQ(std::set<std::uint64_t>(seeds.begin(), seeds.end()).size(), seeds.size());
  for (int t = 0; t < spec.trials; ++t) {
    EXPECT_NE(seeds[t], 1u) << "trial " << t;
    EXPECT_EQ(seeds[t], derive_seed(derive_seed(11, t), 0)) << "trial " << t;
  }
  // a shard or a job alone draws the same seed for the same trial
  EXPECT_EQ(trial_scenario(spec, draw_trial(spec, 7)).seed, seeds[7]);
  fs::remove_all(dir);
}

TEST(SweepSeeds, CommonRandomNumbersKeepTheBaseSeed) {
  const fs::path dir = test::fresh_dir("sweep_seeds", "common");
  const SweepSpec spec =
      load_sweep(write_sweep(dir, std::string("trial_seeds: common\n") + kCalibration).string());
  EXPECT_EQ(spec.trial_seeds, TrialSeeds::common);
  for (const std::uint64_t seed : trial_seeds(spec)) EXPECT_EQ(seed, 1u);
  fs::remove_all(dir);
}

TEST(SweepSeeds, ADrawnSeedIsTheTrialsOwnAndContradictionsAreRefused) {
  const fs::path dir = test::fresh_dir("sweep_seeds", "drawn");
  // per_trial with a drawn seed: the draw is the trial's seed
  const std::string drawn =
      std::string(kCalibration) + "  seed: {distribution: integer, min: 100, max: 199}\n";
  const SweepSpec spec = load_sweep(write_sweep(dir, "trial_seeds: per_trial\n" + drawn).string());
  for (const std::uint64_t seed : trial_seeds(spec)) {
    EXPECT_GE(seed, 100u);
    EXPECT_LE(seed, 199u);
  }
  // common random numbers with a seed drawn per trial, a seed per trial with
  // one seed set for all, and an unknown choice: refused with the line and key
  const fs::path file = write_sweep(dir, "trial_seeds: common\n" + drawn);
  EXPECT_EQ(test::error_of([&] { load_sweep(file.string()); }),
            file.string() +
                ":5:1: key 'trial_seeds': common keeps the base scenario's seed for every "
                "trial, but 'seed' is drawn per trial (parameters); say trial_seeds: per_trial");
  const fs::path set = write_sweep(dir, "trial_seeds: per_trial\nset:\n  seed: 5\n");
  EXPECT_EQ(test::error_of([&] { load_sweep(set.string()); }),
            set.string() +
                ":5:1: key 'trial_seeds': per_trial gives each trial a seed of its own, but "
                "set: gives every trial seed 5; say trial_seeds: common");
  const fs::path bad = write_sweep(dir, "trial_seeds: shared\n");
  EXPECT_NE(test::error_of([&] { load_sweep(bad.string()); }).find(":5:14: key 'trial_seeds'"),
            std::string::npos)
      << test::error_of([&] { load_sweep(bad.string()); });
  fs::remove_all(dir);
}

TEST(SweepSeeds, EveryShippedSweepSaysWhichItUses) {
  for (const auto& entry :
       fs::directory_iterator(fs::path(PPFC_SOURCE_DIR) / "scenarios" / "sweeps")) {
    const std::string text = test::read_text(entry.path());
    EXPECT_NE(text.find("\ntrial_seeds: "), std::string::npos) << entry.path();
  }
}

}  // namespace
}  // namespace ppfc::app
