// The table of scenario keys. Adding a key to scenario.hpp means adding one
// line here; parsing, overrides, the dump and the help listing follow.

#include "scenario/schema.hpp"

#include <algorithm>

namespace ppfc::app::detail {

namespace {

using S = Scenario;

std::vector<Key> make_schema() {
  using RS = RobotSection;
  using SK = SkinSection;
  using CS = CalibrationSection;
  using PS = PathSection;
  using CT = ControllerSection;
  using LH = LayerHeightSection;
  using CK = ClikSection;
  using SC = ScanSection;
  using PA = PatientSection;
  using RF = RangefinderSection;
  using SM = SimSection;
  using EX = ExtruderSection;
  using RE = RobotErrorSection;
  using EN = EncoderSection;
  using EL = ElasticitySection;
  const IntBound at_least_one{1, 1000000};
  std::vector<Key> keys = {
      // top level
      text("name", field(&S::name), TextRule::name, "run name (default: the file's stem)"),
      seed_key("seed", field(&S::seed), "seed of every random choice (bumps, noise, dropouts)"),

      // robot
      file_name("robot.urdf", field(&S::robot, &RS::urdf), "URDF of the arm with the print head"),
      file_name("robot.mjcf", field(&S::robot, &RS::mjcf), "MuJoCo scene of the arm"),
      text("robot.base_link", field(&S::robot, &RS::base_link), TextRule::identifier,
           "base link of the kinematic chain"),
      text("robot.tool_link", field(&S::robot, &RS::tool_link), TextRule::identifier,
           "nozzle tip link"),
      number_list("robot.initial_q", field(&S::robot, &RS::initial_q), any_number(), "rad",
                  "joint angles at the start, one per joint of the URDF's chain"),
      real("robot.position_margin_rad", field(&S::robot, &RS::position_margin_rad),
           within(0.0, 0.5), "rad", "margin inside the joint limits"),

      // skin
      choice("skin.source", field(&S::skin, &SK::source),
             {{"generated", SkinSource::generated}, {"mesh", SkinSource::mesh}},
             "generated forearm or a mesh file"),
      file_name("skin.mesh", field(&S::skin, &SK::mesh), "STL or OBJ, when skin.source is mesh"),
      real("skin.mesh_scale", field(&S::skin, &SK::mesh_scale), positive(), "m/unit",
           "mesh units to metres"),
      reals("skin.position_mm", field(&S::skin, &SK::position_mm), any_number(), "mm",
            "skin frame origin in the robot base frame"),
      reals("skin.orientation_deg", field(&S::skin, &SK::orientation_deg), within(-360, 360), "deg",
            "skin frame roll, pitch, yaw (applied z y x)"),
      real("skin.length_mm", field(&S::skin, &SK::length_mm), positive(), "mm",
           "forearm length along the skin x axis"),
      real("skin.semi_axis_y_mm", field(&S::skin, &SK::semi_axis_y_mm), positive(), "mm",
           "forearm half width"),
      real("skin.semi_axis_z_mm", field(&S::skin, &SK::semi_axis_z_mm), positive(), "mm",
           "forearm half height"),
      integer("skin.bumps", field(&S::skin, &SK::bumps), IntBound{0, 10000},
              "number of Gaussian bumps at seeded places"),
      real("skin.bump_height_mm", field(&S::skin, &SK::bump_height_mm), non_negative(), "mm",
           "bump height"),
      real("skin.bump_width_mm", field(&S::skin, &SK::bump_width_mm), positive(), "mm",
           "bump width (standard deviation)"),
      real("skin.wound_depth_mm", field(&S::skin, &SK::wound_depth_mm), non_negative(), "mm",
           "depth of the depression at the top centre"),
      real("skin.wound_radius_mm", field(&S::skin, &SK::wound_radius_mm), non_negative(), "mm",
           "radius of the depression"),
      real("skin.resolution_mm", field(&S::skin, &SK::resolution_mm), positive(), "mm",
           "mesh edge length"),

      // calibration error between camera and robot
      reals("calibration.translation_mm", field(&S::calibration, &CS::translation_mm), any_number(),
            "mm", "registration translation error"),
      reals("calibration.rotation_deg", field(&S::calibration, &CS::rotation_deg),
            within(-180, 180), "deg", "registration rotation error (roll, pitch, yaw)"),
      flag("calibration.absorbs_robot_errors", field(&S::calibration, &CS::absorbs_robot_errors),
           "the registration was made with this robot: its own kinematic errors where the "
           "approach starts are in it (false: they add to the error above)"),

      // the camera's scan the path is planned on (surface/scan.hpp)
      flag("scan.enabled", field(&S::scan, &SC::enabled),
           "plan on a surface rebuilt from a simulated depth scan (false: on the exact skin)"),
      reals("scan.camera_mm", field(&S::scan, &SC::camera_mm), any_number(), "mm",
            "the depth camera's centre, robot base frame"),
      real("scan.spacing_mm", field(&S::scan, &SC::spacing_mm), positive(), "mm",
           "grid of depth samples on the skin (skin frame x, y)"),
      real("scan.noise_std_mm", field(&S::scan, &SC::noise_std_mm), non_negative(), "mm",
           "depth noise along each camera ray"),
      real("scan.max_incidence_deg", field(&S::scan, &SC::max_incidence_deg), within(0.0, 90.0),
           "deg", "no sample where the camera ray meets the skin further from its normal"),
      real("scan.normal_radius_mm", field(&S::scan, &SC::normal_radius_mm), positive(), "mm",
           "radius of the planner's plane fits (normals and smoothed points)"),
      choice("scan.fit", field(&S::scan, &SC::fit),
             {{"plane", ScanFit::plane}, {"quadric", ScanFit::quadric}},
             "each sample moved onto the plane fitted within normal_radius_mm, or onto a "
             "quadric over that plane (no bias where the skin curves)"),

      // the patient's forearm moving under the print (surface/skin_motion.hpp)
      reals("patient.drift_mm_per_min", field(&S::patient, &PA::drift_mm_per_min), any_number(),
            "mm/min", "linear drift from t = 0, skin frame"),
      reals("patient.breathing_amplitude_mm", field(&S::patient, &PA::breathing_amplitude_mm),
            any_number(), "mm", "amplitude of the breathing sine, skin frame"),
      real("patient.breathing_period_s", field(&S::patient, &PA::breathing_period_s), positive(),
           "s", "breathing period"),
      axes("patient.tremor_rms_mm", field(&S::patient, &PA::tremor_rms_mm), non_negative(), "mm",
           "rms of the band-limited tremor along each skin axis"),
      reals("patient.tremor_band_hz", field(&S::patient, &PA::tremor_band_hz), positive(), "Hz",
            "the tremor's frequency band, lowest and highest"),

      // path on the skin
      choice("path.pattern", field(&S::path, &PS::pattern), pattern_names(),
             "shape of the printed path"),
      real("path.area_mm2", field(&S::path, &PS::area_mm2), positive(), "mm^2",
           "covered area (raster: a square of this area)"),
      real("path.line_spacing_mm", field(&S::path, &PS::line_spacing_mm), positive(), "mm",
           "distance between raster lines or spiral turns"),
      real("path.point_spacing_mm", field(&S::path, &PS::point_spacing_mm), positive(), "mm",
           "distance between consecutive path points"),
      real("path.speed_mm_s", field(&S::path, &PS::speed_mm_s), positive(), "mm/s",
           "desired path speed pdot_d"),
      reals("path.centre_mm", field(&S::path, &PS::centre_mm), any_number(), "mm",
            "pattern centre on the skin, from the top of the skin frame"),
      real("path.approach_clearance_mm", field(&S::path, &PS::approach_clearance_mm),
           non_negative(), "mm", "the tool comes down from this far above point 0"),

      // controller (Table I)
      choice("controller.kind", field(&S::controller, &CT::kind),
             {{"ppfc", ControllerKind::ppfc}, {"clik", ControllerKind::clik}},
             "the paper's PPFC, or closed-loop inverse kinematics (the baseline)"),
      integer("controller.horizon", field(&S::controller, &CT::horizon), IntBound{1, 1000},
              "prediction horizon h_p"),
      real("controller.dt_ms", field(&S::controller, &CT::dt_ms), positive(), "ms",
           "control period"),
      real("controller.k_u", field(&S::controller, &CT::k_u), positive(), "",
           "weight of the joint accelerations"),
      real("controller.k_du", field(&S::controller, &CT::k_du), non_negative(), "",
           "weight of the acceleration changes"),
      real("controller.k_qd", field(&S::controller, &CT::k_qd), non_negative(), "",
           "weight of the joint velocities"),
      real("controller.k_d", field(&S::controller, &CT::k_d), non_negative(), "",
           "weight of the distance to the path"),
      real("controller.k_a", field(&S::controller, &CT::k_a), non_negative(), "",
           "weight of the normal alignment"),
      real("controller.k_v", field(&S::controller, &CT::k_v), non_negative(), "",
           "weight of the path speed error"),
      integer("controller.max_outer_iterations", field(&S::controller, &CT::max_outer_iterations),
              at_least_one, "outer iterations of Algorithm 2"),
      integer("controller.max_sqp_iterations", field(&S::controller, &CT::max_sqp_iterations),
              at_least_one, "SQP iterations per solve"),
      flag("controller.segments_each_step", field(&S::controller, &CT::segments_each_step),
           "Algorithm 2 moves to a new segment sequence as soon as an SQP step changes it "
           "(false: each inner problem solved to the end, as the paper lists it)"),
      real("controller.time_limit_ms", field(&S::controller, &CT::time_limit_ms), positive(), "ms",
           "solver time limit per control step"),
      flag("controller.enforce_time_limit", field(&S::controller, &CT::enforce_time_limit),
           "cut solves at time_limit_ms (wall clock: results then depend on the machine)"),
      choice("controller.solve_mode", field(&S::controller, &CT::solve_mode),
             {{"converged", SolveMode::converged},
              {"rti", SolveMode::rti},
              {"deadline", SolveMode::deadline}},
             "Algorithm 2 to its tolerances, one real-time iteration prepared before the "
             "measurement, or iterations until deadline_us (wall clock)"),
      real("controller.deadline_us", field(&S::controller, &CT::deadline_us), positive(), "us",
           "solve_mode deadline: a solve returns its last accepted iterate by then"),
      integer("controller.realtime_qp_iterations",
              field(&S::controller, &CT::realtime_qp_iterations), at_least_one,
              "solve_mode rti and deadline: the bound on a QP's active-set iterations (a step "
              "whose QP hits it falls back)"),
      choice("controller.integration", field(&S::controller, &CT::integration),
             {{"measured_velocity", IntegrationBase::measured_velocity},
              {"previous_command", IntegrationBase::previous_command}},
             "velocity (b) integrates the acceleration from"),
      choice("controller.previous_input", field(&S::controller, &CT::previous_input),
             {{"applied", PreviousInput::applied},
              {"optimizer", PreviousInput::optimizer},
              {"commanded", PreviousInput::commanded}},
             "u_0 of the next OCP: the acceleration (b)-(c) applied, the optimiser's u_1, or "
             "the whole command's"),
      // PPFC+ (docs/controllers.md)
      choice("controller.projection", field(&S::controller, &CT::projection),
             {{"joint", Projection::joint}, {"task", Projection::task}},
             "(c) removes the motion along n in joint space (the paper) or only the tool's "
             "velocity along n"),
      choice("controller.alignment", field(&S::controller, &CT::alignment),
             {{"predicted", AlignmentNormal::predicted}, {"reference", AlignmentNormal::reference}},
             "(12)'s n_dt at the predicted position (the paper) or at the stage's reference "
             "progress"),
      real("controller.terminal_weight", field(&S::controller, &CT::terminal_weight),
           non_negative(), "", "the last stage's cost counts this many times (1: the paper)"),

      // the baseline, when controller.kind is clik
      real("clik.k_p", field(&S::clik, &CK::k_p), non_negative(), "1/s",
           "position gain of the baseline"),
      real("clik.k_r", field(&S::clik, &CK::k_r), non_negative(), "1/s",
           "axis gain of the baseline"),
      real("clik.k_c", field(&S::clik, &CK::k_c), non_negative(), "1/s",
           "joint centring in the baseline's null space"),
      real("clik.max_lag_mm", field(&S::clik, &CK::max_lag_mm), positive(), "mm",
           "the baseline's reference waits while the tool trails it by more"),

      // layer height controller (22)
      real("layer_height.target_mm", field(&S::layer_height, &LH::target_mm), positive(), "mm",
           "desired nozzle-to-skin gap h_d"),
      real("layer_height.gain", field(&S::layer_height, &LH::gain), non_negative(), "1/s",
           "gain k_lh"),
      real("layer_height.max_speed_mm_s", field(&S::layer_height, &LH::max_speed_mm_s), positive(),
           "mm/s", "limit of the correction speed"),

      // rangefinder on the print head
      reals("rangefinder.offset_mm", field(&S::rangefinder, &RF::offset_mm), any_number(), "mm",
            "sensor site from the nozzle tip, tool frame (z along the nozzle, towards the skin)"),
      reals("rangefinder.direction", field(&S::rangefinder, &RF::direction), any_number(), "",
            "the beam's direction, tool frame (normalised; [0, 0, 1]: along the nozzle)"),
      choice("rangefinder.compensate", field(&S::rangefinder, &RF::compensate),
             {{"none", MountCompensation::none},
              {"planned_surface", MountCompensation::planned_surface}},
             "the head corrects the gap by the planned skin's height difference between the "
             "spot and the nozzle's point, along the beam (none: the mount's geometry only)"),
      real("rangefinder.spot_diameter_mm", field(&S::rangefinder, &RF::spot_diameter_mm),
           non_negative(), "mm", "the reading averages the range over this spot (0: one ray)"),
      real("rangefinder.surface_bias_mm", field(&S::rangefinder, &RF::surface_bias_mm),
           any_number(), "mm", "bias of every range on skin (light entering the surface)"),
      real("rangefinder.hold_ms", field(&S::rangefinder, &RF::hold_ms), non_negative(), "ms",
           "a lost sample repeats the last valid reading this long, then reads invalid"),
      real("rangefinder.noise_std_mm", field(&S::rangefinder, &RF::noise_std_mm), non_negative(),
           "mm", "standard deviation of the noise"),
      real("rangefinder.resolution_mm", field(&S::rangefinder, &RF::resolution_mm), non_negative(),
           "mm", "quantisation step (0: none)"),
      real("rangefinder.rate_hz", field(&S::rangefinder, &RF::rate_hz), positive(), "Hz",
           "sample rate"),
      real("rangefinder.latency_ms", field(&S::rangefinder, &RF::latency_ms), non_negative(), "ms",
           "delay of each sample"),
      real("rangefinder.min_range_mm", field(&S::rangefinder, &RF::min_range_mm), non_negative(),
           "mm", "shortest measurable distance"),
      real("rangefinder.max_range_mm", field(&S::rangefinder, &RF::max_range_mm), positive(), "mm",
           "longest measurable distance"),
      real("rangefinder.dropout_prob", field(&S::rangefinder, &RF::dropout_prob), probability(), "",
           "probability that a sample is lost"),
      real("rangefinder.nan_prob", field(&S::rangefinder, &RF::nan_prob), probability(), "",
           "probability that a sample arrives as NaN flagged valid (a faulty driver)"),

      // physics
      real("sim.timestep_ms", field(&S::sim, &SM::timestep_ms), positive(), "ms",
           "physics time step"),
      real("sim.time_limit_s", field(&S::sim, &SM::time_limit_s), positive(), "s",
           "the run stops after this long"),
      real("sim.max_path_deviation_mm", field(&S::sim, &SM::max_path_deviation_mm), positive(),
           "mm", "stop as lost_path when this far from the path for max_path_deviation_s"),
      real("sim.max_path_deviation_s", field(&S::sim, &SM::max_path_deviation_s), non_negative(),
           "s", "how long the tool may stay beyond max_path_deviation_mm"),
      real("sim.max_gap_deviation_mm", field(&S::sim, &SM::max_gap_deviation_mm), positive(), "mm",
           "stop as lost_path when this far from the path along its normal for "
           "max_path_deviation_s"),
      real("sim.max_gap_error_mm", field(&S::sim, &SM::max_gap_error_mm), positive(), "mm",
           "stop as gap_lost when the true gap is this far from h_d for max_gap_error_s"),
      real("sim.max_gap_error_s", field(&S::sim, &SM::max_gap_error_s), non_negative(), "s",
           "how long the true gap may stay beyond max_gap_error_mm, or the nozzle in the skin "
           "(nozzle_in_skin)"),
      real("sim.min_path_coverage", field(&S::sim, &SM::min_path_coverage), probability(), "",
           "a path's end reached with less of it printed (path_coverage) is not_printed"),
      choice("sim.plant", field(&S::sim, &SM::plant),
             {{"mujoco", PlantKind::mujoco}, {"kinematic", PlantKind::kinematic}},
             "MuJoCo's Panda, or joints that follow the commands exactly"),
      flag("sim.friction", field(&S::sim, &SM::friction), "joint friction in the plant"),
      real("sim.joint_bandwidth_hz", field(&S::sim, &SM::joint_bandwidth_hz), positive(), "Hz",
           "bandwidth of the robot's joint velocity tracking loop"),
      real("sim.joint_damping_ratio", field(&S::sim, &SM::joint_damping_ratio), positive(), "",
           "damping ratio of that loop"),
      real("sim.friction_compensation", field(&S::sim, &SM::friction_compensation), probability(),
           "", "fraction of the joint friction the robot's loop compensates"),
      real("sim.command_latency_ms", field(&S::sim, &SM::command_latency_ms), within(0.0, 5.0),
           "ms", "delay from a command sample's sending to the robot acting on it"),

      // the plant's own kinematics and payload against the URDF (sim/robot_errors.hpp)
      numbers_or_none("robot_error.joint_offset_rad", field(&S::robot_error, &RE::joint_offset_rad),
                      any_number(), "rad",
                      "added to the plant's joint zeros: the controller reads the plant's angle "
                      "minus this, one per joint"),
      vectors("robot_error.link_offset_mm", field(&S::robot_error, &RE::link_offset_mm),
              any_number(), "mm",
              "per joint, its frame's translation in the frame of the joint before it"),
      vectors("robot_error.link_rotation_deg", field(&S::robot_error, &RE::link_rotation_deg),
              within(-180, 180), "deg", "per joint, its frame's turn (roll, pitch, yaw; z y x)"),
      real("robot_error.joint_offset_std_rad", field(&S::robot_error, &RE::joint_offset_std_rad),
           non_negative(), "rad", "seeded draws added to each joint offset"),
      real("robot_error.link_offset_std_mm", field(&S::robot_error, &RE::link_offset_std_mm),
           non_negative(), "mm", "seeded draws added to each component of the link offsets"),
      real("robot_error.link_rotation_std_deg", field(&S::robot_error, &RE::link_rotation_std_deg),
           non_negative(), "deg", "seeded draws added to each component of the link rotations"),
      real("robot_error.payload_mass_kg", field(&S::robot_error, &RE::payload_mass_kg),
           non_negative(), "kg",
           "a mass on the print head that the joint loop's computed torque leaves out"),
      reals("robot_error.payload_com_mm", field(&S::robot_error, &RE::payload_com_mm), any_number(),
            "mm", "where that mass sits, in the flange frame"),

      // the angles the controller reads (run/encoders.hpp)
      real("encoder.resolution_rad", field(&S::encoder, &EN::resolution_rad), non_negative(), "rad",
           "quantisation of the angles the controller reads (0: none)"),
      real("encoder.noise_std_rad", field(&S::encoder, &EN::noise_std_rad), non_negative(), "rad",
           "seeded noise on them"),

      // series-elastic joints (sim/scene.hpp)
      per_joint("elasticity.stiffness_nm_rad", field(&S::elasticity, &EL::stiffness_nm_rad),
                non_negative(), "Nm/rad",
                "the spring between each joint's motor and link side (0: rigid)"),
      per_joint("elasticity.damping_nms_rad", field(&S::elasticity, &EL::damping_nms_rad),
                non_negative(), "Nm s/rad", "the damper beside it"),
      per_joint("elasticity.motor_inertia_kgm2", field(&S::elasticity, &EL::motor_inertia_kgm2),
                non_negative(), "kg m^2",
                "the motor side's inertia through the gear ([]: the scene's armature)"),
      choice("elasticity.measured", field(&S::elasticity, &EL::measured),
             {{"motor", MeasuredSide::motor}, {"link", MeasuredSide::link}},
             "the side of each joint the controller reads"),

      // the print head's flow (metrics only: the bead's volume per mm)
      choice("extruder.mode", field(&S::extruder, &EX::mode),
             {{"constant_flow", ExtruderMode::constant_flow},
              {"speed_proportional", ExtruderMode::speed_proportional}},
             "constant flow (the paper's head: constant pressure), or flow following the "
             "measured tool speed"),
      real("extruder.bead_width_mm", field(&S::extruder, &EX::bead_width_mm), positive(), "mm",
           "bead width; with layer_height.target_mm the nominal cross-section"),
      real("extruder.response_ms", field(&S::extruder, &EX::response_ms), non_negative(), "ms",
           "speed_proportional: time constant of the flow's lag behind the measured speed"),
  };
  // the print region's keys after the path's own (schema_region.cpp)
  const auto after = std::find_if(keys.begin(), keys.end(), [](const Key& k) {
    return k.path == "path.approach_clearance_mm";
  });
  const std::vector<Key> region = region_keys();
  keys.insert(after + 1, region.begin(), region.end());
  const std::vector<Key> layers = layer_keys();
  keys.insert(keys.end(), layers.begin(), layers.end());
  return keys;
}

}  // namespace

const std::vector<Key>& schema() {
  static const std::vector<Key> keys = make_schema();
  return keys;
}

const Key* find_key(const std::string& path) {
  for (const Key& k : schema()) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

const std::vector<std::string>& section_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Key& k : schema()) {
      const std::size_t dot = k.path.find('.');
      if (dot == std::string::npos) continue;
      const std::string section = k.path.substr(0, dot);
      if (std::find(out.begin(), out.end(), section) == out.end()) out.push_back(section);
    }
    return out;
  }();
  return names;
}

bool is_section(const std::string& name) {
  const auto& names = section_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace ppfc::app::detail
