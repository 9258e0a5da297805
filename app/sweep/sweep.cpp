#include "sweep/sweep.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

#include "common/atomic_write.hpp"
#include "common/progress.hpp"
#include "ppfc/error.hpp"
#include "study/study.hpp"
#include "sweep/study.hpp"
#include "sweep/sweep_report.hpp"
#include "sweep/trials_file.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;

// one trial as a job of the study engine: its scenario (or why it has none),
// its labels (trial, seed, the values drawn) and, with --keep-runs, its folder
Job trial_job(const SweepSpec& spec, int trial, bool keep_runs) {
  const TrialDraw draw = draw_trial(spec, trial);
  Job job;
  job.labels = {std::to_string(trial), ""};
  job.labels.insert(job.labels.end(), draw.cells.begin(), draw.cells.end());
  try {
    job.scenario = trial_scenario(spec, draw);
    job.labels[1] = std::to_string(job.scenario.seed);
  } catch (const std::exception& e) {
    job.error = e.what();  // its row says so; the other trials run
  }
  if (keep_runs) {
    char name[32];
    std::snprintf(name, sizeof name, "trial_%06d", trial);
    job.run_dir = (fs::path("runs") / name).string();
  }
  return job;
}

}  // namespace

std::pair<int, int> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t used_i = 0, used_n = 0;
      const int i = std::stoi(text.substr(0, slash), &used_i);
      const int n = std::stoi(text.substr(slash + 1), &used_n);
      if (used_i == slash && used_n == text.size() - slash - 1 && n >= 1 && i >= 0 && i < n) {
        return {i, n};
      }
    }
  } catch (const std::exception&) {
  }
  throw Error("--shard: expected I/N with 0 <= I < N (for example 0/4), found '" + text + "'");
}

SweepOutcome run_sweep(SweepSpec spec, const SweepOptions& o) {
  if (o.trials) spec.trials = *o.trials;
  if (o.seed) spec.seed = *o.seed;
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count) {
    throw Error("sweep: shard " + std::to_string(o.shard_index) + "/" +
                std::to_string(o.shard_count) + " does not exist");
  }
  // trial 0 with --overlay and --set, before any run: bad input is refused here
  trial_scenario(spec, draw_trial(spec, 0));
  std::vector<Job> jobs;
  for (int t = o.shard_index; t < spec.trials; t += o.shard_count) {
    jobs.push_back(trial_job(spec, t, o.keep_runs));
  }

  StudyOptions study;
  study.folder.out_dir = o.out_dir;
  study.folder.journal = kTrialsFile;
  study.folder.kind = "sweep";
  study.folder.header = {"trial", "seed"};
  for (const std::string& c : parameter_columns(spec)) study.folder.header.push_back(c);
  study.folder.identity_file = kStudyFile;
  study.folder.identity = shard_record(spec, o.shard_index, o.shard_count);
  study.folder.continues = [&](const nlohmann::json& before) {
    return continues(before, study.folder.identity);
  };
  study.folder.resume = o.resume;
  study.folder.restart = o.restart;
  study.threads = o.jobs;
  std::optional<Progress> progress;
  int finished = 0;
  study.on_start = [&](std::size_t pending) {
    progress.emplace("ppfc-sim sweep " + spec.name, static_cast<double>(pending), o.quiet);
  };
  study.on_done = [&](std::size_t, const StudyRow&) { progress->update(++finished); };
  SweepOutcome done;
  const StudyRows trials = run_study(jobs, study, done);
  progress->finish();

  // the end of the study, from every trial's row
  done.analysis = analyse_sweep(trials, spec.limits);
  nlohmann::json summary = summarize(trials);
  summary["analysis"] = analysis_json(done.analysis);
  write_file_atomically((fs::path(o.out_dir) / kSummaryFile).string(), summary.dump(2) + "\n");
  done.summary = write_sweep_report(o.out_dir, trials, spec.name, spec.limits, done.analysis);
  return done;
}

}  // namespace ppfc::app
