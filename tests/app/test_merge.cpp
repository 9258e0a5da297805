// ppfc-sim merge refuses to mix: folders of two studies (two seeds, an edited
// sweep file), a shard given twice, a folder that is not a sweep's, and an
// incomplete set unless partial, which records what is missing. A folder
// whose sweep.json predates the study's fields resumes as before.
// (tests/app/test_sweep.cpp: a complete set merges to the unsharded sweep.)

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/folder_lock.hpp"
#include "ppfc/error.hpp"
#include "scenario/sweep_spec.hpp"
#include "sweep/merge.hpp"
#include "sweep/sweep.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// a sweep of `trials` short CI runs, seed 11
fs::path write_sweep(const fs::path& dir, int trials) {
  const fs::path file = dir / "probe.yaml";
  std::ofstream(file) << "name: probe\nbase: " << PPFC_SOURCE_DIR << "/scenarios/short.yaml\n"
                      << "seed: 11\ntrials: " << trials << "\nset:\n  path.area_mm2: 30\n"
                      << "parameters:\n"
                      << "  calibration.translation_mm: {distribution: ball, max: 1.0}\n";
  return fs::absolute(file).lexically_normal();
}

// runs shard index/count of the sweep file into dir
SweepOutcome run_shard(const fs::path& file, const fs::path& dir, int index, int count,
                       std::optional<std::uint64_t> seed = {}, bool resume = false) {
  SweepOptions o;
  o.quiet = true;
  o.jobs = 1;
  o.shard_index = index;
  o.shard_count = count;
  o.out_dir = dir.string();
  o.seed = seed;
  o.resume = resume;
  return run_sweep(load_sweep(file.string()), o);
}

// the message merge_sweeps refuses with ("" if it merges)
std::string merge_error(const std::vector<fs::path>& dirs, const fs::path& out,
                        bool partial = false) {
  std::vector<std::string> names;
  for (const fs::path& d : dirs) names.push_back(d.string());
  return test::error_of([&] { merge_sweeps(names, out.string(), partial); });
}

json read_json(const fs::path& file) { return json::parse(test::read_text(file)); }

// how messages name the study of the sweep file, with a seed and a trial count
std::string study_text(const fs::path& file, int seed, int trials) {
  return "probe (seed " + std::to_string(seed) + ", " + std::to_string(trials) +
         " trials in 2 shards, spec hash " + load_sweep(file.string()).spec_hash + ", sweep file " +
         file.string() + ")";
}

TEST(Merge, RefusesShardsOfTwoStudies) {
  const fs::path dir = test::fresh_dir("merge", "studies");
  const fs::path file = write_sweep(dir, 2);
  ASSERT_EQ(run_shard(file, dir / "s0", 0, 2).runs, 1);
  ASSERT_EQ(run_shard(file, dir / "s1", 1, 2, 99).runs, 1);  // the same file, --seed 99
  EXPECT_EQ(merge_error({dir / "s0", dir / "s1"}, dir / "merged"),
            "merge: the folders hold 2 studies: " + study_text(file, 11, 2) + " in " +
                (dir / "s0").string() + "; " + study_text(file, 99, 2) + " in " +
                (dir / "s1").string() +
                ", which differs from the first in the seed (11 and 99); merge the shards of one "
                "study");
  EXPECT_FALSE(fs::exists(dir / "merged"));

  // the same seed from an edited sweep file (a comment) is another study too
  const std::string before = load_sweep(file.string()).spec_hash;
  std::ofstream(file, std::ios::app) << "# edited\n";
  ASSERT_EQ(run_shard(file, dir / "s1_edited", 1, 2).runs, 1);
  const std::string after = load_sweep(file.string()).spec_hash;
  ASSERT_NE(before, after);
  const std::string e = merge_error({dir / "s0", dir / "s1_edited"}, dir / "merged");
  EXPECT_NE(e.find("in " + (dir / "s1_edited").string() +
                   ", which differs from the first in the sweep file's bytes (spec hash " + before +
                   " and " + after + "); merge"),
            std::string::npos)
      << e;

  // the same file and seed over an edited base: trial 0's scenario tells them apart
  const fs::path edited_base = dir / "s1_base";
  fs::create_directories(edited_base);
  std::ofstream(edited_base / "trials.csv") << "trial,seed\n";
  json record = shard_record(load_sweep(file.string()), 1, 2);
  const std::string first_trial = record.at("first_trial_hash");
  record["first_trial_hash"] = "0123456789abcdef";
  std::ofstream(edited_base / "sweep.json") << record;
  const std::string e2 = merge_error({dir / "s1_edited", edited_base}, dir / "merged");
  EXPECT_NE(e2.find(", which differs from the first in trial 0's scenario, from an edited base or "
                    "overlay (first_trial_hash " +
                    first_trial + " and 0123456789abcdef); merge"),
            std::string::npos)
      << e2;
}

