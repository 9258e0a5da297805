#pragma once

// The study engine, its second half: a study's folder, its rows and their
// journal. A study is a list of jobs (study/jobs.hpp) and one CSV file
// (trials.csv, compare.csv, budget.csv) with a row per job: its labels, then
// every metric of its run (metric_columns()), scenario_hash among them. The
// engine appends each job's row as it finishes, in the jobs' order (a row
// waits for the rows before it), so the file a killed process leaves is a
// prefix of the whole study's, perhaps with a half-written last row.
//
// The CSV is a journal: the study's end (its summary, its Markdown, its
// picture) is made from the typed rows run_study returns (study/study_row.hpp),
// and the file is read back only by --resume and by merge.
//
// One rule for a folder that already holds the study's journal:
//   - without --resume or --restart it is refused;
//   - --restart starts the journal over (every job runs again);
//   - --resume drops a half-written last row, keeps every complete row and
//     runs the jobs that have none. A row is a job's when its labels are; a
//     kept row's scenario_hash must be its job's scenario's hash now. A row of
//     no job of this study, a different header, a different identity record
//     (sweep.json, tune_spec.json) or a scenario_hash that differs (an input
//     edited since: a base, an overlay, a scene) refuses the resume, naming
//     the row and what differs, before anything runs.
// ppfc-sim tune uses the same folder rule for its history.csv
// (open_journal), its rows being evaluations rather than jobs.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/csv.hpp"
#include "study/jobs.hpp"
#include "study/study_row.hpp"

namespace ppfc::app {

// a study's folder: where its journal is and what must match to continue it
struct StudyFolder {
  std::string out_dir;
  std::string journal;              // its CSV's file name ("compare.csv")
  std::string kind;                 // what the folder holds, for messages ("sweep", "tune")
  std::vector<std::string> header;  // the journal's columns
  std::string identity_file;        // "" or a record of what made the study ("sweep.json")
  nlohmann::json identity;          // written there
  // whether a folder whose record says `before` continues this study
  // (default: the same record)
  std::function<bool(const nlohmann::json& before)> continues;
  bool resume = false, restart = false;
};

// the folder's journal as the rule above leaves it: new (a header only), or
// with the complete rows of the earlier call; the identity record written.
// The caller holds the folder's FolderLock. Throws ppfc::Error (exit 2).
CsvTable open_journal(const StudyFolder& folder);

// as each job finishes (not the kept ones): its index and its row
using RowDone = std::function<void(std::size_t index, const StudyRow& row)>;

struct StudyOptions {
  StudyFolder folder;  // header: the label columns; metric_columns() follow
  int threads = 0;     // 0: all cores
  RowDone on_done;
  // once the journal is open, with the number of jobs left to run
  std::function<void(std::size_t pending)> on_start;
};

struct StudyOutcome {
  int runs = 0;      // by this call
  int skipped = 0;   // kept from an earlier call (--resume)
  int failures = 0;  // jobs that did not complete their path (or did not run), of all
  double wall_time_s = 0;
  std::string summary;  // summary.md as the study wrote it (the command prints it)
};

// the study: its journal opened, the jobs it lacks run and their rows
// appended; every job's row in the jobs' order (a kept one read back from
// the journal), label_columns the folder's header
StudyRows run_study(const std::vector<Job>& jobs, const StudyOptions& options,
                    StudyOutcome& outcome);

}  // namespace ppfc::app
