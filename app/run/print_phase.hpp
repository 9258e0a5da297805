#pragma once

// The second phase: the paper's control scheme (Fig. 4) prints the path, or
// the classical baseline (controller.kind: clik) does.
// It ends when Algorithm 1 reaches the path's end (completed), when the tool
// stays farther than sim.max_path_deviation_mm across the achievable path
// (along the skin), or farther than sim.max_gap_deviation_mm along its
// normal (the layer-height controller's), for longer than
// sim.max_path_deviation_s (lost_path), when the true gap under the nozzle
// stays below zero (nozzle_in_skin) or beyond h_d +- sim.max_gap_error_mm
// (gap_lost) for longer than sim.max_gap_error_s, or when nothing feasible
// is left (controller_stopped). A completed run whose path is not printed
// becomes not_printed after the loop (run/runner.cpp, print_outcome).

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "metrics/outcome.hpp"
#include "metrics/polyline_distance.hpp"
#include "metrics/trace.hpp"
#include "ppfc/controller.hpp"
#include "ppfc/path.hpp"

namespace ppfc::app {

struct World;

// when the print has lost its path (sim.max_path_deviation_*, max_gap_deviation_mm)
struct PrintLimits {
  double max_deviation = 2e-3;       // m across the achievable path (along the skin)
  double max_gap_deviation = 10e-3;  // m along its normal
  int lost_steps = 21;               // control periods beyond either that end the run
  // the true gap's band: h_d and its half width (m), and the control periods
  // inside the skin or off the band that end the run
  double target_gap = 0.8e-3, max_gap_error = 0.8e-3;
  int gap_steps = 21;
  // a run that reached the path's end is completed only with this much of
  // the path printed (path_coverage), else not_printed
  double min_path_coverage = 0.7;
};

using PrintStepHook = std::function<void(const Controller&, const ControlOutput&)>;

class PrintPhase {
 public:
  // hook (may be empty) sees every step of the controller, e.g. to record
  // the PPFC's OCP instances
  PrintPhase(const World& w, PrintStepHook hook);

  // the command for this control step; fills the row (segment, extrusion,
  // solve time, status, progress) and counts the solves that did not converge
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qd,
                              const SensorReading& reading, TraceRow& row);
  // after step, with the tool at p (as the robot reads it) and the true gap
  // under the nozzle (m, signed: negative inside the skin; not finite off
  // it): the run's outcome if this step ends it
  std::optional<Outcome> outcome(const Eigen::Vector3d& p, double true_gap);
  // how far along the path Algorithm 1 got, 0 to 1 (for the progress line)
  double progress() const { return progress_; }
  // solves cut by an iteration or time cap, stalled or failed
  int solves_not_converged() const { return solves_not_converged_; }

 private:
  const Path& path_;
  const PolylineDistance achievable_;
  const PrintLimits limits_;
  std::unique_ptr<Controller> controller_;  // the run's kind
  ControlInput input_;
  ControlOutput output_;
  PrintStepHook hook_;
  StepStatus status_ = StepStatus::ok;
  SegmentLocation location_;
  int lost_steps_ = 0;
  int in_skin_steps_ = 0, off_band_steps_ = 0;
  double progress_ = 0.0;
  int solves_not_converged_ = 0;
};

}  // namespace ppfc::app
