#pragma once

// A run loaded for replay: a finished run's folder (folder/run_folder.hpp),
// or a run in progress fed its rows as they come, and the state of the print
// at any sim time t, read from them: the arm's pose, the skin where the
// patient's motion had it, how much bead was down, and what the overlay
// reports (the progress along the path, the tracking and the layer errors at
// that step). Nothing here builds the run's world or draws; replay_scene.hpp
// draws.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "folder/run_folder.hpp"
#include "metrics/trace.hpp"

namespace ppfc::app {

// the print at one sim time: the last trace row at or before it
struct ReplayState {
  double t = 0.0;  // s, the row's time
  std::size_t row = 0;
  Eigen::VectorXd q;                                      // the joints, as the controller read them
  Eigen::Vector3d tool = Eigen::Vector3d::Zero();         // the nozzle (forward kinematics)
  Eigen::Vector3d skin_offset = Eigen::Vector3d::Zero();  // the skin's displacement then
  std::size_t beads = 0;                                  // deposit points down by then
  bool extruding = false;
  double progress = 0.0;  // fraction of the path's length Algorithm 1 had reached
  // mm: the row's tracking error (printed.csv's tracking_mm; NaN while not printing)
  double tracking_mm = 0.0;
  // mm: the true gap less h_d, and the rangefinder's reading less h_d
  // (NaN without a hit or a valid reading)
  double layer_error_mm = 0.0;
  double measured_error_mm = 0.0;
};

// a printing row's tracking error in mm, for a run in progress (its folder's
// printed.csv is written when it ends)
using TrackingOf = std::function<double(const TraceRow&)>;

class Replay {
 public:
  // Loads run_dir (load_run). Throws ppfc::Error naming the missing or bad file.
  explicit Replay(const std::filesystem::path& run_dir);
  // a run in progress with this set-up, no rows yet: its rows and deposit
  // points are appended as they are recorded (ppfc-sim run --view); at()
  // needs at least one row
  Replay(RunSetup setup, TrackingOf tracking);

  const std::filesystem::path& dir() const { return dir_; }
  const RunSetup& setup() const { return setup_; }
  // metrics.json of a finished run (none for a run in progress)
  const std::optional<RunMetrics>& metrics() const { return metrics_; }
  const std::vector<TraceRow>& trace() const { return trace_; }
  const std::vector<DepositPoint>& deposit() const { return deposit_; }
  double duration() const { return trace_.empty() ? 0.0 : trace_.back().t; }

  // rows and deposit points recorded after those held, in time order; the
  // colour scale widens to the worst error so far
  void append(const std::vector<TraceRow>& rows, const std::vector<DepositPoint>& points);

  // the state at sim time t (before the first row: the first row; after the
  // last: the last)
  ReplayState at(double t) const;
  ReplayState final_state() const { return at(duration()); }

  // the colour scale of the bead: gap - h_d in [-scale, +scale] mm, symmetric
  // and wide enough for the run's worst error, in steps of 0.05 mm
  double target_mm() const { return target_mm_; }
  double scale_mm() const { return scale_mm_; }
  // another scale (runs side by side share the widest)
  void set_scale_mm(double scale) { scale_mm_ = scale; }

 private:
  std::filesystem::path dir_;
  RunSetup setup_;
  std::optional<RunMetrics> metrics_;
  std::vector<TraceRow> trace_;
  std::vector<DepositPoint> deposit_;
  std::vector<double> tracking_mm_;  // per row
  TrackingOf tracking_;
  double target_mm_ = 0.8, scale_mm_ = 0.05;
};

}  // namespace ppfc::app
