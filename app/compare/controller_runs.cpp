#include "compare/controller_runs.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/folder_lock.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;

// the labels' cells of these label columns (scenario, controller, source, seed, run_dir)
std::vector<std::string> label_cells(const RunLabels& l, const std::vector<std::string>& columns) {
  std::vector<std::string> cells;
  for (const std::string& c : columns) {
    cells.push_back(c == "scenario"     ? l.scenario
                    : c == "controller" ? l.controller
                    : c == "source"     ? l.source
                    : c == "seed"       ? std::to_string(l.seed)
                    : c == "run_dir"    ? l.run_dir
                                        : "");
  }
  return cells;
}

}  // namespace

ControllerRunsOptions runs_options(const ControllerStudyOptions& o, const std::string& journal,
                                   const std::string& kind,
                                   const std::vector<std::string>& labels) {
  ControllerRunsOptions runs;
  runs.out_dir = o.out_dir;
  runs.journal = journal;
  runs.kind = kind;
  runs.labels = labels;
  runs.jobs = o.jobs;
  runs.resume = o.resume;
  runs.restart = o.restart;
  runs.on_run = o.on_run;
  return runs;
}

StudyOutcome run_controller_study(const std::vector<RunSpec>& specs,
                                  const ControllerRunsOptions& o) {
  // every run's scenario first: a file that does not load stops the command
  // before any run
  std::vector<Job> jobs;
  for (const RunSpec& spec : specs) {
    Job job;
    job.scenario = compose_job(spec.job);
    job.labels = label_cells(spec.labels, o.labels);
    job.run_dir = spec.labels.run_dir;
    jobs.push_back(std::move(job));
  }
  StudyOptions study;
  study.folder.out_dir = o.out_dir;
  study.folder.journal = o.journal;
  study.folder.kind = o.kind;
  study.folder.header = o.labels;
  study.folder.resume = o.resume;
  study.folder.restart = o.restart;
  study.threads = o.jobs;
  study.on_done = [&](std::size_t i, const StudyRow& row) {
    if (o.on_run) o.on_run(run_line(specs[i].labels.run_dir, row));
  };
  StudyOutcome outcome;
  const StudyRows rows = run_study(jobs, study, outcome);
  if (o.write_tables) {
    FolderLock lock(o.out_dir);
    outcome.summary = o.write_tables(rows);
  }
  return outcome;
}

std::vector<std::string> scenario_stems(const std::vector<std::string>& files,
                                        const std::string& command) {
  if (files.empty()) throw Error(command + ": expected at least one scenario file");
  std::vector<std::string> stems;
  for (const std::string& file : files) {
    const std::string stem = fs::path(file).stem().string();
    if (std::find(stems.begin(), stems.end(), stem) != stems.end()) {
      throw Error(command + ": two scenario files named '" + stem + "' (" + file +
                  "): their run folders would be the same");
    }
    stems.push_back(stem);
  }
  return stems;
}

std::string run_line(const std::string& run_dir, const StudyRow& r) {
  char text[400];
  if (!r.metrics) {
    std::snprintf(text, sizeof text, "%s: error: %s", run_dir.c_str(), r.error.c_str());
    return text;
  }
  const RunMetrics& m = *r.metrics;
  std::snprintf(text, sizeof text,
                "%s: %s, tracking rms %.4f mm (max %.4f), angle rms %.4f deg, layer height rms "
                "%.4f mm, bead volume cv %.3f, bead placement rms %.4f mm, on target %.1f %%, "
                "%.1f s",
                run_dir.c_str(), outcome_text(m.outcome), m.tracking_rms_mm, m.tracking_max_mm,
                m.angle_rms_deg, m.layer_height_rms_error_mm, m.bead_volume_cv,
                m.bead_placement_rms_mm, 100 * m.bead_on_target, r.seconds);
  return text;
}

}  // namespace ppfc::app
