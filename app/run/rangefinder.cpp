#include "run/rangefinder.hpp"

#include <cmath>

#include "ppfc/error.hpp"
#include "scenario/units.hpp"

namespace ppfc::app {

RangefinderModel::RangefinderModel(const RangefinderConfig& config, std::uint64_t seed)
    : config_(config), beam_z_(config.direction.z()), random_(seed) {
  if (!(config_.rate > 0)) throw Error("rangefinder: rate_hz must be positive");
  if (!(beam_z_ > 0)) throw Error("rangefinder: the beam must point towards the skin");
}

double RangefinderModel::gap_of_range(double range) const {
  return range * beam_z_ + config_.offset.z();
}

bool inside(const SurfaceQuery& skin, const Eigen::Vector3d& point) {
  const SurfaceHit c = skin.closest(point);
  return behind(c, point);
}

bool SkinSide::inside(const Eigen::Vector3d& point) {
  if ((point - last_).norm() < clearance_) return inside_;
  const SurfaceHit c = skin_.closest(point);
  inside_ = behind(c, point);
  last_ = point;
  clearance_ = c.distance;
  return inside_;
}

PlannedSurfaceCompensation::PlannedSurfaceCompensation(const RangefinderConfig& config,
                                                       const RobotModel& model,
                                                       const SurfaceQuery& planned)
    : planned_(planned),
      model_(model),
      offset_(config.offset),
      beam_(config.direction),
      max_range_(config.max_range),
      kin_(model.dof()) {}

double PlannedSurfaceCompensation::planned_distance(const Eigen::Vector3d& origin,
                                                    const Eigen::Vector3d& dir) const {
  const std::optional<SurfaceHit> hit =
      planned_.ray(origin - kLookBack * dir, dir, kLookBack + max_range_);
  return hit ? hit->distance - kLookBack : std::nan("");
}

// (o_z + r_p d_z) - g_p, the planned skin's height difference along the axis
double PlannedSurfaceCompensation::correction(const Eigen::Isometry3d& tool) const {
  const Eigen::Matrix3d& R = tool.linear();
  const double range = planned_distance(tool * offset_, R * beam_);
  const double gap = planned_distance(tool.translation(), R.col(2));
  return offset_.z() + range * beam_.z() - gap;
}

double PlannedSurfaceCompensation::correction(const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model_, q, kin_);
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.linear() = kin_.R;
  tool.translation() = kin_.p;
  return correction(tool);
}

void RangefinderModel::observe(double t, double true_range, double tolerance, double correction) {
  // take every sample due by t on the sensor's own clock
  const RangefinderConfig::Readout& device = config_.readout;
  while (sample_due(t, tolerance)) {
    const double taken = sample_time(next_sample_);
    ++samples_;
    SensorReading r;
    const double range_mm = to_mm(true_range);
    const bool in_range =
        true_range >= 0 && range_mm >= device.min_range_mm && range_mm <= device.max_range_mm;
    if (in_range && !random_.bernoulli(config_.dropout_prob)) {
      double measured = range_mm + device.surface_bias_mm + device.noise_std_mm * random_.normal();
      if (device.resolution_mm > 0) {
        measured = device.resolution_mm * std::round(measured / device.resolution_mm);
      }
      // the gap at the nozzle, from the mount's geometry (and the head's correction)
      r.value = from_mm(measured * beam_z_ + device.mount_z_mm) - correction;
      r.valid = std::isfinite(r.value);
    }
    // a lost sample repeats the last valid one for hold_ms, then reads invalid
    if (r.valid) {
      last_valid_ = r;
      last_valid_time_ = taken;
    } else if (taken - last_valid_time_ <= config_.hold + 1e-12) {
      r = last_valid_;
    }
    // a faulty driver: NaN, yet flagged valid (drawn only when enabled, so
    // that scenarios without it keep their random sequence)
    if (config_.nan_prob > 0 && random_.bernoulli(config_.nan_prob)) {
      r.value = std::nan("");
      r.valid = true;
      ++nan_samples_;
    }
    if (!r.valid) ++invalid_samples_;
    pending_.push_back({taken + config_.latency, r});
    ++next_sample_;
  }
  // deliver what is due by t (at t or after, to the clock's rounding)
  while (!pending_.empty() && due(pending_.front().time, t, kDueTolerance)) {
    delivered_ = pending_.front().reading;
    pending_.pop_front();
  }
}

}  // namespace ppfc::app
