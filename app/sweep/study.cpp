#include "sweep/study.hpp"

#include <algorithm>
#include <climits>
#include <fstream>

#include "metrics/metric_facts.hpp"
#include "ppfc/error.hpp"
#include "scenario/scenario_loader.hpp"
#include "sweep/trials_file.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// the fields sweep.json gained when it began to record the study
const char* const kStudyKeys[] = {"name", "spec_hash", "shard_index", "shard_count"};

// a value as a message shows it: its JSON, cut short
std::string found(const json& value) {
  const std::string text = value.dump();
  return text.size() <= 80 ? text : text.substr(0, 77) + "...";
}

// a field of a record, of the kind is() accepts
template <typename Is>
const json& field(const json& record, const char* key, Is is, const std::string& expected,
                  const fs::path& file) {
  const auto it = record.find(key);
  if (it == record.end() || !is(*it)) {
    throw Error(file.string() + ": key '" + key + "': expected " + expected + ", found " +
                (it == record.end() ? std::string("no such key") : found(*it)));
  }
  return *it;
}

std::string text_field(const json& record, const char* key, const fs::path& file) {
  return field(
             record, key, [](const json& v) { return v.is_string(); }, "a string", file)
      .get<std::string>();
}

int integer_field(const json& record, const char* key, int lo, int hi, const fs::path& file) {
  const auto in_range = [&](const json& v) {
    return v.is_number_integer() && v.get<long long>() >= lo && v.get<long long>() <= hi;
  };
  const std::string expected = "an integer from " + std::to_string(lo) +
                               (hi == INT_MAX ? " up" : " to " + std::to_string(hi));
  return field(record, key, in_range, expected, file).get<int>();
}

Study study_from(const json& record, const fs::path& file) {
  Study s;
  s.file = text_field(record, "sweep", file);
  s.name = text_field(record, "name", file);
  s.spec_hash = text_field(record, "spec_hash", file);
  s.first_trial_hash = text_field(record, "first_trial_hash", file);
  s.seed = field(
               record, "seed", [](const json& v) { return v.is_number_unsigned(); },
               "an unsigned integer", file)
               .get<std::uint64_t>();
  s.trials = integer_field(record, "trials", 1, INT_MAX, file);
  s.shard_count = integer_field(record, "shard_count", 1, INT_MAX, file);
  return s;
}

// the shards a merged folder's record says it holds: indices of its study, increasing
std::vector<int> merged_shards(const json& record, int count, const fs::path& file) {
  const std::string expected =
      "a list of increasing shard indices below " + std::to_string(count) + " (shard_count)";
  const auto increasing = [&](const json& v) {
    if (!v.is_array()) return false;
    long long last = -1;
    for (const json& i : v) {
      if (!i.is_number_integer() || i.get<long long>() <= last || i.get<long long>() >= count)
        return false;
      last = i.get<long long>();
    }
    return true;
  };
  return field(record, "shards", increasing, expected, file).get<std::vector<int>>();
}

// a record written before sweep.json held the study: the command that updates it
std::string old_record_hint(const json& record, const fs::path& dir) {
  std::string command = "ppfc-sim sweep";
  const auto add = [&](const char* option, const char* key) {
    const auto it = record.find(key);
    if (it == record.end() || !(it->is_string() || it->is_number_integer())) return;
    command += option + (it->is_string() ? it->get<std::string>() : it->dump());
  };
  add(" ", "sweep");
  command += " --out " + dir.string();
  add(" --shard ", "shard");
  add(" --seed ", "seed");
  add(" --trials ", "trials");
  return (dir / kStudyFile).string() +
         " was written before sweep folders recorded their study (it has no spec_hash); `" +
         command + " --resume` adds it (and runs only the trials the folder lacks)";
}

}  // namespace

json shard_record(const SweepSpec& spec, int index, int count) {
  json record = {{"sweep", spec.file},
                 {"name", spec.name},
                 {"spec_hash", spec.spec_hash},
                 {"base", spec.base},
                 {"seed", spec.seed},
                 {"trials", spec.trials},
                 {"shard", std::to_string(index) + "/" + std::to_string(count)},
                 {"shard_index", index},
                 {"shard_count", count},
                 // what the files say now: an edited base, overlay or set: is another sweep
                 {"overlays", spec.overlays},
                 {"set", spec.set},
                 {"first_trial_hash", scenario_hash(trial_scenario(spec, draw_trial(spec, 0)))}};
  // --overlay and --set make another study too (recorded only when given)
  if (!spec.command_line_overlays.empty() || !spec.command_line_sets.empty()) {
    record["command_line"] = {{"overlays", spec.command_line_overlays},
                              {"set", spec.command_line_sets}};
  }
  // a sweep without limits keeps the record it had before sweeps had them
  if (spec.limits.empty()) return record;
  json& limits = record["limits"] = json::array();
  for (const MetricLimit& l : spec.limits) {
    json j = {{"metric", metric(l.metric).name}};
    if (l.has_min) j["min"] = l.min;
    if (l.has_max) j["max"] = l.max;
    limits.push_back(j);
  }
  return record;
}

