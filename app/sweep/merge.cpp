#include "sweep/merge.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "common/atomic_write.hpp"
#include "common/folder_lock.hpp"
#include "metrics/metric_facts.hpp"
#include "ppfc/error.hpp"
#include "study/study_row.hpp"
#include "sweep/sweep_report.hpp"
#include "sweep/trials_file.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Folder {
  std::string dir;
  StudyRecord record;
  TrialsFile trials;
};

using Rows = std::map<int, std::vector<std::string>>;

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

// "8, 10, 12": the first ten, then how many in all
std::string trial_list(const std::vector<int>& trials) {
  std::string out;
  for (std::size_t i = 0; i < trials.size() && i < 10; ++i) {
    out += (i ? ", " : "") + std::to_string(trials[i]);
  }
  if (trials.size() > 10) out += ", ... (" + std::to_string(trials.size()) + " in all)";
  return out;
}

// "shard 1/2", "shards 1/4, 3/4"
std::string shards_text(const Study& s, const std::vector<int>& shards) {
  std::vector<std::string> names;
  for (int shard : shards) names.push_back(shard_name(s, shard));
  return (shards.size() == 1 ? "shard " : "shards ") + joined(names, ", ");
}

// refuses a folder that a sweep is still writing (its lock held), naming
// its shards when its record says them, and the process to wait for
void check_not_written(const std::string& dir, const FolderReadLock& lock) {
  if (!lock.busy()) return;
  std::string what = dir;
  try {
    const StudyRecord record = read_record(dir);
    what = shards_text(record.study, record.shards) + " in " + dir;
  } catch (const Error&) {
    // no record yet: the folder alone names it
  }
  throw Error("merge: " + what + " is still being written by process " + lock.writer() +
              " (a sweep holds its lock, " + lock.file() +
              "); wait for it to finish, then merge again");
}

// a folder as given, read under `lock` (no sweep writes it meanwhile): its
// record and its complete rows
Folder read_folder(const std::string& dir, const FolderReadLock& lock) {
  check_not_written(dir, lock);
  try {
    return {dir, read_record(dir), read_trials(fs::path(dir) / kTrialsFile)};
  } catch (const Error& e) {
    throw Error(std::string("merge: ") + e.what());
  }
}

// refuses folders of more than one study, naming each study and its folders
void check_one_study(const std::vector<Folder>& folders) {
  std::vector<std::pair<const Study*, std::vector<std::string>>> studies;
  for (const Folder& f : folders) {
    const auto it = std::find_if(studies.begin(), studies.end(), [&](const auto& s) {
      return same_study(*s.first, f.record.study);
    });
    if (it == studies.end()) {
      studies.push_back({&f.record.study, {f.dir}});
    } else {
      it->second.push_back(f.dir);
    }
  }
  if (studies.size() == 1) return;
  std::string text = "merge: the folders hold " + std::to_string(studies.size()) + " studies: ";
  for (std::size_t i = 0; i < studies.size(); ++i) {
    text +=
        (i ? "; " : "") + describe(*studies[i].first) + " in " + joined(studies[i].second, ", ");
    if (i)
      text +=
          ", which differs from the first in " + differences(*studies[0].first, *studies[i].first);
  }
  throw Error(text + "; merge the shards of one study");
}

// refuses a shard that two folders hold (or one folder given twice)
void check_no_shard_twice(const std::vector<Folder>& folders) {
  std::map<int, const std::string*> holder;
  for (const Folder& f : folders) {
    for (int shard : f.record.shards) {
      const auto [it, first] = holder.emplace(shard, &f.dir);
      if (!first) {
        const Study& s = f.record.study;
        throw Error("merge: shard " + shard_name(s, shard) + " of " + describe(s) +
                    " is given twice: in " + *it->second + " and in " + f.dir);
      }
    }
  }
}

int trial_number(const std::string& cell, const fs::path& file) {
  int trial = -1;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), trial);
  if (error != std::errc() || end != cell.data() + cell.size() || trial < 0) {
    throw Error("merge: " + file.string() + ": column 'trial': expected a trial number, found '" +
                cell + "'");
  }
  return trial;
}

// every folder's rows by trial; refuses other columns, a row that is not of
// its folder's shards, and a trial whose results differ between folders
Rows collect_rows(const std::vector<Folder>& folders, std::vector<std::string>& header) {
  Rows rows;
  header = folders.front().trials.header;
  for (const Folder& f : folders) {
    const fs::path file = fs::path(f.dir) / kTrialsFile;
    if (f.trials.header != header) {
      throw Error("merge: " + file.string() + " has other columns than " + folders.front().dir +
                  "'s trials.csv");
    }
    const Study& s = f.record.study;
    const std::vector<int>& shards = f.record.shards;
    for (const auto& row : f.trials.rows) {
      const int trial = trial_number(row[0], file);
      if (trial >= s.trials ||
          !std::binary_search(shards.begin(), shards.end(), trial % s.shard_count)) {
        throw Error("merge: " + file.string() + ": trial " + std::to_string(trial) +
                    " is not one of the trials of " + shards_text(s, shards) + " of " + s.name);
      }
      const auto [it, inserted] = rows.emplace(trial, row);
      if (inserted) continue;
      for (std::size_t c = 0; c < header.size(); ++c) {
        if (!depends_on_machine(header[c]) && it->second[c] != row[c]) {
          throw Error("merge: trial " + std::to_string(trial) + " differs in '" + header[c] +
                      "' between shards (" + it->second[c] + " and " + row[c] + ")");
        }
      }
    }
  }
  return rows;
}