TEST(Merge, RefusesAShardGivenTwice) {
  const fs::path dir = test::fresh_dir("merge", "twice");
  const fs::path file = write_sweep(dir, 2);
  ASSERT_EQ(run_shard(file, dir / "s0", 0, 2).runs, 1);
  fs::copy(dir / "s0", dir / "s0_copy", fs::copy_options::recursive);
  const std::string twice =
      "merge: shard 0/2 of " + study_text(file, 11, 2) + " is given twice: in ";
  EXPECT_EQ(merge_error({dir / "s0", dir / "s0_copy"}, dir / "merged"),
            twice + (dir / "s0").string() + " and in " + (dir / "s0_copy").string());
  EXPECT_EQ(merge_error({dir / "s0", dir / "s0"}, dir / "merged"),
            twice + (dir / "s0").string() + " and in " + (dir / "s0").string());
  EXPECT_FALSE(fs::exists(dir / "merged"));
}

TEST(Merge, RefusesAFolderThatIsNotASweeps) {
  const fs::path dir = test::fresh_dir("merge", "not_a_sweep");
  const fs::path file = write_sweep(dir, 2);
  fs::create_directories(dir / "empty");
  EXPECT_EQ(merge_error({dir / "empty"}, dir / "merged"),
            "merge: " + (dir / "empty").string() + " is not a sweep folder: it has no trials.csv");
  EXPECT_EQ(merge_error({dir / "absent"}, dir / "merged"),
            "merge: " + (dir / "absent").string() + " is not a sweep folder: no such folder");
  // shard 0's folder as a sweep starts it (no trial run), beside one without sweep.json
  for (const char* name : {"s0", "bare"}) {
    fs::create_directories(dir / name);
    std::ofstream(dir / name / "trials.csv") << "trial,seed\n";
  }
  std::ofstream(dir / "s0" / "sweep.json") << shard_record(load_sweep(file.string()), 0, 2);
  EXPECT_EQ(merge_error({dir / "s0", dir / "bare"}, dir / "merged"),
            "merge: " + (dir / "bare").string() + " is not a sweep folder: it has no sweep.json");
  // a record with a malformed field names the file and the key
  json record = shard_record(load_sweep(file.string()), 1, 2);
  record["seed"] = "eleven";
  std::ofstream(dir / "bare" / "sweep.json") << record;
  EXPECT_EQ(merge_error({dir / "s0", dir / "bare"}, dir / "merged"),
            "merge: " + (dir / "bare" / "sweep.json").string() +
                ": key 'seed': expected an unsigned integer, found \"eleven\"");
  EXPECT_FALSE(fs::exists(dir / "merged"));
}

TEST(Merge, RefusesAnIncompleteSetAndPartialRecordsWhatIsMissing) {
  const fs::path dir = test::fresh_dir("merge", "partial");
  const fs::path file = write_sweep(dir, 4);
  const fs::path s0 = dir / "s0", out = dir / "merged";
  ASSERT_EQ(run_shard(file, s0, 0, 2).runs, 2);  // trials 0 and 2
  const std::string study = study_text(file, 11, 4);
  const std::string partial = "; --partial merges what is there and records what is missing";
  EXPECT_EQ(merge_error({s0}, out), "merge: missing shard 1/2 of " + study + partial);

  // a shard that did not finish: trial 2's row is gone
  const std::string rows = test::read_text(s0 / "trials.csv");
  const std::size_t second_row = rows.find('\n', rows.find('\n') + 1) + 1;
  std::ofstream(s0 / "trials.csv", std::ios::trunc) << rows.substr(0, second_row);
  const std::string missing = "missing shard 1/2 of " + study + "; shard 0/2 in " + s0.string() +
                              " lacks 1 of its 2 trials (2): it did not finish, sweep --resume "
                              "continues it";
  EXPECT_EQ(merge_error({s0}, out), "merge: " + missing + partial);
  EXPECT_FALSE(fs::exists(out));

  // --partial merges trial 0 and says what is missing
  const MergeOutcome m = merge_sweeps({s0.string()}, out.string(), true);
  EXPECT_EQ(m.missing, missing);
  EXPECT_EQ(m.trials, 1);
  EXPECT_EQ(m.shards, std::vector<int>{0});
  EXPECT_EQ(m.missing_shards, std::vector<int>{1});
  EXPECT_EQ(m.missing_trials, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(test::read_text(out / "trials.csv"), rows.substr(0, second_row));
  const json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary.at("trials"), 1);
  EXPECT_EQ(summary.at("missing").dump(), R"({"shards":[1],"trials":[1,2,3]})");
  const json record = read_json(out / "sweep.json");
  EXPECT_EQ(record.at("merged"), true);
  EXPECT_EQ(record.at("shards").dump(), "[0]");
  EXPECT_EQ(record.at("missing_shards").dump(), "[1]");
  EXPECT_EQ(record.at("spec_hash"), load_sweep(file.string()).spec_hash);
  EXPECT_FALSE(record.contains("shard_index"));

  // the merged folder is merged again as what it is: shard 0, without trial 2
  EXPECT_NE(
      merge_error({out}, dir / "again")
          .find("shard 0/2 in " + out.string() + " lacks 1 of its 2 trials (2), merged without"),
      std::string::npos);
  // --out: a merged folder is written again; a folder to merge, or a sweep's own, is refused
  EXPECT_EQ(merge_error({s0}, out, true), "");
  EXPECT_EQ(merge_error({s0}, s0, true), "merge: --out " + s0.string() + " is " + s0.string() +
                                             ", one of the folders to merge; choose another --out");
  fs::copy(s0, dir / "other", fs::copy_options::recursive);
  EXPECT_NE(merge_error({s0}, dir / "other", true).find("holds a sweep's own results"),
            std::string::npos);
  EXPECT_EQ(test::read_text(dir / "other" / "trials.csv"), rows.substr(0, second_row));
}

