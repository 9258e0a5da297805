#pragma once

// The scenario's units in SI: the key names say mm, ms and deg (the units a
// user thinks in), the run model is SI (run/run_config.hpp builds it once
// from a scenario with these). One conversion per unit, written here only.

#include <Eigen/Core>
#include <cmath>

#include "surface/params.hpp"

namespace ppfc::app {

inline constexpr double kMetresPerMm = 1e-3;
inline constexpr double kMmPerMetre = 1e3;
inline constexpr double kSecondsPerMs = 1e-3;
inline constexpr double kSecondsPerUs = 1e-6;
inline constexpr double kRadiansPerDeg = M_PI / 180.0;

inline double from_mm(double mm) { return mm * kMetresPerMm; }
inline Eigen::Vector3d from_mm(const Eigen::Vector3d& mm) { return mm * kMetresPerMm; }
inline Eigen::Vector3d from_mm(const Vec3& mm) {
  return from_mm(Eigen::Vector3d(mm[0], mm[1], mm[2]));
}
// a device that reports in mm (the rangefinder's readout) reads a length in m so
inline double to_mm(double m) { return m * kMmPerMetre; }
inline double from_ms(double ms) { return ms * kSecondsPerMs; }
inline double from_us(double us) { return us * kSecondsPerUs; }
inline Eigen::Vector3d from_deg(const Eigen::Vector3d& deg) { return deg * kRadiansPerDeg; }

}  // namespace ppfc::app