// the shards the folders hold and those they do not, the trials they lack, in words
MergeOutcome what_is_missing(const std::vector<Folder>& folders, const Rows& rows) {
  MergeOutcome m;
  m.study = folders.front().record.study;
  const Study& s = m.study;
  for (const Folder& f : folders) {
    m.shards.insert(m.shards.end(), f.record.shards.begin(), f.record.shards.end());
  }
  std::sort(m.shards.begin(), m.shards.end());
  for (int i = 0; i < s.shard_count; ++i) {
    if (!std::binary_search(m.shards.begin(), m.shards.end(), i)) m.missing_shards.push_back(i);
  }
  for (int t = 0; t < s.trials; ++t) {
    if (!rows.count(t)) m.missing_trials.push_back(t);
  }
  m.trials = static_cast<int>(rows.size());
  std::vector<std::string> parts;
  if (!m.missing_shards.empty()) {
    parts.push_back("missing " + shards_text(s, m.missing_shards) + " of " + describe(s));
  }
  for (const Folder& f : folders) {
    std::vector<int> held, lacking;
    for (int shard : f.record.shards) {
      for (int t : shard_trials(s, shard)) (rows.count(t) ? held : lacking).push_back(t);
    }
    if (lacking.empty()) continue;
    std::sort(lacking.begin(), lacking.end());
    parts.push_back((parts.empty() ? describe(s) + ": " : "") + shards_text(s, f.record.shards) +
                    " in " + f.dir + " lacks " + std::to_string(lacking.size()) + " of its " +
                    std::to_string(held.size() + lacking.size()) + " trials (" +
                    trial_list(lacking) + ")" +
                    (f.record.merged ? ", merged without them"
                                     : ": it did not finish, sweep --resume continues it"));
  }
  m.missing = joined(parts, "; ");
  return m;
}

// --out may be a merged folder again, never one of the folders nor a sweep's own
void check_out(const fs::path& out, const std::vector<Folder>& folders) {
  for (const Folder& f : folders) {
    std::error_code ignored;
    if (fs::equivalent(out, f.dir, ignored)) {
      throw Error("merge: --out " + out.string() + " is " + f.dir +
                  ", one of the folders to merge; choose another --out");
    }
  }
  const fs::path file = out / kStudyFile;
  if (!fs::exists(file)) return;
  std::ifstream in(file);
  const json before = json::parse(in, nullptr, false);
  const auto merged = before.find("merged");
  if (!before.is_object() || merged == before.end() || *merged != true) {
    throw Error("merge: --out " + out.string() + " holds a sweep's own results (" + file.string() +
                " is not a merged folder's); choose another --out");
  }
}

void write_merged(const fs::path& dir, const std::vector<std::string>& header, const Rows& rows,
                  const MergeOutcome& m, const json& record,
                  const std::vector<MetricLimit>& limits) {
  TrialsFile merged;
  merged.header = header;
  std::string text = csv_row(header) + "\n";
  for (const auto& [trial, row] : rows) {
    text += csv_row(row) + "\n";
    merged.rows.push_back(row);
  }
  // the rows typed (merge_sweeps checked each cell): what the summary and the report are made of
  const StudyRows trials = study_rows(merged, dir / kTrialsFile);
  write_file_atomically((dir / kTrialsFile).string(), text);
  const SweepAnalysis analysis = analyse_sweep(trials, limits);
  json summary = summarize(trials);
  summary["analysis"] = analysis_json(analysis);
  summary["missing"] = {{"shards", m.missing_shards}, {"trials", m.missing_trials}};
  write_file_atomically((dir / kSummaryFile).string(), summary.dump(2) + "\n");
  write_file_atomically((dir / kStudyFile).string(), record.dump(2) + "\n");
  write_sweep_report(dir, trials, m.study.name, limits, analysis);
}

}  // namespace

MergeOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir,
                          bool partial) {
  if (dirs.empty()) throw Error("merge: no shard folders given");
  std::vector<Folder> folders;
  {
    // each folder read under its read lock, all held until every one is read
    std::vector<std::unique_ptr<FolderReadLock>> reading;
    for (const std::string& d : dirs) {
      reading.push_back(std::make_unique<FolderReadLock>(d));
      folders.push_back(read_folder(d, *reading.back()));
    }
  }
  check_one_study(folders);
  check_no_shard_twice(folders);
  // each row's cells what their columns hold, before anything is written
  for (const Folder& f : folders) {
    try {
      study_rows(f.trials, fs::path(f.dir) / kTrialsFile);
    } catch (const Error& e) {
      throw Error(std::string("merge: ") + e.what());
    }
  }
  std::vector<std::string> header;
  const Rows rows = collect_rows(folders, header);
  const MergeOutcome m = what_is_missing(folders, rows);
  if (!m.missing.empty() && !partial) {
    throw Error("merge: " + m.missing +
                "; --partial merges what is there and records what is missing");
  }
  FolderLock lock(out_dir);
  check_out(out_dir, folders);
  std::vector<std::string> from;
  for (const std::string& d : dirs) from.push_back(fs::absolute(d).lexically_normal().string());
  write_merged(
      out_dir, header, rows, m,
      merged_record(folders.front().record, m.shards, m.missing_shards, m.missing_trials, from),
      folders.front().record.limits);
  return m;
}

}  // namespace ppfc::app
