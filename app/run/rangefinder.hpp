#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <deque>

#include "common/random.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/robot_model.hpp"
#include "scenario/scenario.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app {

// The rangefinder's settings (rangefinder.*), in SI but for its readout: the
// device reports ranges in its own unit, mm, and its noise, resolution, bias
// and window are the datasheet's in that unit; the reading it delivers is SI.
struct RangefinderConfig {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();      // m, the sensor from the tip, tool frame
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // its beam, tool frame, unit
  double spot_diameter = 0.0;                            // m (0: a ray)
  double rate = 100.0;                                   // Hz
  double latency = 0.0;                                  // s
  double hold = 0.0;  // s: a lost sample repeats the last valid reading this long
  double min_range = 0.0, max_range = 0.05;  // m
  double dropout_prob = 0.0;
  double nan_prob = 0.0;  // a sample arrives as NaN, flagged valid (a faulty driver)
  // the device's readout, mm: the range window, the noise, the resolution,
  // the bias on skin, and the mount's offset along the nozzle (the head's
  // integrator adds it to the range's part along the nozzle)
  struct Readout {
    double min_range_mm = 0.0, max_range_mm = 50.0;
    double noise_std_mm = 0.005, resolution_mm = 0.001, surface_bias_mm = 0.0;
    double mount_z_mm = 0.0;
  } readout;
  // the head's correction of a mount beside the nozzle (PlannedSurfaceCompensation)
  MountCompensation compensate = MountCompensation::none;
};

// rangefinder.* as the model's settings (run/run_config.cpp, with the run's)
RangefinderConfig rangefinder_config(const RangefinderSection& section);

// whether point (the skin's rest frame) lies inside the skin
bool inside(const SurfaceQuery& skin, const Eigen::Vector3d& point);

// inside() of a point that moves, asked again and again (a sensor's window
// at each sample). The distance to the skin is 1-Lipschitz in the point, so
// a point that moved less than its last query's distance from the skin is on
// the same side of it (to change sides it would have crossed the skin): the
// last answer, without a query. A window 50 mm above the skin queries about
// once per 50 mm it moves instead of at every sample.
class SkinSide {
 public:
  explicit SkinSide(const SurfaceQuery& skin) : skin_(skin) {}
  bool inside(const Eigen::Vector3d& point);

 private:
  const SurfaceQuery& skin_;
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
  double clearance_ = 0.0;  // from last_ to the skin; 0: none yet
  bool inside_ = false;
};

// The head's compensation of a mount beside the nozzle
// (rangefinder.compensate: planned_surface). The mount's gap o_z + r d_z
// (RangefinderModel) holds on a skin flat and square to the nozzle; the head
// subtracts what the planned skin (the one the path was planned on) makes of
// the same geometry: along the beam from the sensor it lies r_p away, along
// the nozzle's axis g_p, so the correction is (o_z + r_p d_z) - g_p, the
// planned skin's height difference, along the axis, between the spot and the
// nozzle's point. The gap reported is then g_p + (r - r_p) d_z: the planned
// gap plus what the range says beyond it. The pose is the robot's belief (its
// kinematics of the angles it reads).
class PlannedSurfaceCompensation {
 public:
  // planned: the planned skin, robot base frame; kept by reference
  PlannedSurfaceCompensation(const RangefinderConfig& config, const RobotModel& model,
                             const SurfaceQuery& planned);
  // the correction (m) with the tool at this pose; NaN where the planned
  // skin is not under the spot or under the nozzle
  double correction(const Eigen::Isometry3d& tool) const;
  // ... at the pose the forward kinematics of q give
  double correction(const Eigen::Ref<const Eigen::VectorXd>& q);

 private:
  // distance from origin along dir to the planned skin (negative behind the
  // origin, within kLookBack), NaN without a hit
  double planned_distance(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) const;
  static constexpr double kLookBack = 0.05;  // m: the nozzle may be in the planned skin

  const SurfaceQuery& planned_;
  const RobotModel& model_;
  Eigen::Vector3d offset_, beam_;  // tool frame, m
  double max_range_;               // m
  Kinematics kin_;
};

// The distance sensor beside the nozzle (an Acuity AR-100 in the paper) as
// the controller sees it: sampled at rate_hz, delivered latency_ms late, with
// a bias on skin, Gaussian noise, a resolution, a range window and random
// dropouts. Out of range, dropped and no-hit samples arrive as invalid
// readings, or, within hold_ms of the last valid one, as that one again (the
// AR100's "results lock").
//
// The reading is the nozzle's gap as the head's integrator would compute it
// from the mount: with the sensor at offset o from the tip and its beam along
// d (tool frame, z along the nozzle), a range r puts the spot at o + r d, and
// on a skin that is flat and square to the nozzle there the gap is
// o_z + r d_z. Where the skin under the spot is curved or tilted, that is
// the systematic error of the mount.
class RangefinderModel {
 public:
  RangefinderModel(const RangefinderConfig& config, std::uint64_t seed);

  // feed the true range along the beam (m) at time t (s); negative means no
  // surface hit. Call at least at the sensor rate; samples are taken on the
  // sensor's clock (sample n at n / rate_hz, counted, never summed), those
  // due by t + tolerance, and delivered latency_ms after their time, at the
  // first call at or after it. The caller's clock may be a sum of steps (the
  // plant's is: MuJoCo adds its step to its time, 7e-9 s off after 600 s of
  // 1 ms steps), so every due time also allows kClockRounding * t.
  // A sample's correction (m, PlannedSurfaceCompensation) is subtracted
  // from its gap; a NaN one makes it invalid.
  void observe(double t, double true_range, double tolerance = kDueTolerance,
               double correction = 0.0);

  // whether a sample falls due by t + tolerance (observe would take it)
  bool sample_due(double t, double tolerance = kDueTolerance) const {
    return due(sample_time(next_sample_), t, tolerance);
  }
  static constexpr double kDueTolerance = 1e-12;  // s
  // s per s of the caller's clock: above a summed clock's rounding for a run
  // of hours (at most steps * ulp(t) / 2: 4e-8 s after 600 s of 1 ms steps,
  // 6e-7 allowed), far below any physics step
  static constexpr double kClockRounding = 1e-9;

  // the latest reading delivered (the gap at the nozzle, from the mount)
  const SensorReading& reading() const { return delivered_; }

  // the gap (m) that a range (m) along the beam gives, before noise and bias
  double gap_of_range(double range) const;

  int invalid_samples() const { return invalid_samples_; }
  int nan_samples() const { return nan_samples_; }
  int samples() const { return samples_; }

 private:
  struct Sample {
    double time;
    SensorReading reading;
  };
  RangefinderConfig config_;
  // the time of sample n on the sensor's clock
  double sample_time(std::int64_t n) const { return static_cast<double>(n) / config_.rate; }
  // whether time `at` has come by t + tolerance on the caller's clock
  static bool due(double at, double t, double tolerance) {
    return at <= t + tolerance + kClockRounding * std::abs(t);
  }
  double beam_z_ = 1.0;  // d_z of the unit beam direction
  Random random_;
  std::int64_t next_sample_ = 0;
  SensorReading last_valid_;
  double last_valid_time_ = -1e300;
  std::deque<Sample> pending_;  // taken, not delivered yet
  SensorReading delivered_;
  int invalid_samples_ = 0, nan_samples_ = 0, samples_ = 0;
};

}  // namespace ppfc::app