// sweep.json before it held the study: --resume compares the fields it has,
// then writes the new ones; merge names the command that does it
TEST(Merge, AnOldRecordResumesAsBeforeAndThenMerges) {
  const fs::path dir = test::fresh_dir("merge", "old_record");
  const fs::path file = write_sweep(dir, 2);
  const fs::path s0 = dir / "s0";
  ASSERT_EQ(run_shard(file, s0, 0, 2).runs, 1);
  json old = read_json(s0 / "sweep.json");
  for (const char* key : {"name", "spec_hash", "shard_index", "shard_count"}) {
    ASSERT_EQ(old.erase(key), 1u) << key;
  }
  std::ofstream(s0 / "sweep.json", std::ios::trunc) << old.dump(2);
  EXPECT_EQ(merge_error({s0}, dir / "merged", true),
            "merge: " + (s0 / "sweep.json").string() +
                " was written before sweep folders recorded their study (it has no spec_hash); "
                "`ppfc-sim sweep " +
                file.string() + " --out " + s0.string() +
                " --shard 0/2 --seed 11 --trials 2 --resume` adds it (and runs only the trials "
                "the folder lacks)");
  // an old record of another seed is still another sweep
  fs::copy(s0, dir / "s0_seed_12", fs::copy_options::recursive);
  json other = old;
  other["seed"] = 12;
  std::ofstream(dir / "s0_seed_12" / "sweep.json", std::ios::trunc) << other.dump(2);
  EXPECT_NE(test::error_of([&] {
              run_shard(file, dir / "s0_seed_12", 0, 2, {}, true);
            }).find("holds another sweep"),
            std::string::npos);

  const SweepOutcome resumed = run_shard(file, s0, 0, 2, {}, true);
  EXPECT_EQ(resumed.runs, 0);
  EXPECT_EQ(resumed.skipped, 1);
  EXPECT_EQ(read_json(s0 / "sweep.json").at("spec_hash"), load_sweep(file.string()).spec_hash);
  EXPECT_EQ(merge_sweeps({s0.string()}, (dir / "merged").string(), true).missing_shards,
            std::vector<int>{1});
}

// a shard whose sweep still runs (its folder's lock held, here by this
// process) is refused as still being written, naming the process to wait for
TEST(Merge, AShardStillBeingWrittenNamesItsProcess) {
  const fs::path dir = test::fresh_dir("merge", "running");
  const fs::path file = write_sweep(dir, 2);
  const fs::path s0 = dir / "s0", s1 = dir / "s1", out = dir / "merged";
  ASSERT_EQ(run_shard(file, s0, 0, 2).runs, 1);
  ASSERT_EQ(run_shard(file, s1, 1, 2).runs, 1);
  // shard 1's sweep is back at work on its folder: its row not written yet
  const std::string rows = test::read_text(s1 / "trials.csv");
  std::ofstream(s1 / "trials.csv", std::ios::trunc) << rows.substr(0, rows.find('\n') + 1);
  {
    const FolderLock running(s1.string());
    EXPECT_EQ(merge_error({s0, s1}, out),
              "merge: shard 1/2 in " + s1.string() + " is still being written by process " +
                  std::to_string(::getpid()) + " (a sweep holds its lock, " +
                  (s1 / ".ppfc.lock").string() + "); wait for it to finish, then merge again");
    // --partial does not take a folder that is being written either
    EXPECT_NE(merge_error({s0, s1}, out, true).find("is still being written by process"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(out));
  }
  // once it stopped: an unfinished shard, as before
  EXPECT_NE(merge_error({s0, s1}, out).find("it did not finish, sweep --resume continues it"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ppfc::app
