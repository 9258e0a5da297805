// validate warns when the scan's depth noise leaves more noise in the
// planned normals than the controllers were seen to follow
// (surface/scan_noise.hpp), and names the radius that would keep it within.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "surface/scan_noise.hpp"

namespace ppfc::app {
namespace {

const std::string kNominal = std::string(PPFC_SOURCE_DIR) + "/scenarios/nominal.yaml";

// the lab's camera and grid over nominal (docs/realism.md's radius table)
std::vector<std::string> scan_keys(double noise_mm, double radius_mm) {
  return {"scan.enabled=true", "scan.camera_mm=[450, 0, 480]", "scan.spacing_mm=0.5",
          "scan.noise_std_mm=" + std::to_string(noise_mm),
          "scan.normal_radius_mm=" + std::to_string(radius_mm)};
}

// the warnings of the world validate builds that are about the normals' noise
std::vector<std::string> noise_warnings(double noise_mm, double radius_mm) {
  std::vector<std::string> out;
  for (const std::string& w :
       build_world(load_scenario(kNominal, scan_keys(noise_mm, radius_mm))).warnings) {
    if (w.find("planned normals") != std::string::npos) out.push_back(w);
  }
  return out;
}

TEST(ScanNoise, TheEstimateIsThePlaneFitsTilt) {
  // 0.3 mm at 0.5 mm spacing: N = pi r^2 / s^2 samples, sqrt(2) sz sqrt(12 / N) / (sqrt(3) r)
  ScanSection s;
  s.enabled = true;
  s.noise_std_mm = 0.3;
  s.spacing_mm = 0.5;
  for (const double r : {1.5, 2.0, 2.25, 2.5, 5.0}) {
    s.normal_radius_mm = r;
    const double n = M_PI * r * r / 0.25;
    EXPECT_NEAR(samples_per_fit(s), n, 1e-9 * n);
    EXPECT_NEAR(estimated_normal_noise_deg(s),
                std::sqrt(24.0 / n) * 0.3 / (std::sqrt(3.0) * r) * 180 / M_PI, 1e-12);
  }
  s.normal_radius_mm = 1.5;
  EXPECT_NEAR(estimated_normal_noise_deg(s), 6.09, 0.01);
  s.normal_radius_mm = 2.25;
  EXPECT_NEAR(estimated_normal_noise_deg(s), 2.71, 0.01);
  s.noise_std_mm = 0.0;
  EXPECT_EQ(estimated_normal_noise_deg(s), 0.0);
}

TEST(ScanNoise, ValidateWarnsAtOnePointFiveMillimetresAndNamesTheRadiusThatFollows) {
  // 0.3 mm of depth noise over a 1.5 mm radius: both PPFCs fail (docs/realism.md)
  const std::vector<std::string> small = noise_warnings(0.3, 1.5);
  ASSERT_EQ(small.size(), 1u);
  EXPECT_NE(small[0].find("about 6.1 deg of noise in the planned normals, more than the 3 deg"),
            std::string::npos)
      << small[0];
  EXPECT_NE(small[0].find("a radius of 2.14 mm or more keeps it within"), std::string::npos)
      << small[0];
  // 2.0 mm (3.4 deg) warns; the radius it names, 2.25 mm (both complete) and
  // the lab's 5 mm do not
  EXPECT_EQ(noise_warnings(0.3, 2.0).size(), 1u);
  EXPECT_TRUE(noise_warnings(0.3, 2.14).empty());
  EXPECT_TRUE(noise_warnings(0.3, 2.25).empty());
  EXPECT_TRUE(noise_warnings(0.3, 5.0).empty());
  // a noise-free scan at the smallest radius follows the skin itself
  EXPECT_TRUE(noise_warnings(0.0, 1.0).empty());
}

}  // namespace
}  // namespace ppfc::app
