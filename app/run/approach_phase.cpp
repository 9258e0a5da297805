#include "run/approach_phase.hpp"

#include <algorithm>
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
constexpr double kNoiseDeviations = 4.0;             // of the encoders' error, SettleTolerances

// the skew matrix of v: skew(v) x = v x x
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

SettleTolerances settle_tolerances(const RobotModel& model,
                                   const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Vector3d& normal, const EncoderConfig& encoder) {
  const double variance =
      encoder.noise_std * encoder.noise_std + encoder.resolution * encoder.resolution / 12.0;
  Kinematics kin(model.dof());
  forward_kinematics(model, q, kin);
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - normal * normal.transpose();
  const Eigen::Matrix3Xd lateral = across * kin.J.topRows<3>();
  const Eigen::Matrix3Xd turn = skew(kin.n) * kin.J.bottomRows<3>();
  const double lateral_std = std::sqrt(variance * lateral.squaredNorm());
  const double axis_std = std::sqrt(variance * turn.squaredNorm());
  return {std::max(kLateralTolerance, kNoiseDeviations * lateral_std),
          std::max(kAxisTolerance, kNoiseDeviations * axis_std)};
}

ApproachPhase::ApproachPhase(const World& w)
    : path_(w.path),
      target_(w.config.layer_height.target),
      tolerances_(settle_tolerances(w.model, w.q_start, w.path.normal(0), w.config.encoders)),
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
  aligned_ = a.lateral_error < tolerances_.lateral && a.axis_error < tolerances_.axis;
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