std::vector<MetricLimit> recorded_limits(const json& record, const fs::path& file) {
  std::vector<MetricLimit> out;
  if (!record.contains("limits")) return out;
  const auto is_limit = [](const json& j) {
    return j.is_object() && j.contains("metric") && j["metric"].is_string() &&
           (j.contains("min") || j.contains("max")) &&
           (!j.contains("min") || j["min"].is_number()) &&
           (!j.contains("max") || j["max"].is_number());
  };
  const auto all_limits = [&](const json& v) {
    return v.is_array() && std::all_of(v.begin(), v.end(), is_limit);
  };
  const json& limits =
      field(record, "limits", all_limits, "a list of {metric, min and/or max}", file);
  for (const json& j : limits) {
    const std::string name = j["metric"].get<std::string>();
    const MetricFacts* facts = find_metric(name);
    if (!facts) {
      throw Error(file.string() +
                  ": key 'limits': expected a metric of `ppfc-sim metrics`, found '" + name + "'");
    }
    MetricLimit l;
    l.metric = facts->id;
    if ((l.has_min = j.contains("min"))) l.min = j["min"].get<double>();
    if ((l.has_max = j.contains("max"))) l.max = j["max"].get<double>();
    out.push_back(l);
  }
  return out;
}

bool continues(const json& before, const json& now) {
  if (before.contains("spec_hash")) return before == now;
  json old = now;
  for (const char* key : kStudyKeys) old.erase(key);
  return before == old;
}

StudyRecord read_record(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw Error(dir.string() + " is not a sweep folder: no such folder");
  for (const char* name : {kTrialsFile, kStudyFile}) {
    if (!fs::is_regular_file(dir / name)) {
      throw Error(dir.string() + " is not a sweep folder: it has no " + name);
    }
  }
  const fs::path file = dir / kStudyFile;
  std::ifstream in(file);
  StudyRecord r;
  r.json = json::parse(in, nullptr, false);
  if (!r.json.is_object()) {
    throw Error(file.string() + ": expected a sweep folder's record (a JSON object), found " +
                (r.json.is_discarded() ? std::string("text that is not JSON") : found(r.json)));
  }
  if (!r.json.contains("spec_hash")) throw Error(old_record_hint(r.json, dir));
  r.study = study_from(r.json, file);
  r.merged =
      r.json.contains("merged") &&
      field(
          r.json, "merged", [](const json& v) { return v.is_boolean(); }, "true or false", file)
          .get<bool>();
  r.limits = recorded_limits(r.json, file);
  if (r.merged) {
    r.shards = merged_shards(r.json, r.study.shard_count, file);
  } else {
    r.shards = {integer_field(r.json, "shard_index", 0, r.study.shard_count - 1, file)};
  }
  return r;
}

json merged_record(const StudyRecord& from, const std::vector<int>& shards,
                   const std::vector<int>& missing_shards, const std::vector<int>& missing_trials,
                   const std::vector<std::string>& dirs) {
  json r = from.json;
  r.erase("shard");
  r.erase("shard_index");
  r["merged"] = true;
  r["shards"] = shards;
  r["missing_shards"] = missing_shards;
  r["missing_trials"] = missing_trials;
  r["merged_from"] = dirs;
  return r;
}

std::string differences(const Study& a, const Study& b) {
  std::string out;
  const auto differ = [&](bool same, const std::string& what, const std::string& x,
                          const std::string& y) {
    if (!same) out += (out.empty() ? "" : "; ") + what + " (" + x + " and " + y + ")";
  };
  differ(a.spec_hash == b.spec_hash, "the sweep file's bytes", "spec hash " + a.spec_hash,
         b.spec_hash);
  differ(a.seed == b.seed, "the seed", std::to_string(a.seed), std::to_string(b.seed));
  differ(a.trials == b.trials, "the trial count", std::to_string(a.trials),
         std::to_string(b.trials));
  differ(a.shard_count == b.shard_count, "the shard count", std::to_string(a.shard_count),
         std::to_string(b.shard_count));
  // trial 0 follows from the file and the seed too: said when nothing else explains it
  differ(a.first_trial_hash == b.first_trial_hash || a.spec_hash != b.spec_hash || a.seed != b.seed,
         "trial 0's scenario, from an edited base or overlay",
         "first_trial_hash " + a.first_trial_hash, b.first_trial_hash);
  return out;
}

bool same_study(const Study& a, const Study& b) { return differences(a, b).empty(); }

std::string describe(const Study& s) {
  return s.name + " (seed " + std::to_string(s.seed) + ", " + std::to_string(s.trials) +
         " trials in " + std::to_string(s.shard_count) + " shards, spec hash " + s.spec_hash +
         ", sweep file " + s.file + ")";
}

std::string shard_name(const Study& s, int shard) {
  return std::to_string(shard) + "/" + std::to_string(s.shard_count);
}

std::vector<int> shard_trials(const Study& s, int shard) {
  std::vector<int> out;
  for (int t = shard; t < s.trials; t += s.shard_count) out.push_back(t);
  return out;
}

}  // namespace ppfc::app
