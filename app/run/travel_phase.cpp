#include "run/travel_phase.hpp"

#include <cmath>

#include "run/run_config.hpp"

namespace ppfc::app {

namespace {

constexpr double kLiftTolerance = 0.1e-3;       // m of the travel gap that ends the lift
constexpr double kMoveLateral = 0.05e-3;        // m off the line over the next start
constexpr double kMoveAxis = 0.5 * M_PI / 180;  // rad from its normal
constexpr double kMoveGap = 0.2e-3;             // m off the travel gap
constexpr int kStageReadings = 3;               // readings that end the lift and the move
// the lowering ends as the run's first approach does (run/approach_phase.cpp)
constexpr double kSettleTolerance = 0.05e-3;
constexpr int kSettleReadings = 20;
constexpr double kLateralTolerance = 0.02e-3;
constexpr double kAxisTolerance = 0.1 * M_PI / 180;
constexpr double kStageTimeout = 10.0;  // s

// the layer-height law of the run, holding this gap
std::unique_ptr<LayerHeightController> holding(const RunConfig& c, double gap) {
  LayerHeightGains g = c.layer_height;
  g.target = gap;
  return std::make_unique<LayerHeightController>(g);
}

}  // namespace

TravelPhase::TravelPhase(const RobotModel& model, const RunConfig& c, const Path& from,
                         const Path& to)
    : target_(c.layer_height.target),
      travel_gap_(target_ + c.travel_clearance),
      lift_(model, from.point(from.size() - 1), from.normal(from.size() - 1),
            holding(c, travel_gap_), c.approach),
      move_(model, to.point(0), to.normal(0), holding(c, travel_gap_), c.approach),
      lower_(model, to.point(0), to.normal(0), holding(c, target_), c.approach) {}

const Eigen::VectorXd& TravelPhase::step(const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const SensorReading& reading, TraceRow& row) {
  if (stage_start_ < 0.0) stage_start_ = row.t;
  ApproachController& c = stage_ == Stage::lift ? lift_ : stage_ == Stage::move ? move_ : lower_;
  const ApproachResult& a = c.step(q, reading);
  row.status.kind = StepKind::travel;
  row.extruding = false;
  if (a.command_limited) row.status.events |= kCommandLimited;
  advance(a, reading, row.t);
  return a.qd_command;
}

void TravelPhase::advance(const ApproachResult& a, const SensorReading& reading, double t) {
  if (!reading.valid || !std::isfinite(reading.value) || stage_ == Stage::arrived) return;
  bool holds = false;
  int needed = kStageReadings;
  switch (stage_) {
    case Stage::lift:
      holds = std::abs(reading.value - travel_gap_) < kLiftTolerance;
      break;
    case Stage::move:
      holds = a.lateral_error < kMoveLateral && a.axis_error < kMoveAxis &&
              std::abs(reading.value - travel_gap_) < kMoveGap;
      break;
    case Stage::lower:
      holds = std::abs(reading.value - target_) < kSettleTolerance &&
              a.lateral_error < kLateralTolerance && a.axis_error < kAxisTolerance;
      needed = kSettleReadings;
      break;
    case Stage::arrived:
      break;
  }
  still_ = holds ? still_ + 1 : 0;
  if (still_ < needed) return;
  still_ = 0;
  stage_start_ = t;
  stage_ = stage_ == Stage::lift   ? Stage::move
           : stage_ == Stage::move ? Stage::lower
                                   : Stage::arrived;
}

bool TravelPhase::timed_out(double t) const {
  return stage_start_ >= 0.0 && t - stage_start_ > kStageTimeout;
}

}  // namespace ppfc::app
