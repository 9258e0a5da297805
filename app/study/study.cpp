#include "study/study.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "common/atomic_write.hpp"
#include "common/folder_lock.hpp"
#include "ppfc/error.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string joined(const std::vector<std::string>& cells, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count && i < cells.size(); ++i) out += (i ? ", " : "") + cells[i];
  return out;
}

// refuses the resume unless the folder's record is this study's
void check_identity(const StudyFolder& f) {
  const fs::path file = fs::path(f.out_dir) / f.identity_file;
  if (f.identity_file.empty() || !fs::exists(file)) return;
  std::ifstream in(file);
  const json before = json::parse(in, nullptr, false);
  if (f.continues ? f.continues(before) : before == f.identity) return;
  throw Error(f.out_dir + " holds another " + f.kind + " (" + file.string() + " differs: " +
              before.dump() + "); --restart starts it over, or choose another --out");
}

// rows handed in any order, from any thread, appended to a file in the order
// of their position as soon as every row before them is there
class OrderedRows {
 public:
  explicit OrderedRows(const fs::path& file)
      : file_(file), out_(file, std::ios::binary | std::ios::app) {
    if (!out_) throw Error("cannot append to " + file.string());
  }
  void add(std::size_t position, std::string row) {
    std::lock_guard<std::mutex> guard(mutex_);
    finished_.emplace(position, std::move(row));
    for (auto it = finished_.find(next_); it != finished_.end(); it = finished_.find(next_)) {
      out_ << it->second << '\n';
      out_.flush();
      finished_.erase(it);
      ++next_;
    }
  }

 private:
  fs::path file_;
  std::ofstream out_;
  std::mutex mutex_;
  std::map<std::size_t, std::string> finished_;
  std::size_t next_ = 0;
};

// the kept rows, refusing a row of no job or of an edited input
std::vector<bool> keep_rows(const std::vector<Job>& jobs, const CsvTable& t, std::size_t labels,
                            const fs::path& file, std::vector<StudyRow>& rows) {
  std::map<std::vector<std::string>, std::size_t> job_of;
  for (std::size_t i = 0; i < jobs.size(); ++i) job_of[jobs[i].labels] = i;
  const std::size_t hash_column =
      std::find(t.header.begin(), t.header.end(), "scenario_hash") - t.header.begin();
  std::vector<bool> kept(jobs.size(), false);
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const std::vector<std::string>& row = t.rows[k];
    const std::string line = file.string() + ":" + std::to_string(k + 2);
    const std::string where = line + ": ";
    const auto it = job_of.find({row.begin(), row.begin() + labels});
    if (it == job_of.end()) {
      throw Error(where + "a row of no job of this study (" + joined(row, labels) +
                  "); --restart starts it over, or choose another --out");
    }
    const std::string now = job_hash(jobs[it->second]);
    if (row.at(hash_column) != now) {
      throw Error(where + joined(row, labels) + ": its scenario_hash was " + row[hash_column] +
                  ", its scenario's is now " + now +
                  " (an input was edited since); --restart runs the study again, or choose "
                  "another --out");
    }
    rows[it->second] = row_of_cells(row, labels, line);
    kept[it->second] = true;
  }
  return kept;
}

}  // namespace

CsvTable open_journal(const StudyFolder& f) {
  const fs::path dir(f.out_dir), file = dir / f.journal;
  CsvTable t;
  if (fs::exists(file) && fs::file_size(file) > 0 && !f.restart) {
    if (!f.resume) {
      throw Error(f.out_dir + " already holds a " + f.kind + " (" + file.string() +
                  "); --resume continues it, --restart starts it over, or choose another --out");
    }
    check_identity(f);
    t = drop_partial_row(file);
    if (t.header != f.header) {
      throw Error(file.string() + ":1: its columns differ from this study's (" +
                  joined(f.header, f.header.size()) +
                  "); --restart starts it over, or choose another --out");
    }
  } else {
    write_file_atomically(file.string(), csv_row(f.header) + "\n");
    t.header = f.header;
  }
  if (!f.identity_file.empty()) {
    write_file_atomically((dir / f.identity_file).string(), f.identity.dump(2) + "\n");
  }
  return t;
}

namespace {

// a job's row: its labels, its result and its scenario's hash
StudyRow job_row(const Job& job, const JobResult& r) {
  StudyRow row;
  row.labels = job.labels;
  row.metrics = r.metrics;
  row.error = r.error;
  row.scenario_hash = job_hash(job);
  row.seconds = r.seconds;
  return row;
}

}  // namespace

StudyRows run_study(const std::vector<Job>& jobs, const StudyOptions& o, StudyOutcome& outcome) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path dir(o.folder.out_dir), file = dir / o.folder.journal;
  fs::create_directories(dir);
  FolderLock lock(dir.string());
  StudyFolder folder = o.folder;
  folder.header = study_header(o.folder.header);
  const CsvTable journal = open_journal(folder);

  StudyRows rows{o.folder.header, std::vector<StudyRow>(jobs.size())};
  const std::vector<bool> kept = keep_rows(jobs, journal, o.folder.header.size(), file, rows.rows);
  std::vector<std::size_t> pending, position(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (kept[i]) continue;
    position[i] = pending.size();
    pending.push_back(i);
  }
  if (o.on_start) o.on_start(pending.size());
  {
    OrderedRows appended(file);
    run_jobs(jobs, pending, dir.string(), o.threads, [&](std::size_t i, const JobResult& r) {
      rows.rows[i] = job_row(jobs[i], r);
      appended.add(position[i], csv_row(row_cells(rows.rows[i])));
      if (o.on_done) o.on_done(i, rows.rows[i]);
    });
  }

  outcome = StudyOutcome{};
  outcome.runs = static_cast<int>(pending.size());
  outcome.skipped = static_cast<int>(jobs.size() - pending.size());
  outcome.failures = rows.failures();
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rows;
}

}  // namespace ppfc::app
