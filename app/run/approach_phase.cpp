#include "run/approach_phase.hpp"

#include <cmath>

#include "run/run_config.hpp"
#include "run/world.hpp"

namespace ppfc::app {

namespace {

constexpr double kSettleTolerance = 0.05e-3;         // |h_m - h_d| that ends the approach
constexpr int kSettleReadings = 20;                  // control periods it must hold
constexpr double kApproachTimeout = 10.0;            // s
constexpr double kLateralTolerance = 0.02e-3;        // m off the line over point 0
constexpr double kAxisTolerance = 0.1 * M_PI / 180;  // rad from n_d,0

}  // namespace

ApproachPhase::ApproachPhase(const World& w)
    : path_(w.path),
      target_(w.config.layer_height.target),
      controller_(w.model, w.path.point(0), w.path.normal(0),
                  std::make_unique<LayerHeightController>(w.config.layer_height),
                  w.config.approach) {}

const Eigen::VectorXd& ApproachPhase::step(const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Vector3d& p, const SensorReading& reading,
                                           TraceRow& row) {
  const ApproachResult& a = controller_.step(q, reading);
  row.lambda = path_.segment_coordinate(0, p);
  row.status.kind = StepKind::approach;
  if (a.command_limited) row.status.events |= kCommandLimited;
  aligned_ = a.lateral_error < kLateralTolerance && a.axis_error < kAxisTolerance;
  return a.qd_command;
}

bool ApproachPhase::settled(const SensorReading& reading) {
  if (reading.valid && std::isfinite(reading.value)) {
    const bool still = std::abs(reading.value - target_) < kSettleTolerance && aligned_;
    settled_readings_ = still ? settled_readings_ + 1 : 0;
  }
  return settled_readings_ >= kSettleReadings;
}

bool ApproachPhase::timed_out(double t) const { return t > kApproachTimeout; }

}  // namespace ppfc::app
