#include "render/replay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ppfc/error.hpp"
#include "run/outputs.hpp"
#include "run/truth.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;

// scenario.yaml of a finished run, after checking that the run's files are there
std::string finished_run_scenario(const fs::path& dir) {
  for (const char* f : {"scenario.yaml", "trace.csv", "deposit.csv"}) {
    if (!fs::exists(dir / f)) {
      throw Error(dir.string() + " is not a finished ppfc-sim run: " + (dir / f).string() +
                  " is missing");
    }
  }
  return (dir / "scenario.yaml").string();
}

// the colour scale: symmetric, wide enough for the run's worst error, to 0.05 mm
double colour_scale_mm(const std::vector<DepositPoint>& deposit, double target_mm) {
  double worst = 0.05;
  for (const DepositPoint& d : deposit) worst = std::max(worst, std::abs(d.gap * 1e3 - target_mm));
  return std::ceil(worst * 20.0) / 20.0;
}

// fraction of the path's length up to (k, lambda)
double path_fraction(const Path& path, int k, double lambda) {
  if (path.total_length() <= 0.0) return 0.0;
  k = std::clamp(k, 0, path.last_segment());
  const double arc = path.arc_length(k) + std::clamp(lambda, 0.0, 1.0) * path.length(k);
  return std::clamp(arc / path.total_length(), 0.0, 1.0);
}

}  // namespace

Replay::Replay(const fs::path& run_dir)
    : dir_(run_dir),
      own_world_(std::make_unique<const World>(
          build_world(load_scenario(finished_run_scenario(run_dir))))),
      world_(own_world_.get()) {
  trace_ = read_trace((dir_ / "trace.csv").string());
  if (trace_.empty()) throw Error((dir_ / "trace.csv").string() + ": no rows");
  deposit_ = read_deposit_csv((dir_ / "deposit.csv").string());
  target_mm_ = world_->scenario.layer_height.target_mm;
  scale_mm_ = colour_scale_mm(deposit_, target_mm_);
  achievable_ = std::make_unique<MovingAchievablePath>(
      world_->path, world_->achievable_tool_path, world_->skin_seen_by_robot(), target_mm_ * 1e-3);
}

Replay::Replay(const World& world) : world_(&world) {
  target_mm_ = world.scenario.layer_height.target_mm;
  achievable_ = std::make_unique<MovingAchievablePath>(
      world.path, world.achievable_tool_path, world.skin_seen_by_robot(), target_mm_ * 1e-3);
}

void Replay::append(const std::vector<TraceRow>& rows, const std::vector<DepositPoint>& points) {
  trace_.insert(trace_.end(), rows.begin(), rows.end());
  deposit_.insert(deposit_.end(), points.begin(), points.end());
  if (!points.empty()) scale_mm_ = std::max(scale_mm_, colour_scale_mm(points, target_mm_));
}

Replay::~Replay() = default;

ReplayState Replay::at(double t) const {
  // the last row at or before t
  auto row = std::upper_bound(trace_.begin(), trace_.end(), t,
                              [](double x, const TraceRow& r) { return x < r.t; });
  if (row != trace_.begin()) --row;
  const TraceRow& r = *row;
  const auto bead = std::upper_bound(deposit_.begin(), deposit_.end(), r.t,
                                     [](double x, const DepositPoint& d) { return x < d.t; });
  ReplayState s;
  s.t = r.t;
  s.row = static_cast<std::size_t>(row - trace_.begin());
  s.q = r.q;
  s.tool = r.p;
  s.skin_offset = world_->skin_motion.displacement(r.t);
  s.beads = static_cast<std::size_t>(bead - deposit_.begin());
  s.extruding = r.extruding;
  s.progress = path_fraction(world_->path, r.k_hat, r.lambda);
  s.tracking_mm = achievable_->distance(r.p, s.skin_offset) * 1e3;
  s.layer_error_mm = (r.h_true - target_mm_ * 1e-3) * 1e3;
  s.measured_error_mm = (r.h_measured - target_mm_ * 1e-3) * 1e3;
  return s;
}

}  // namespace ppfc::app
