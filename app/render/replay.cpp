#include "render/replay.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

namespace {

// the colour scale: symmetric, wide enough for the run's worst error, to 0.05 mm
double colour_scale_mm(const std::vector<DepositPoint>& deposit, double target_mm) {
  double worst = 0.05;
  for (const DepositPoint& d : deposit) worst = std::max(worst, std::abs(d.gap * 1e3 - target_mm));
  return std::ceil(worst * 20.0) / 20.0;
}

}  // namespace

Replay::Replay(const std::filesystem::path& run_dir) : dir_(run_dir) {
  RunFolder folder = load_run(run_dir);
  setup_ = std::move(folder.setup);
  metrics_ = std::move(folder.metrics);
  trace_ = std::move(folder.record.trace);
  deposit_ = std::move(folder.record.deposit);
  tracking_mm_.assign(trace_.size(), std::nan(""));
  for (const PrintedSample& p : folder.record.printed) {
    if (p.row < tracking_mm_.size()) tracking_mm_[p.row] = p.tracking_mm;
  }
  target_mm_ = setup_.target_height * 1e3;
  scale_mm_ = colour_scale_mm(deposit_, target_mm_);
}

Replay::Replay(RunSetup setup, TrackingOf tracking)
    : setup_(std::move(setup)), tracking_(std::move(tracking)) {
  target_mm_ = setup_.target_height * 1e3;
}

void Replay::append(const std::vector<TraceRow>& rows, const std::vector<DepositPoint>& points) {
  for (const TraceRow& r : rows) {
    tracking_mm_.push_back(r.extruding && tracking_ ? tracking_(r) : std::nan(""));
  }
  trace_.insert(trace_.end(), rows.begin(), rows.end());
  deposit_.insert(deposit_.end(), points.begin(), points.end());
  if (!points.empty()) scale_mm_ = std::max(scale_mm_, colour_scale_mm(points, target_mm_));
}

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
  s.skin_offset = r.skin_offset;
  s.beads = static_cast<std::size_t>(bead - deposit_.begin());
  s.extruding = r.extruding;
  s.progress = r.progress;
  s.tracking_mm = tracking_mm_[s.row];
  s.layer_error_mm = (r.h_true - target_mm_ * 1e-3) * 1e3;
  s.measured_error_mm = (r.h_measured - target_mm_ * 1e-3) * 1e3;
  return s;
}

}  // namespace ppfc::app
