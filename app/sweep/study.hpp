#pragma once

// sweep.json: the study whose trials a sweep folder holds. A study is one
// sweep file's bytes (spec_hash) with the scenario its trial 0 makes of the
// base and overlays (first_trial_hash: an edited base or overlay counts), run
// with one seed and trial count and split into shard_count shards; shard i
// holds the trials t with t % shard_count == i. A sweep writes its folder's
// record (the study and its shard), merge the merged folder's (the study and
// the shards it holds). --resume continues only the same record; merge joins
// only folders of one study.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/sweep_spec.hpp"

namespace ppfc::app {

inline constexpr const char* kStudyFile = "sweep.json";

struct Study {
  std::string file, name;  // the sweep file as run: named in messages, not compared
  std::string spec_hash, first_trial_hash;
  std::uint64_t seed = 0;
  int trials = 0, shard_count = 1;
};

// what a folder's sweep.json says
struct StudyRecord {
  Study study;
  std::vector<int> shards;  // whose trials the folder holds: a sweep's own, or a merge's
  bool merged = false;
  std::vector<MetricLimit> limits;  // the sweep's, which its merged folders keep
  nlohmann::json json;              // the record as read
};

// sweep.json of the folder that runs shard index/count of spec
nlohmann::json shard_record(const SweepSpec& spec, int index, int count);

// the limits a record holds (a sweep's, which its merged folders keep); none
// when it has no "limits". Throws ppfc::Error naming file and the key: an
// entry that is not {metric, min and/or max}, or a metric this ppfc-sim does
// not know.
std::vector<MetricLimit> recorded_limits(const nlohmann::json& record,
                                         const std::filesystem::path& file);

// whether a folder whose sweep.json says before may be resumed as now; a
// record written before sweep.json held the study (no spec_hash) is compared
// on the fields it has
bool continues(const nlohmann::json& before, const nlohmann::json& now);

// dir's record; throws ppfc::Error naming the folder when it is not a sweep
// folder (no trials.csv or sweep.json), naming the file and key when a field
// is missing or malformed, and with the command that updates a record written
// before sweep.json held the study
StudyRecord read_record(const std::filesystem::path& dir);

// the record of a folder merged from dirs, all of from's study: the shards it
// holds and the trials of the study it lacks
nlohmann::json merged_record(const StudyRecord& from, const std::vector<int>& shards,
                             const std::vector<int>& missing_shards,
                             const std::vector<int>& missing_trials,
                             const std::vector<std::string>& dirs);

// what tells a and b apart ("the seed (11 and 99)", ...; "" for one study)
std::string differences(const Study& a, const Study& b);
bool same_study(const Study& a, const Study& b);

// "calibration (seed 11, 12 trials in 2 shards, spec hash 0123456789abcdef,
// sweep file /x/calibration.yaml)"
std::string describe(const Study& s);

// "1/2"
std::string shard_name(const Study& s, int shard);

// the trials of one shard, in order
std::vector<int> shard_trials(const Study& s, int shard);

}  // namespace ppfc::app
