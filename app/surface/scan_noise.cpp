#include "surface/scan_noise.hpp"

#include <cmath>
#include <cstdio>

namespace ppfc::app {

double samples_per_fit(const ScanParams& scan) {
  return M_PI * scan.normal_radius_mm * scan.normal_radius_mm / (scan.spacing_mm * scan.spacing_mm);
}

// sqrt(2) sz sqrt(12 / N) / (sqrt(3) r), in degrees
double estimated_normal_noise_deg(const ScanParams& scan) {
  return std::sqrt(2.0) * scan.noise_std_mm * std::sqrt(12.0 / samples_per_fit(scan)) /
         (std::sqrt(3.0) * scan.normal_radius_mm) * 180.0 / M_PI;
}

std::string scan_noise_warning(const ScanParams& scan) {
  const double noise = estimated_normal_noise_deg(scan);
  if (!scan.enabled || !(noise > kFollowableNormalNoiseDeg)) return "";
  // the estimate falls as 1 / r^2 (N grows as r^2, L as r)
  const double radius = scan.normal_radius_mm * std::sqrt(noise / kFollowableNormalNoiseDeg);
  char text[512];
  std::snprintf(text, sizeof text,
                "scan: scan.noise_std_mm %g over scan.normal_radius_mm %g (spacing %g mm) leaves "
                "about %.1f deg of noise in the planned normals, more than the %.0f deg the "
                "controllers were seen to follow (surface/scan_noise.hpp): the print may stall "
                "or lose the path; a radius of %.2f mm or more keeps it within",
                scan.noise_std_mm, scan.normal_radius_mm, scan.spacing_mm, noise,
                kFollowableNormalNoiseDeg, std::ceil(radius * 100.0) / 100.0);
  return text;
}

}  // namespace ppfc::app
