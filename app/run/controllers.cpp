#include "run/controllers.hpp"

#include "scenario/units.hpp"

namespace ppfc::app {

ControllerConfig controller_config(const Scenario& s) {
  ControllerConfig c;
  const ControllerSection& k = s.controller;
  c.ocp.horizon = k.horizon;
  c.ocp.dt = from_ms(k.dt_ms);
  c.ocp.gains = {k.k_u, k.k_du, k.k_qd, k.k_d, k.k_a, k.k_v, from_mm(s.path.speed_mm_s)};
  c.ocp.alignment = k.alignment;
  c.ocp.terminal_weight = k.terminal_weight;
  c.solver.max_outer_iterations = k.max_outer_iterations;
  c.solver.max_sqp_iterations = k.max_sqp_iterations;
  c.solver.segments_each_step = k.segments_each_step;
  // without enforcement the iteration caps alone bound a solve (reproducible)
  c.solver.time_limit_s = k.enforce_time_limit ? from_ms(k.time_limit_ms) : 3600.0;
  c.solver.mode = k.solve_mode;
  c.solver.deadline_s = from_us(k.deadline_us);
  c.solver.realtime_qp_iterations = k.realtime_qp_iterations;
  c.integration = k.integration;
  c.previous_input = k.previous_input;
  c.projection = k.projection;
  return c;
}

LayerHeightGains layer_height_gains(const Scenario& s) {
  const LayerHeightSection& lh = s.layer_height;
  return {from_mm(lh.target_mm), lh.gain, from_mm(lh.max_speed_mm_s)};
}

ClikGains clik_gains(const Scenario& s) {
  ClikGains g;
  g.k_p = s.clik.k_p;
  g.k_r = s.clik.k_r;
  g.k_c = s.clik.k_c;
  g.max_lag = from_mm(s.clik.max_lag_mm);
  g.pd_dot = from_mm(s.path.speed_mm_s);
  g.dt = from_ms(s.controller.dt_ms);
  return g;
}

std::unique_ptr<Controller> path_controller(ControllerKind kind, const ControllerConfig& ppfc,
                                            const ClikGains& clik,
                                            const LayerHeightGains& layer_height,
                                            const RobotModel& model, const Path& path) {
  auto law = std::make_unique<LayerHeightController>(layer_height);
  if (kind == ControllerKind::clik) {
    return std::make_unique<ClikController>(model, path, clik, std::move(law));
  }
  return std::make_unique<PathFollowingController>(model, path, ppfc, std::move(law));
}

}  // namespace ppfc::app
