#pragma once

#include <functional>
#include <string>
#include <vector>

#include "metrics/metrics.hpp"
#include "metrics/trace.hpp"
#include "run/print_phase.hpp"
#include "run/recorder.hpp"
#include "run/world.hpp"

namespace ppfc::app {

// sees the run so far (every row and deposit point recorded) after each
// control step, e.g. to show it live (ppfc-sim run --view); the run's
// arithmetic does not depend on it, and it must not wait for anything
using RecordObserver = std::function<void(const std::vector<TraceRow>& trace,
                                          const std::vector<DepositPoint>& deposit)>;

struct RunOptions {
  std::string out_dir;  // empty: write nothing
  bool quiet = false;   // no progress on stderr
  bool keep_trace = false;
  // called after every printing step, e.g. to record the OCP instances
  // (ppfc-bench replays those of the nominal run)
  PrintStepHook on_print_step;
};

struct RunResult {
  RunMetrics metrics;
  std::vector<TraceRow> trace;  // when keep_trace
  std::vector<DepositPoint> deposit;
};

// One closed-loop run: the MuJoCo plant with its joint velocity interface at
// the physics rate, the controllers every control period: the approach
// (run/approach_phase.hpp) until the gap has settled, then the print
// (run/print_phase.hpp) until the path's end or a failure.
RunResult run_world(const World& world, const RunOptions& options);
// the same, observer (may be empty) seeing the run so far after every step
RunResult run_world(const World& world, const RunOptions& options, const RecordObserver& observer);

// the process exit code for a finished run: 0 completed, 1 otherwise
int exit_code(const RunMetrics& m);

}  // namespace ppfc::app
