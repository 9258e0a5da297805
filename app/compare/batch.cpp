#include "compare/batch.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/folder_lock.hpp"
#include "common/text.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;

// a row with a job's outcome
RunRow with_result(RunRow row, const JobResult& r) {
  row.metrics = r.metrics;
  row.error = r.error;
  return row;
}

}  // namespace

std::vector<RunRow> run_batch(const std::vector<RunSpec>& specs, const BatchOptions& o,
                              BatchOutcome& outcome) {
  // every run's scenario first: a file that does not load stops the command
  // before any run
  std::vector<Job> jobs;
  std::vector<RunRow> rows;
  for (const RunSpec& spec : specs) {
    Job job;
    job.scenario = compose_job(spec.job);
    job.labels = label_cells(spec.row, o.labels);
    job.run_dir = spec.row.run_dir;
    jobs.push_back(std::move(job));
    rows.push_back(spec.row);
  }
  StudyOptions study;
  study.folder.out_dir = o.out_dir;
  study.folder.table = o.table;
  study.folder.kind = o.kind;
  study.folder.header = o.labels;
  study.folder.resume = o.resume;
  study.folder.restart = o.restart;
  study.threads = o.jobs;
  study.on_done = [&](std::size_t i, const JobResult& r) {
    if (o.on_run) o.on_run(run_line(with_result(rows[i], r), r.seconds));
  };
  const std::vector<JobResult> results = run_study(jobs, study, outcome);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = with_result(rows[i], results[i]);
  if (o.write_tables) {
    FolderLock lock(o.out_dir);
    o.write_tables(rows);
  }
  return rows;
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

std::string run_line(const RunRow& r, double seconds) {
  char text[400];
  if (!r.metrics) {
    std::snprintf(text, sizeof text, "%s: error: %s", r.run_dir.c_str(), r.error.c_str());
    return text;
  }
  const RunMetrics& m = *r.metrics;
  std::snprintf(text, sizeof text,
                "%s: %s, tracking rms %.4f mm (max %.4f), angle rms %.4f deg, layer height rms "
                "%.4f mm, bead volume cv %.3f, bead placement rms %.4f mm, on target %.1f %%, "
                "%.1f s",
                r.run_dir.c_str(), outcome_text(m.outcome), m.tracking_rms_mm, m.tracking_max_mm,
                m.angle_rms_deg, m.layer_height_rms_error_mm, m.bead_volume_cv,
                m.bead_placement_rms_mm, 100 * m.bead_on_target, seconds);
  return text;
}

}  // namespace ppfc::app
