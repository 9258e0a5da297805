#include "run/print_phase.hpp"

#include <algorithm>
#include <cmath>

#include "run/controllers.hpp"
#include "run/run_config.hpp"
#include "run/world.hpp"

namespace ppfc::app {

namespace {

// arc length reached along the path, 0 to 1
double completion(const Path& path, const SegmentLocation& loc) {
  const double along = path.arc_length(loc.k) + std::clamp(loc.lambda, 0.0, path.length(loc.k));
  return std::clamp(along / path.total_length(), 0.0, 1.0);
}

// the tool's offset from the achievable path, across it (along the skin:
// the path follower's) and along the path's normal there (the layer-height
// controller's), so that a gap held off its target by a misreading sensor
// is not taken for a lost path, and a nozzle flying off the skin is
struct Deviation {
  double across, along_normal;
};

Deviation deviation(const PolylineDistance& achievable, const Path& path,
                    const Eigen::Vector3d& p) {
  const PolylinePoint c = achievable.closest(p);
  const Eigen::Vector3d a = achievable.vertices().col(c.segment);
  const Eigen::Vector3d ab = achievable.vertices().col(c.segment + 1) - a;
  const double s = std::clamp((c.point - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  const Eigen::Vector3d n =
      ((1 - s) * path.normal(c.segment) + s * path.normal(c.segment + 1)).normalized();
  const Eigen::Vector3d off = p - c.point;
  return {(off - off.dot(n) * n).norm(), std::abs(off.dot(n))};
}

}  // namespace

PrintPhase::PrintPhase(const World& w, PrintStepHook hook)
    : path_(w.path),
      achievable_(w.achievable_tool_path),
      limits_(w.config.print),
      controller_(path_controller(w.config.kind, w.config.ppfc, w.config.clik,
                                  w.config.layer_height, w.model, w.path)),
      input_(w.model.dof()),
      output_(w.model.dof()),
      hook_(std::move(hook)) {}

const Eigen::VectorXd& PrintPhase::step(const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& qd,
                                        const SensorReading& reading, TraceRow& row) {
  input_.q = q;
  input_.qd = qd;
  input_.reading = reading;
  controller_->update(input_, output_);
  if (hook_) hook_(*controller_, output_);
  const ControlOutput& r = output_;
  status_ = r.status;
  location_ = r.location;
  progress_ = std::max(progress_, completion(path_, location_));
  const bool complete = r.status == StepStatus::path_complete;
  row.k_hat = r.location.k;
  row.lambda = r.location.lambda;
  row.extruding = !complete;
  row.solve_us = complete ? 0.0 : r.solve.solve_time_s * 1e6;
  row.feedback_us = complete ? 0.0 : r.solve.feedback_time_s * 1e6;
  row.status.kind = step_kind(r.status);
  row.progress = progress_;
  // a solve cut short by a cap, stalled at a kink or failed is an event (a
  // real-time iteration's one step is what the mode asks for)
  if (!complete && !as_intended(r.solve.status)) {
    row.status.events |= solve_event(r.solve.status);
    ++solves_not_converged_;
  }
  if (r.command_limited) row.status.events |= kCommandLimited;
  return r.qd_command;
}

std::optional<Outcome> PrintPhase::outcome(const Eigen::Vector3d& p, double true_gap) {
  // a controller that lost the path is stopped, not left to wander
  const Deviation d = deviation(achievable_, path_, p);
  const bool far = d.across > limits_.max_deviation || d.along_normal > limits_.max_gap_deviation;
  lost_steps_ = far ? lost_steps_ + 1 : 0;
  // nor one that drives the nozzle into the skin or holds it off its layer
  const bool in_skin = !(true_gap >= 0.0);
  const bool off_band =
      in_skin || !(std::abs(true_gap - limits_.target_gap) <= limits_.max_gap_error);
  in_skin_steps_ = in_skin && std::isfinite(true_gap) ? in_skin_steps_ + 1 : 0;
  off_band_steps_ = off_band ? off_band_steps_ + 1 : 0;
  if (status_ == StepStatus::path_complete) return Outcome::completed;
  if (lost_steps_ >= limits_.lost_steps) return Outcome::lost_path;
  if (in_skin_steps_ >= limits_.gap_steps) return Outcome::nozzle_in_skin;
  if (off_band_steps_ >= limits_.gap_steps) return Outcome::gap_lost;
  if (status_ == StepStatus::stopped) return Outcome::controller_stopped;
  return std::nullopt;
}

}  // namespace ppfc::app
