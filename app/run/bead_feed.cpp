#include "run/bead_feed.hpp"

#include <algorithm>
#include <limits>

#include "run/world.hpp"
#include "surface/skin.hpp"

namespace ppfc::app {

namespace {

constexpr double kSqueezedBead = 6.0;  // nominal widths

// the deposited surface over the plan's pieces in the true skin's frame
DepositedSurface surface_over_plan(const World& w) {
  const Eigen::Isometry3d frame = skin_pose(w.scenario.skin);
  const Eigen::Isometry3d to_local = frame.inverse();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (int k = 0; k < w.path.size(); ++k) {
    const Eigen::Vector2d xy = (to_local * w.path.point(k)).head<2>();
    lo = lo.cwiseMin(xy);
    hi = hi.cwiseMax(xy);
  }
  DepositConfig config;
  // a step over its own bead (a loop that closes, a U-turn, the zigzag's
  // overlap into the perimeter) is squeezed out wider than a free bead
  // (bead_samples' cap of three widths): room for six before any waits
  config.widest_bead = kSqueezedBead * w.config.bead_width;
  const double margin = BeadFeed::kMargin + config.widest_bead;
  return deposited_surface_over(*w.truth, frame, lo.array() - margin, hi.array() + margin, config);
}

}  // namespace

BeadFeed::BeadFeed(const World& w) : surface_(surface_over_plan(w)), flow_(w.config.extruder) {
  const int layers = w.region ? std::max(w.region->layers, 1) : 1;
  tops_before_.assign(static_cast<std::size_t>(layers),
                      std::vector<double>(surface_.grid().size()));
  tops_before_[0] = surface_.top();
}

void BeadFeed::step(const TraceRow& row, const NozzleTruth& nozzle) {
  if (!row.extruding) {
    if (in_stroke_) surface_.end_stroke();
    in_stroke_ = false;
    return;
  }
  double volume = 0.0;
  if (!in_stroke_) {
    surface_.begin_stroke();
    in_stroke_ = true;
  } else {
    const double dt = row.t - t_;
    const double flow = flow_.step(dt, (row.p - p_).norm());
    if (dt > 0.0) volume = flow * dt;
  }
  t_ = row.t;
  p_ = row.p;
  delivered_ += volume;
  surface_.deposit(nozzle.tip, nozzle.axis, volume);
}

void BeadFeed::begin_layer(int layer) {
  if (in_stroke_) surface_.end_stroke();
  in_stroke_ = false;
  surface_.begin_layer();
  layer_ = layer;
  if (layer >= 0 && layer < static_cast<int>(tops_before_.size())) {
    const std::vector<double>& top = surface_.top();
    std::copy(top.begin(), top.end(), tops_before_[static_cast<std::size_t>(layer)].begin());
  }
}

void BeadFeed::finish() {
  if (in_stroke_) surface_.end_stroke();
  in_stroke_ = false;
}

}  // namespace ppfc::app
