#pragma once

#include <functional>
#include <string>
#include <vector>

#include "metrics/metrics.hpp"
#include "metrics/trace.hpp"
#include "ppfc/path_following_controller.hpp"
#include "run/world.hpp"

namespace ppfc::app {

struct RunOptions {
  std::string out_dir;  // empty: write nothing
  bool quiet = false;   // no progress on stderr
  bool keep_trace = false;
  // called after every printing step, e.g. to record the OCP instances
  // (ppfc-bench replays those of the nominal run)
  std::function<void(const PathFollowingController&, const StepResult&)> on_print_step;
};

struct DepositPoint {
  double t;
  Eigen::Vector3d point;  // where the nozzle axis meets the true skin
  double gap;             // true nozzle-to-skin distance along the axis, m
};

struct RunResult {
  RunMetrics metrics;
  std::vector<TraceRow> trace;  // when keep_trace
  std::vector<DepositPoint> deposit;
};

// One closed-loop run: the MuJoCo plant with its joint impedance loop at the
// physics rate, the PPFC and the layer-height controller every control period.
// The approach holds the tool over point 0 (pdot_d = 0) while the layer-height
// controller brings it down; extrusion starts when the gap has settled.
RunResult run_world(const World& world, const RunOptions& options);

// the process exit code for a finished run: 0 completed, 1 otherwise
int exit_code(const RunMetrics& m);

}  // namespace ppfc::app
