#pragma once

// The patient's forearm moving under the print (patient.*): a rigid
// translation of the skin, given in the skin frame and starting at t = 0 of
// the run, made of
//   - a linear drift, drift_mm_per_min * t;
//   - breathing, amplitude * sin(2 pi t / period) on each axis;
//   - tremor, seeded band-limited noise: on each axis a sum of kTremorLines
//     sines whose frequencies are drawn uniformly in the band and whose
//     phases are uniform, each of amplitude rms sqrt(2 / kTremorLines), so
//     that the axis's rms is the one asked and its spectrum lies in the band.
// The skin does not turn, so its normals never change, and a point fixed on
// the skin is at its rest place plus displacement(t). Evaluated at any time,
// without state: the physics steps, the sensor, the metrics and the renderer
// all see the same motion. docs/realism.md gives the sources of the figures.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "surface/params.hpp"

namespace ppfc::app {

class SkinMotion {
 public:
  static constexpr int kTremorLines = 48;

  // skin_rotation: the skin frame's orientation in the robot base frame
  SkinMotion(const PatientMotionParams& patient, const Eigen::Matrix3d& skin_rotation,
             std::uint64_t seed);

  // false when every part is zero: the skin stays where it is
  bool moving() const { return moving_; }

  // the skin's displacement at time t (s) from its place at t = 0, robot base frame, m
  Eigen::Vector3d displacement(double t) const;
  // the same in the skin frame
  Eigen::Vector3d displacement_in_skin_frame(double t) const;
  // a bound on the skin's speed at any time (m/s): |drift| + the breathing's
  // and every tremor line's amplitude times its angular frequency
  double speed_bound() const { return speed_bound_; }

 private:
  struct Line {
    double omega;  // rad/s
    double phase;  // rad
  };
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d drift_;      // m/s, skin frame
  Eigen::Vector3d breathing_;  // m, skin frame
  double breathing_omega_ = 0.0;
  Eigen::Vector3d tremor_amplitude_;  // m per line, skin frame
  std::array<std::vector<Line>, 3> tremor_;
  bool moving_ = false;
  double speed_bound_ = 0.0;
};

}  // namespace ppfc::app
