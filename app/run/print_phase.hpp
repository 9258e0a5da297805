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

#include "metrics/metrics.hpp"
#include "metrics/polyline_distance.hpp"
#include "metrics/trace.hpp"
#include "ppfc/controller.hpp"
#include "run/world.hpp"

namespace ppfc::app {

using PrintStepHook = std::function<void(const Controller&, const ControlOutput&)>;

class PrintPhase {
 public:
  // hook (may be empty) sees every step of the controller, e.g. to record
  // the PPFC's OCP instances
  PrintPhase(const World& w, PrintStepHook hook);

  // the command for this control step; fills the row (segment, extrusion,
  // solve time, status) and counts the solves that did not converge
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qd,
                              const SensorReading& reading, TraceRow& row, RunMetrics& m);
  // after step, with the tool at p (as the robot reads it) and the true gap
  // under the nozzle (m, signed: negative inside the skin; not finite off
  // it): the run's outcome if this step ends it
  std::optional<Outcome> outcome(const Eigen::Vector3d& p, double true_gap);
  // how far along the path Algorithm 1 got, 0 to 1 (for the progress line)
  double progress() const { return progress_; }

 private:
  const Path& path_;
  const PolylineDistance achievable_;
  const double max_deviation_, max_gap_deviation_;
  const int lost_steps_limit_;
  const double target_gap_, max_gap_error_;  // h_d and the band's half width, m
  const int gap_steps_limit_;
  std::unique_ptr<Controller> controller_;  // controller.kind's
  ControlInput input_;
  ControlOutput output_;
  PrintStepHook hook_;
  StepStatus status_ = StepStatus::ok;
  SegmentLocation location_;
  int lost_steps_ = 0;
  int in_skin_steps_ = 0, off_band_steps_ = 0;
  double progress_ = 0.0;
};

}  // namespace ppfc::app
