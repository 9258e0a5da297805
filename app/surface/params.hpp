#pragma once

// The geometry's parameters, each with its default (the testbed's set-up):
// the skin, the calibration error that moves the perceived skin, the print
// pattern, the camera's scan and the patient's motion. Lengths are in the
// unit each name gives (mm), as the generators and the planner compute in
// them; the scenario (scenario/scenario.hpp) reads its skin., calibration.,
// path., scan. and patient. sections into these.

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace ppfc::app {

using Vec3 = std::array<double, 3>;

enum class SkinSource { generated, mesh };

// the skin (surface/skin.hpp)
struct SkinParams {
  SkinSource source = SkinSource::generated;
  std::string mesh;  // STL or OBJ (metres unless mesh_scale says otherwise), when source: mesh
  double mesh_scale = 1.0;
  // pose of the skin frame in the robot base frame: its z axis is "up", out of the skin
  Vec3 position_mm = {450.0, 0.0, 150.0};
  Vec3 orientation_deg = {0.0, 0.0, 0.0};  // roll pitch yaw (x, y, z), applied z y x
  // generated forearm: an elliptic cylinder along the skin frame's x axis
  double length_mm = 120.0;
  // half width and half height: an adult mid-forearm, curved enough that the
  // normals over the 800 mm^2 raster vary by more than 30 deg (the paper's)
  double semi_axis_y_mm = 35.0;  // half width
  double semi_axis_z_mm = 30.0;  // half height
  int bumps = 6;                 // smooth Gaussian bumps at seeded places
  double bump_height_mm = 1.5;
  double bump_width_mm = 8.0;
  double wound_depth_mm = 1.0;  // a shallow depression at the top centre
  double wound_radius_mm = 12.0;
  double resolution_mm = 1.0;  // mesh edge length
};

// the camera-to-robot registration's error: perceived = T * true (surface/skin.hpp)
struct CalibrationErrorParams {
  Vec3 translation_mm = {0.3, 0.2, -1.97};  // the paper's ~2 mm, mostly along the normal
  Vec3 rotation_deg = {0.3, -0.2, 0.1};
};

enum class Pattern { raster, spiral, figure_eight };

// the patterns' names in scenarios: the schema reads and writes these, and
// messages use them (pattern_name in surface/patterns.hpp)
inline const std::vector<std::pair<std::string, Pattern>>& pattern_names() {
  static const std::vector<std::pair<std::string, Pattern>> names = {
      {"raster", Pattern::raster},
      {"spiral", Pattern::spiral},
      {"figure_eight", Pattern::figure_eight}};
  return names;
}

// the print pattern on the skin (surface/patterns.hpp, surface/path_planner.hpp)
struct PathPatternParams {
  Pattern pattern = Pattern::raster;
  double area_mm2 = 800.0;                       // covered area (raster: a square of this area)
  double line_spacing_mm = 2.0;                  // raster lines, spiral turns
  double point_spacing_mm = 0.5;                 // between consecutive path points
  std::array<double, 2> centre_mm = {0.0, 0.0};  // on the skin, from the skin frame's top
};

// The camera's scan the path is planned on (surface/scan.hpp): depth
// samples of the true skin on a grid, noisy along each camera ray, and the
// surface the planner rebuilds from them. Off: the path is planned on the
// exact skin (seen through the calibration error, as always).
// how the rebuilt surface places each sample (surface/scan.hpp): onto the
// plane fitted around it, or onto a quadric over that plane
enum class ScanFit { plane, quadric };

struct ScanParams {
  bool enabled = false;
  Vec3 camera_mm = {450.0, 0.0, 550.0};  // the camera's centre, robot base frame
  double spacing_mm = 1.0;               // sample grid on the skin (skin frame x, y)
  double noise_std_mm = 0.0;             // along each camera ray
  double max_incidence_deg = 70.0;       // no samples where the view grazes the skin more
  double normal_radius_mm = 2.5;         // the planner's plane fits for normals and points
  ScanFit fit = ScanFit::plane;          // where a sample goes: onto its plane or its quadric
};

// The patient's forearm moving under the print (surface/skin_motion.hpp): a
// rigid translation of the skin, in the skin frame, from t = 0 of the run
struct PatientMotionParams {
  Vec3 drift_mm_per_min = {0.0, 0.0, 0.0};
  Vec3 breathing_amplitude_mm = {0.0, 0.0, 0.0};  // a sine of this amplitude per axis
  double breathing_period_s = 4.0;
  Vec3 tremor_rms_mm = {0.0, 0.0, 0.0};  // seeded band-limited noise, rms per axis
  std::array<double, 2> tremor_band_hz = {6.0, 12.0};
};

}  // namespace ppfc::app
