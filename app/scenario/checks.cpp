#include "scenario/checks.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "scenario/blame.hpp"
#include "sim/joint_loop.hpp"
#include "yaml/values.hpp"

namespace ppfc::app::detail {

namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxPathPoints = 1e7;
constexpr double kMaxMeshVertices = 2e7;
constexpr double kMaxPhysicsSteps = 1e9;

// control steps fall on physics steps
void check_time_steps(const Blame& blame, const Scenario& s) {
  const double ratio = s.controller.dt_ms / s.sim.timestep_ms;
  const double n = std::round(ratio);
  if (n < 1 || std::abs(ratio - n) > 1e-9 * std::max(1.0, ratio)) {
    if (blame.pick({"controller.dt_ms", "sim.timestep_ms"}) == "controller.dt_ms") {
      blame.fail("controller.dt_ms",
                 "a multiple of sim.timestep_ms (" + num(s.sim.timestep_ms) + ")");
    }
    blame.fail("sim.timestep_ms",
               "a divisor of controller.dt_ms (" + num(s.controller.dt_ms) + ")");
  }
  require_order(blame, "controller.time_limit_ms", s.controller.time_limit_ms, "controller.dt_ms",
                s.controller.dt_ms, false, " (a solve must end within a control period)");

  // the rangefinder samples on physics steps
  const double max_rate = 1000.0 / s.sim.timestep_ms;
  if (s.rangefinder.rate_hz > max_rate * (1 + 1e-12)) {
    if (blame.pick({"rangefinder.rate_hz", "sim.timestep_ms"}) == "rangefinder.rate_hz") {
      blame.fail("rangefinder.rate_hz", "at most " + num(max_rate) +
                                            ", one sample per sim.timestep_ms (" +
                                            num(s.sim.timestep_ms) + " ms)");
    }
    blame.fail("sim.timestep_ms", "at most " + num(1000.0 / s.rangefinder.rate_hz) +
                                      ", the period of rangefinder.rate_hz (" +
                                      num(s.rangefinder.rate_hz) + " Hz)");
  }
  // the robot's joint loop runs at the physics step (sim/joint_loop.hpp)
  const double max_hz = max_joint_bandwidth_hz(s.sim.joint_damping_ratio, s.sim.timestep_ms * 1e-3);
  if (s.sim.joint_bandwidth_hz > max_hz) {
    blame.fail(blame.pick({"sim.joint_bandwidth_hz", "sim.timestep_ms", "sim.joint_damping_ratio"}),
               "a joint loop the physics step can run stably: sim.joint_bandwidth_hz at most " +
                   num(max_hz) + " Hz at sim.timestep_ms " + num(s.sim.timestep_ms) +
                   " and sim.joint_damping_ratio " + num(s.sim.joint_damping_ratio) +
                   " (the loop samples its error once per physics step)");
  }
  const double steps = s.sim.time_limit_s * 1000.0 / s.sim.timestep_ms;
  if (steps > kMaxPhysicsSteps) {
    blame.fail(blame.pick({"sim.timestep_ms", "sim.time_limit_s"}),
               "at most " + num(kMaxPhysicsSteps) + " physics steps in a run, not " + num(steps));
  }
}

void check_rangefinder(const Blame& blame, const Scenario& s) {
  const auto& r = s.rangefinder;
  require_order(blame, "rangefinder.min_range_mm", r.min_range_mm, "rangefinder.max_range_mm",
                r.max_range_mm, true, "");
  const double norm = std::sqrt(r.direction[0] * r.direction[0] + r.direction[1] * r.direction[1] +
                                r.direction[2] * r.direction[2]);
  if (!(norm > 1e-6)) blame.fail("rangefinder.direction", "a direction (not the zero vector)");
  if (!(r.direction[2] > 0)) {
    blame.fail("rangefinder.direction",
               "a beam that points towards the skin (a positive z, along the nozzle)");
  }
  // with the sensor at the nozzle tip it measures the gap itself
  if (r.offset_mm == Vec3{0.0, 0.0, 0.0} && r.direction == Vec3{0.0, 0.0, 1.0}) {
    const std::string why = " (the rangefinder must see the target gap)";
    require_order(blame, "rangefinder.min_range_mm", r.min_range_mm, "layer_height.target_mm",
                  s.layer_height.target_mm, false, why);
    require_order(blame, "layer_height.target_mm", s.layer_height.target_mm,
                  "rangefinder.max_range_mm", r.max_range_mm, true, why);
  }
}

void check_scan(const Blame& blame, const Scenario& s) {
  if (!s.scan.enabled) return;
  require_order(blame, "scan.spacing_mm", s.scan.spacing_mm, "scan.normal_radius_mm",
                s.scan.normal_radius_mm, false,
                " (a plane fit needs at least a sample's four grid neighbours)");
}

void check_patient(const Blame& blame, const Scenario& s) {
  const auto& band = s.patient.tremor_band_hz;
  if (!(band[0] < band[1])) {
    blame.fail("patient.tremor_band_hz", "the lowest frequency first, below the highest");
  }
  // the skin moves on physics steps: the band below their Nyquist rate
  const double nyquist = 500.0 / s.sim.timestep_ms;
  if (band[1] > nyquist) {
    blame.fail(blame.pick({"patient.tremor_band_hz", "sim.timestep_ms"}),
               "a tremor band below half the physics rate (" + num(nyquist) +
                   " Hz at sim.timestep_ms " + num(s.sim.timestep_ms) + ")");
  }
}

// half sizes of the pattern along the skin's x and y, and its length
struct Extent {
  double half_x;
  double half_y;
  double length;
  const char* name;
};

Extent pattern_extent(const PathSection& p) {
  switch (p.pattern) {
    case Pattern::raster: {
      const double side = std::sqrt(p.area_mm2);
      return {side / 2, side / 2, p.area_mm2 / p.line_spacing_mm + side, "raster"};
    }
    case Pattern::spiral: {
      const double r = std::sqrt(p.area_mm2 / kPi);
      return {r, r, p.area_mm2 / p.line_spacing_mm, "spiral"};
    }
    case Pattern::figure_eight:
      break;
  }
  // Gerono's lemniscate in a 2a by a box, a = sqrt(area / 2); its length is
  // below 2 pi a sqrt(2)
  const double a = std::sqrt(p.area_mm2 / 2);
  return {a, a / 2, 2 * kPi * a * std::sqrt(2.0), "figure eight"};
}

void check_path(const Blame& blame, const Scenario& s) {
  const PathSection& p = s.path;
  if (p.region != RegionKind::square || p.source == PathSource::gcode) return;  // checks_region
  const Extent e = pattern_extent(p);
  const std::string for_pattern = std::string(" for a ") + e.name;
  if (p.pattern != Pattern::figure_eight) {
    require_order(blame, "path.point_spacing_mm", p.point_spacing_mm, "path.line_spacing_mm",
                  p.line_spacing_mm, true, for_pattern);
    if (p.line_spacing_mm >= 2 * e.half_y) {
      blame.fail(blame.pick({"path.line_spacing_mm", "path.area_mm2"}),
                 "a line spacing below the " + std::string(e.name) + "'s size (" +
                     num(2 * e.half_y) + " mm for path.area_mm2 " + num(p.area_mm2) +
                     ", path.line_spacing_mm " + num(p.line_spacing_mm) + ")");
    }
  }
  const double points = e.length / p.point_spacing_mm;
  if (points > kMaxPathPoints) {
    blame.fail(blame.pick({"path.point_spacing_mm", "path.area_mm2", "path.line_spacing_mm"}),
               "at most " + num(kMaxPathPoints) + " path points, not about " + num(points));
  }

  // the pattern fits on the top of the generated forearm
  if (s.skin.source != SkinSource::generated) return;
  const SkinSection& k = s.skin;
  const bool fits = std::abs(p.centre_mm[0]) + e.half_x <= k.length_mm / 2 &&
                    std::abs(p.centre_mm[1]) + e.half_y <= k.semi_axis_y_mm;
  if (!fits) {
    blame.fail(
        blame.pick({"path.area_mm2", "path.centre_mm", "skin.length_mm", "skin.semi_axis_y_mm"}),
        "the " + std::string(e.name) + " (" + num(2 * e.half_x) + " x " + num(2 * e.half_y) +
            " mm around path.centre_mm) to fit on the skin's top (" + num(k.length_mm) + " x " +
            num(2 * k.semi_axis_y_mm) + " mm)");
  }
}

void check_generated_skin(const Blame& blame, const Scenario& s) {
  const SkinSection& k = s.skin;
  if (k.source != SkinSource::generated) return;
  const std::string why = " (a forearm mesh edge)";
  require_order(blame, "skin.resolution_mm", k.resolution_mm, "skin.semi_axis_z_mm",
                k.semi_axis_z_mm, true, why);
  require_order(blame, "skin.resolution_mm", k.resolution_mm, "skin.semi_axis_y_mm",
                k.semi_axis_y_mm, true, why);
  require_order(blame, "skin.resolution_mm", k.resolution_mm, "skin.length_mm", k.length_mm, true,
                why);
  require_order(blame, "skin.wound_depth_mm", k.wound_depth_mm, "skin.semi_axis_z_mm",
                k.semi_axis_z_mm, true, "");
  require_order(blame, "skin.bump_height_mm", k.bump_height_mm, "skin.semi_axis_z_mm",
                k.semi_axis_z_mm, true, "");

  // Ramanujan's perimeter of the ellipse
  const double a = k.semi_axis_y_mm;
  const double b = k.semi_axis_z_mm;
  const double perimeter = kPi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
  const double vertices = (k.length_mm / k.resolution_mm + 1) * (perimeter / k.resolution_mm);
  if (vertices > kMaxMeshVertices) {
    blame.fail("skin.resolution_mm",
               "at most " + num(kMaxMeshVertices) + " mesh vertices, not about " + num(vertices));
  }
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void check_files(const Blame& blame, const Scenario& s) {
  require_file(blame, "robot.urdf", s.robot.urdf, "URDF file");
  require_file(blame, "robot.mjcf", s.robot.mjcf, "MJCF file");
  if (s.skin.source != SkinSource::mesh) return;
  if (s.skin.mesh.empty()) {
    blame.fail_found("skin.mesh", "a mesh file (STL or OBJ) since skin.source is mesh", "nothing",
                     "skin.source");
  }
  const std::string ext = lower_extension(s.skin.mesh);
  if (ext != ".stl" && ext != ".obj") {
    blame.fail_found("skin.mesh", "an STL or OBJ file", quote(s.skin.mesh));
  }
  require_file(blame, "skin.mesh", s.skin.mesh, "mesh file");
}

}  // namespace

void require_file(const Blame& blame, const std::string& key, const std::string& path,
                  const std::string& what) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return;
  const bool exists = fs::exists(path, ec);
  std::string found = quote(path) + (exists ? " (not a regular file)" : " (no such file)");
  if (!blame.was_set(key)) found += ", the default, relative to the scenario's folder";
  blame.fail_found(key, "an existing " + what, found);
}

void check_scenario(const Scenario& s, const Origins& origins, const SourceMark& fallback) {
  const Blame blame(s, origins, fallback);
  check_time_steps(blame, s);
  check_rangefinder(blame, s);
  check_scan(blame, s);
  check_patient(blame, s);
  check_generated_skin(blame, s);
  check_path(blame, s);
  check_region(blame, s);
  check_files(blame, s);
  check_elasticity(blame, s);
}

}  // namespace ppfc::app::detail
