#pragma once

// The study engine, its first half: jobs and their runs. Every subcommand
// that runs many scenarios (sweep, compare, budget, tune's evaluations,
// check's entries) turns its input into jobs and hands them here.
//
// A job is one closed-loop run of a scenario composed in one order, the same
// for every subcommand: the scenario file; the layers that define the job
// (a controller's overlay and controller.kind, a budget source's sections of
// the preset, a sweep trial's draw); then the command line's --overlay files;
// then its --set assignments; then the job's seed; then the checks between
// keys. The jobs run on all cores, taken in order, and a run that throws is
// caught into its job's result, so that one bad run costs only its row.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "metrics/metrics.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

// one job of compare or budget, before it is composed
struct JobSpec {
  std::string scenario_file;
  std::vector<ScenarioLayer> layers;  // what defines the job, in order
  std::vector<std::string> overlays;  // --overlay, after the layers
  std::vector<std::string> sets;      // --set, after the overlays
  std::optional<std::uint64_t> seed;  // last
};

// the spec's scenario, composed in the order above (compose_layers, the
// checks between keys after each layer); throws ScenarioError naming the
// file, line and key that are wrong
Scenario compose_job(const JobSpec& spec);

struct Job {
  Scenario scenario;                // composed and checked
  std::string error;                // why its scenario could not be composed ("": it was)
  std::vector<std::string> labels;  // its cells before the metrics in its study's table
  std::string run_dir;              // its run's files, relative to the study's folder ("": none)
};

// the job's scenario_hash, "" when it has no scenario
std::string job_hash(const Job& job);

struct JobResult {
  std::optional<RunMetrics> metrics;  // the run's metrics; none when it did not run
  std::string error;                  // why not
  double seconds = 0;                 // the run's wall time

  // the run completed its path
  bool completed() const { return metrics && metrics->outcome == Outcome::completed; }
};

// called as each job finishes, from one thread at a time
using JobDone = std::function<void(std::size_t index, const JobResult& result)>;

// the runs of jobs[i] for every i of `indices`, on `threads` workers (0: all
// cores), taken in the order of indices; run folders under dir
std::vector<JobResult> run_jobs(const std::vector<Job>& jobs,
                                const std::vector<std::size_t>& indices, const std::string& dir,
                                int threads, const JobDone& on_done = {});

// every job, in order
std::vector<JobResult> run_all_jobs(const std::vector<Job>& jobs, int threads,
                                    const JobDone& on_done = {});

}  // namespace ppfc::app
