#include "run/controllers.hpp"

namespace ppfc::app {

ControllerConfig controller_config(const Scenario& s) {
  ControllerConfig c;
  const ControllerSection& k = s.controller;
  c.ocp.horizon = k.horizon;
  c.ocp.dt = k.dt_ms * 1e-3;
  c.ocp.gains = {k.k_u, k.k_du, k.k_qd, k.k_d, k.k_a, k.k_v, s.path.speed_mm_s * 1e-3};
  c.ocp.alignment = k.alignment;
  c.ocp.terminal_weight = k.terminal_weight;
  c.solver.max_outer_iterations = k.max_outer_iterations;
  c.solver.max_sqp_iterations = k.max_sqp_iterations;
  c.solver.segments_each_step = k.segments_each_step;
  // without enforcement the iteration caps alone bound a solve (reproducible)
  c.solver.time_limit_s = k.enforce_time_limit ? k.time_limit_ms * 1e-3 : 3600.0;
  c.integration = k.integration;
  c.previous_input = k.previous_input;
  c.projection = k.projection;
  return c;
}

std::unique_ptr<LayerHeightController> layer_height_controller(const Scenario& s) {
  const LayerHeightSection& lh = s.layer_height;
  return std::make_unique<LayerHeightController>(
      LayerHeightGains{lh.target_mm * 1e-3, lh.gain, lh.max_speed_mm_s * 1e-3});
}

ClikGains clik_gains(const Scenario& s) {
  ClikGains g;
  g.k_p = s.clik.k_p;
  g.k_r = s.clik.k_r;
  g.k_c = s.clik.k_c;
  g.max_lag = s.clik.max_lag_mm * 1e-3;
  g.pd_dot = s.path.speed_mm_s * 1e-3;
  g.dt = s.controller.dt_ms * 1e-3;
  return g;
}

std::unique_ptr<Controller> path_controller(const Scenario& s, const RobotModel& model,
                                            const Path& path) {
  if (s.controller.kind == ControllerKind::clik) {
    return std::make_unique<ClikController>(model, path, clik_gains(s), layer_height_controller(s));
  }
  return std::make_unique<PathFollowingController>(model, path, controller_config(s),
                                                   layer_height_controller(s));
}

}  // namespace ppfc::app
