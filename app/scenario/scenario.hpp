#pragma once

// A testbed scenario: everything one closed-loop run depends on, as read
// from YAML (scenarios/*.yaml). Units are the ones in the key names (mm, deg,
// ms, Hz); the run model converts them to SI once (run/run_config.hpp).
// Defaults are the paper's set-up; the geometry's sections are its own
// parameter types (surface/params.hpp), with their defaults.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ppfc/clik_controller.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/path_following_controller.hpp"
#include "surface/params.hpp"

namespace ppfc::app {

// The controller's settings take their defaults from the controller
// library's own structs (Table I, the solver's caps), converted to the
// scenario's units: there is one source for each value.
namespace defaults {
inline constexpr OcpConfig kOcp{};
inline constexpr SolverOptions kSolver{};
inline constexpr ControllerConfig kController{};
inline constexpr LayerHeightGains kLayerHeight{};
inline constexpr ClikGains kClik{};
}  // namespace defaults

struct RobotSection {
  std::string urdf = "../assets/panda/panda_printhead.urdf";  // relative to the scenario file
  std::string mjcf = "../scenes/panda_printhead.xml";
  std::string base_link = "panda_link0";
  std::string tool_link = "panda_tool";
  // where the arm starts; the approach moves the tool from here to the path
  std::vector<double> initial_q = {0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398};
  double position_margin_rad = 1e-3;  // inside the joint limits (Franka keeps 1e-3)
};

using SkinSection = SkinParams;

struct CalibrationSection : CalibrationErrorParams {
  // The camera-to-robot registration was made with this robot, over the
  // print: its kinematic errors (robot_error.*, a joint's sag under gravity)
  // where the approach starts are in the registration, and only their change
  // across the print is left (false: they add to the error above)
  bool absorbs_robot_errors = true;
};

// What is printed (app/toolpath, docs/usage.md): today's pattern around
// path.centre_mm, or a region on the skin filled with an infill in pieces
// with travel between them; or the moves of a slicer's G-code file.
enum class RegionKind { square, wound, outline };
enum class InfillKind { zigzag, contour, contour_zigzag };
enum class PathSource { pattern, gcode };

// the pattern, and how it is printed
struct PathSection : PathPatternParams {
  double speed_mm_s = defaults::kOcp.gains.pd_dot * 1e3;  // pdot_d
  double approach_clearance_mm = 10.0;  // the tool comes down from this far above point 0
  // square: path.pattern over path.area_mm2, as it always was; wound: the
  // skin deeper than wound_threshold_mm below a smooth fit of the skin
  // around it, found on what the planner sees; outline: a closed polygon
  // drawn in the skin frame's x-y (CSV x_mm,y_mm)
  RegionKind region = RegionKind::square;
  double wound_threshold_mm = 0.3;
  // the wound finder on a scan (scan.enabled) only: its grid's spacing (the
  // finest; never finer than the scan's facets) and the length its heights
  // are smoothed over (0: as read); the exact skin's search keeps its own
  double wound_grid_mm = 0.5;
  double wound_smoothing_mm = 0.0;
  std::string outline_file;
  // the region's infill, line_spacing_mm apart along the skin, the outermost
  // line half a bead (extruder.bead_width_mm) inside the edge
  InfillKind infill = InfillKind::contour_zigzag;
  int perimeters = 1;             // contour_zigzag: loops before the zigzag
  double infill_angle_deg = 0.0;  // the zigzag's lines from the skin frame's x axis
  // gcode: the extruding moves of gcode_file's first layer, its X0 Y0 at
  // gcode_origin_mm (empty: centre_mm), wrapped down the skin frame's z
  PathSource source = PathSource::pattern;
  std::string gcode_file;
  std::vector<double> gcode_origin_mm;
  bool gcode_feed_rate = false;  // each piece's speed from the file's F (else speed_mm_s)
  // between pieces the extruder stops and the nozzle lifts this far along the
  // normal, moves, and comes down again
  double travel_clearance_mm = 3.0;
  double min_piece_length_mm = 2.0;  // shorter pieces are merged into a neighbour or dropped
};

// which controller prints: the paper's PPFC, or the classical baseline
enum class ControllerKind { ppfc, clik };

struct ControllerSection {  // Table I
  ControllerKind kind = ControllerKind::ppfc;
  int horizon = defaults::kOcp.horizon;
  double dt_ms = defaults::kOcp.dt * 1e3;
  double k_u = defaults::kOcp.gains.k_u;
  double k_du = defaults::kOcp.gains.k_du;
  double k_qd = defaults::kOcp.gains.k_qd;
  double k_d = defaults::kOcp.gains.k_d;
  double k_a = defaults::kOcp.gains.k_a;
  double k_v = defaults::kOcp.gains.k_v;
  int max_outer_iterations = defaults::kSolver.max_outer_iterations;
  int max_sqp_iterations = defaults::kSolver.max_sqp_iterations;
  // Algorithm 2 re-poses its inner problem as soon as an SQP step changes
  // the segment sequence (false: the paper's listing, docs/paper-notes.md)
  bool segments_each_step = defaults::kSolver.segments_each_step;
  double time_limit_ms = defaults::kSolver.time_limit_s * 1e3;
  // Cut a solve at time_limit_ms as on the robot. Off in the testbed by
  // default: a wall-clock cut depends on the machine's load, and a scenario
  // with its seed must always give the same metrics. The iteration caps
  // bound the work either way; solves slower than time_limit_ms are counted.
  bool enforce_time_limit = false;
  // how much of Algorithm 2 a step runs (docs/controllers.md, "Solve modes"):
  // converged (the paper's), rti (one real-time iteration, prepared before
  // the measurement) or deadline (iterations until deadline_us); rti and
  // deadline bound each QP by realtime_qp_iterations. deadline cuts by the
  // wall clock, so its results depend on the machine.
  SolveMode solve_mode = defaults::kSolver.mode;
  double deadline_us = defaults::kSolver.deadline_s * 1e6;
  int realtime_qp_iterations = defaults::kSolver.realtime_qp_iterations;
  // the choices the paper leaves open (docs/closed-loop.md): what (b)
  // integrates from, and the u_0 of the next OCP
  IntegrationBase integration = defaults::kController.integration;
  PreviousInput previous_input = defaults::kController.previous_input;
  // PPFC+ (docs/controllers.md); the defaults are the paper's
  Projection projection = defaults::kController.projection;
  AlignmentNormal alignment = defaults::kOcp.alignment;
  double terminal_weight = defaults::kOcp.terminal_weight;
};

// the baseline's gains (ppfc/clik_controller.hpp), when controller.kind is clik
struct ClikSection {
  double k_p = defaults::kClik.k_p;  // 1/s
  double k_r = defaults::kClik.k_r;  // 1/s
  double k_c = defaults::kClik.k_c;  // 1/s
  double max_lag_mm = defaults::kClik.max_lag * 1e3;
};

struct LayerHeightSection {                                // (22)
  double target_mm = defaults::kLayerHeight.target * 1e3;  // h_d
  double gain = defaults::kLayerHeight.gain;               // k_lh, 1/s
  double max_speed_mm_s = defaults::kLayerHeight.max_speed * 1e3;
};

using ScanSection = ScanParams;

using PatientSection = PatientMotionParams;

// what the print head does with a reading before the controller gets it
// (run/rangefinder.hpp): none, the mount's geometry only; planned_surface,
// also the planned skin's height difference between the spot and the
// nozzle's point, along the beam
enum class MountCompensation { none, planned_surface };

struct RangefinderSection {
  Vec3 offset_mm = {0.0, 0.0, 0.0};  // sensor site from the nozzle tip, tool frame
  Vec3 direction = {0.0, 0.0, 1.0};  // its beam, tool frame (normalised): [0, 0, 1] parallel
  MountCompensation compensate = MountCompensation::none;
  double spot_diameter_mm = 0.0;  // the reading averages the range over this spot (0: a ray)
  double surface_bias_mm = 0.0;   // added to every range (light entering the skin)
  double hold_ms = 0.0;  // a lost sample repeats the last valid reading this long, then invalid
  double noise_std_mm = 0.005;
  double resolution_mm = 0.001;
  double rate_hz = 100.0;
  double latency_ms = 0.0;
  double min_range_mm = 0.0;
  double max_range_mm = 50.0;
  double dropout_prob = 0.0;
  double nan_prob = 0.0;  // a sample arrives as NaN, flagged valid (a faulty driver)
};

// The plant's own kinematics and payload against the controller's URDF
// (sim/robot_errors.hpp): on a real Panda no two robots match the datasheet.
// The controller, the approach, the robot-view metrics and the calibration
// keep the nominal URDF; the plant and the truth metrics carry the errors.
struct RobotErrorSection {
  // added to the plant's joint zeros: the controller reads the plant's angle
  // minus this, one per joint ([]: none)
  std::vector<double> joint_offset_rad;
  // per joint, its frame's translation (mm, in the frame of the joint before
  // it) and turn (deg, roll pitch yaw applied z y x) against the URDF ([]: none)
  std::vector<Vec3> link_offset_mm;
  std::vector<Vec3> link_rotation_deg;
  // seeded draws, per joint and component, added to the values above
  double joint_offset_std_rad = 0.0;
  double link_offset_std_mm = 0.0;
  double link_rotation_std_deg = 0.0;
  // a mass the robot's model does not know, carried by the print head at
  // payload_com_mm in the flange frame: the joint loop's computed torque
  // leaves it out
  double payload_mass_kg = 0.0;
  Vec3 payload_com_mm = {0.0, 0.0, 50.0};
};

// The angles the controller reads (run/encoders.hpp): quantised and noisy,
// each physics step; the velocity is their 1 kHz difference, as libfranka's
// dq is the measured angle's time derivative
struct EncoderSection {
  double resolution_rad = 0.0;  // 0: exact
  double noise_std_rad = 0.0;
};

// Series-elastic joints (sim/scene.hpp): a motor side and a link side per
// axis, joined by a spring and a damper, the joint loop on the motor side
enum class MeasuredSide { motor, link };

struct ElasticitySection {
  // one number for every joint, or one per joint; 0: rigid
  std::vector<double> stiffness_nm_rad = {0.0};
  std::vector<double> damping_nms_rad = {0.0};
  // the motor side's inertia through the gear ([]: the scene's armature)
  std::vector<double> motor_inertia_kgm2;
  MeasuredSide measured = MeasuredSide::motor;  // the side the controller reads
};

enum class PlantKind {
  mujoco,     // MuJoCo's rigid-body Panda behind the joint velocity interface
  kinematic,  // joints that follow the interface's samples exactly (model (1) as the plant)
};

struct SimSection {
  double timestep_ms = 1.0;  // physics, and the joint velocity interface's sample period
  double time_limit_s = 600.0;
  // the run stops as lost_path when the tool stays farther than this from
  // the path it should print for longer than max_path_deviation_s
  double max_path_deviation_mm = 2.0;
  double max_path_deviation_s = 0.2;
  // ... or farther than this along the path's normal (a nozzle flying off
  // the skin, or into it), judged apart: a gap held off its target by a
  // misreading sensor is the layer-height controller's, not a lost path
  double max_gap_deviation_mm = 10.0;
  // the print is not a print when the true gap under the nozzle (on the
  // skin as it is, not as the robot sees it) stays beyond h_d +-
  // max_gap_error_mm, or below zero (the nozzle in the skin), for longer
  // than max_gap_error_s (gap_lost, nozzle_in_skin), or when the path's end
  // is reached with less than min_path_coverage of it printed (not_printed)
  double max_gap_error_mm = 0.8;
  double max_gap_error_s = 0.2;
  double min_path_coverage = 0.7;
  PlantKind plant = PlantKind::mujoco;
  bool friction = true;  // Gaz et al.'s joint friction in the plant
  // the robot's joint velocity interface (sim/joint_controller.hpp): a
  // computed-torque loop whose error dynamics have this bandwidth and
  // damping ratio, compensating this fraction of the joint friction, fed by
  // 1 kHz samples that reach it this long after they were sent
  double joint_bandwidth_hz = 10.0;
  double joint_damping_ratio = 1.0;
  double friction_compensation = 0.8;
  double command_latency_ms = 0.0;
};

// the print head's flow (docs/usage.md, "Metrics", bead_volume_cv): the paper's head
// keeps its pressure, so the flow is constant and the bead thickens where the
// tool slows down; a speed-proportional head follows the measured tool speed
enum class ExtruderMode { constant_flow, speed_proportional };

// A print in layers (app/deposit, run/print_sequence.hpp): the region's
// plan printed layers.count times one on the other (fill: none), or the
// wound's volume sliced from the intact skin's surface down and each layer
// printed where the wound is still deeper than half a layer (fill: flush).
// count 1 and fill none: one layer on the skin, as always. The bead becomes
// part of the world when layers are on: the rangefinder, the true gap and
// the nozzle's contacts see skin plus the layers laid before.
enum class LayerFill { none, flush };
struct LayersSection {
  int count = 1;  // fill none: the layers printed; flush: not used (the depth decides)
  LayerFill fill = LayerFill::none;
  double height_mm =
      0.0;  // each layer's thickness and h_d over the layer below (0: layer_height.target_mm)
  bool rescan = false;  // between layers, scan skin plus bead (false: assume the last as planned)
};

struct ExtruderSection {
  ExtruderMode mode = ExtruderMode::constant_flow;
  // with layer_height.target_mm, the bead's nominal cross-section
  double bead_width_mm = 0.8;
  double response_ms = 50.0;  // speed_proportional: first-order lag of the flow
};

struct Scenario {
  std::string name = "unnamed";
  std::string source_file;  // absolute path of the YAML it came from ("" for defaults)
  std::uint64_t seed = 1;
  RobotSection robot;
  SkinSection skin;
  CalibrationSection calibration;
  ScanSection scan;
  PatientSection patient;
  PathSection path;
  ControllerSection controller;
  ClikSection clik;
  LayerHeightSection layer_height;
  RangefinderSection rangefinder;
  SimSection sim;
  RobotErrorSection robot_error;
  EncoderSection encoder;
  ElasticitySection elasticity;
  ExtruderSection extruder;
  LayersSection layers;
};

}  // namespace ppfc::app
