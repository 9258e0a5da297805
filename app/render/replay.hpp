#pragma once

// A finished run loaded for replay: its world rebuilt from scenario.yaml
// (the skin regenerated from its seed), its trace and its deposit, and the
// state of the print at any sim time t, read from them: the arm's pose, the
// skin where the patient's motion had it, how much bead was down, and what
// the overlay reports (the progress along the path, the tracking and the
// layer errors at that step). Nothing here draws; replay_scene.hpp does.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "metrics/trace.hpp"
#include "run/recorder.hpp"
#include "run/world.hpp"

namespace ppfc::app {

class MovingAchievablePath;

// the print at one sim time: the last trace row at or before it
struct ReplayState {
  double t = 0.0;  // s, the row's time
  std::size_t row = 0;
  Eigen::VectorXd q;                                      // the joints
  Eigen::Vector3d tool = Eigen::Vector3d::Zero();         // the nozzle (forward kinematics)
  Eigen::Vector3d skin_offset = Eigen::Vector3d::Zero();  // the skin's displacement then
  std::size_t beads = 0;                                  // deposit points down by then
  bool extruding = false;
  // fraction of the path's length up to Algorithm 1's place (k_hat, lambda)
  double progress = 0.0;
  // mm: the nozzle's distance to the achievable tool path where the skin
  // was then (what tracking_rms_mm averages over the printing rows)
  double tracking_mm = 0.0;
  // mm: the true gap less h_d, and the rangefinder's reading less h_d
  // (NaN without a hit or a valid reading)
  double layer_error_mm = 0.0;
  double measured_error_mm = 0.0;
};

class Replay {
 public:
  // Loads run_dir (a ppfc-sim run folder: scenario.yaml, trace.csv,
  // deposit.csv). Throws ppfc::Error naming the missing or bad file.
  explicit Replay(const std::filesystem::path& run_dir);
  // a run in progress in world (which outlives this), with no rows yet: the
  // run's rows and deposit points are appended as they are recorded
  // (ppfc-sim run --view); at() needs at least one row
  explicit Replay(const World& world);
  ~Replay();
  Replay(const Replay&) = delete;
  Replay& operator=(const Replay&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  const World& world() const { return *world_; }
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
  std::unique_ptr<const World> own_world_;  // null for a run in progress
  const World* world_;
  std::vector<TraceRow> trace_;
  std::vector<DepositPoint> deposit_;
  std::unique_ptr<MovingAchievablePath> achievable_;
  double target_mm_ = 0.8, scale_mm_ = 0.05;
};

}  // namespace ppfc::app
