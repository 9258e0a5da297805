#include "run/run_config.hpp"

#include <cmath>

#include "run/controllers.hpp"
#include "scenario/units.hpp"

namespace ppfc::app {

namespace {

// rangefinder.direction as a unit vector (tool frame); exactly z by default
Eigen::Vector3d beam_direction(const Vec3& d) {
  if (d == Vec3{0.0, 0.0, 1.0}) return Eigen::Vector3d::UnitZ();
  return Eigen::Vector3d(d[0], d[1], d[2]).normalized();
}

RobotConfig robot_config(const Scenario& s) {
  RobotConfig r;
  r.mjcf = s.robot.mjcf;
  r.urdf = s.robot.urdf;
  r.timestep = from_ms(s.sim.timestep_ms);
  r.plant = s.sim.plant;
  r.friction = s.sim.friction;
  r.joint_bandwidth_hz = s.sim.joint_bandwidth_hz;
  r.joint_damping_ratio = s.sim.joint_damping_ratio;
  r.friction_compensation = s.sim.friction_compensation;
  r.command_latency = from_ms(s.sim.command_latency_ms);
  r.control_period = from_ms(s.controller.dt_ms);
  const ElasticitySection& e = s.elasticity;
  r.elasticity = {e.stiffness_nm_rad, e.damping_nms_rad, e.motor_inertia_kgm2};
  r.measures_motor = e.measured == MeasuredSide::motor;
  return r;
}

// control periods beyond the deviation that end the run: more than max_path_deviation_s
PrintLimits print_limits(const Scenario& s) {
  PrintLimits p;
  p.max_deviation = from_mm(s.sim.max_path_deviation_mm);
  p.max_gap_deviation = from_mm(s.sim.max_gap_deviation_mm);
  // control periods beyond a limit that end the run: more than max_s
  const auto steps_beyond = [&s](double max_s) {
    return 1 + static_cast<int>(std::floor(max_s / from_ms(s.controller.dt_ms) + 1e-9));
  };
  p.lost_steps = steps_beyond(s.sim.max_path_deviation_s);
  p.target_gap = from_mm(s.layer_height.target_mm);
  p.max_gap_error = from_mm(s.sim.max_gap_error_mm);
  p.gap_steps = steps_beyond(s.sim.max_gap_error_s);
  p.min_path_coverage = s.sim.min_path_coverage;
  return p;
}

// the print head of extruder.* in the bead model's terms
ExtruderSettings extruder_settings(const Scenario& s) {
  ExtruderSettings e;
  e.mode = s.extruder.mode == ExtruderMode::speed_proportional ? FlowMode::speed_proportional
                                                               : FlowMode::constant_flow;
  // the nominal cross-section, bead width x h_d
  e.area = from_mm(from_mm(s.extruder.bead_width_mm) * s.layer_height.target_mm);
  e.path_speed = from_mm(s.path.speed_mm_s);
  e.response = from_ms(s.extruder.response_ms);
  return e;
}

LayersConfig layers_config(const Scenario& s) {
  const LayersSection& l = s.layers;
  LayersConfig c;
  c.count = l.count;
  c.fill = l.fill;
  c.height = from_mm(l.height_mm > 0.0 ? l.height_mm : s.layer_height.target_mm);
  c.rescan = l.rescan;
  return c;
}

}  // namespace

RangefinderConfig rangefinder_config(const RangefinderSection& r) {
  RangefinderConfig c;
  c.offset = from_mm(r.offset_mm);
  c.direction = beam_direction(r.direction);
  c.spot_diameter = from_mm(r.spot_diameter_mm);
  c.rate = r.rate_hz;
  c.latency = from_ms(r.latency_ms);
  c.hold = from_ms(r.hold_ms);
  c.min_range = from_mm(r.min_range_mm);
  c.max_range = from_mm(r.max_range_mm);
  c.dropout_prob = r.dropout_prob;
  c.nan_prob = r.nan_prob;
  c.compensate = r.compensate;
  c.readout = {r.min_range_mm,  r.max_range_mm,    r.noise_std_mm,
               r.resolution_mm, r.surface_bias_mm, r.offset_mm[2]};
  return c;
}

RunConfig run_config(const Scenario& s) {
  RunConfig c;
  c.kind = s.controller.kind;
  c.ppfc = controller_config(s);
  c.clik = clik_gains(s);
  c.layer_height = layer_height_gains(s);
  c.approach.dt = from_ms(s.controller.dt_ms);
  c.print = print_limits(s);
  c.robot = robot_config(s);
  c.encoders = {s.encoder.resolution_rad, s.encoder.noise_std_rad};
  c.rangefinder = rangefinder_config(s.rangefinder);
  c.extruder = extruder_settings(s);
  c.bead_width = from_mm(s.extruder.bead_width_mm);
  c.control_period = from_ms(s.controller.dt_ms);
  c.time_limit = s.sim.time_limit_s;
  c.solve_time_limit = from_ms(s.controller.time_limit_ms);
  c.approach_clearance = from_mm(s.path.approach_clearance_mm);
  c.travel_clearance = from_mm(s.path.travel_clearance_mm);
  c.layers = layers_config(s);
  // in layers, layers.height_mm is h_d and the bead's height (extruder.area)
  if (c.layers.on()) {
    c.layer_height.target = c.print.target_gap = c.layers.height;
    c.extruder.area = c.bead_width * c.layers.height;
  }
  return c;
}

}  // namespace ppfc::app
