#include "study/jobs.hpp"

#include <chrono>
#include <filesystem>
#include <mutex>

#include "common/parallel.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;

// one run, its metrics or why it did not run
JobResult run_one(const Job& job, const fs::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  JobResult result;
  if (!job.error.empty()) {
    result.error = job.error;
    return result;
  }
  try {
    RunOptions options;
    options.quiet = true;
    if (!job.run_dir.empty()) {
      fs::create_directories(dir / job.run_dir);
      options.out_dir = (dir / job.run_dir).string();
    }
    result.metrics = run_world(build_world(job.scenario), options).metrics;
  } catch (const std::exception& e) {
    result.metrics.reset();
    result.error = e.what();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

std::string job_hash(const Job& job) {
  return job.error.empty() ? scenario_hash(job.scenario) : "";
}

Scenario compose_job(const JobSpec& spec) {
  std::vector<ScenarioLayer> layers = spec.layers;
  for (const std::string& o : spec.overlays) layers.push_back({o, {}, {}, o});
  layers.push_back({"", {}, spec.sets, "--set"});
  if (spec.seed) layers.push_back({"", {}, {"seed=" + std::to_string(*spec.seed)}, "--seeds"});
  return compose_layers(spec.scenario_file, layers);
}

std::vector<JobResult> run_jobs(const std::vector<Job>& jobs,
                                const std::vector<std::size_t>& indices, const std::string& dir,
                                int threads, const JobDone& on_done) {
  std::vector<JobResult> results(jobs.size());
  std::mutex mutex;
  parallel_for(indices.size(), threads, [&](std::size_t k) {
    const std::size_t i = indices[k];
    results[i] = run_one(jobs[i], dir);
    std::lock_guard<std::mutex> guard(mutex);
    if (on_done) on_done(i, results[i]);
  });
  return results;
}

std::vector<JobResult> run_all_jobs(const std::vector<Job>& jobs, int threads,
                                    const JobDone& on_done) {
  std::vector<std::size_t> all(jobs.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return run_jobs(jobs, all, "", threads, on_done);
}

}  // namespace ppfc::app
