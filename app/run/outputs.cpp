#include "run/outputs.hpp"

#include <memory>

#include "metrics/metrics.hpp"
#include "run/truth.hpp"
#include "scenario/units.hpp"

namespace ppfc::app {

RunSetup run_setup(const World& w) {
  const RunConfig& c = w.config;
  RunSetup setup;
  setup.scenario = w.scenario.name;
  setup.seed = w.scenario.seed;
  setup.dof = w.model.dof();
  setup.target_height = c.layer_height.target;
  setup.path_speed = c.ppfc.ocp.gains.pd_dot;
  setup.scene = {c.robot.mjcf, w.skin_motion.moving(), c.rangefinder.offset,
                 c.rangefinder.direction};
  setup.skin_stl = w.skin_stl;
  setup.path_points = w.path.points();
  setup.path_normals = w.path.normals();
  setup.desired_tool_path = desired_tool_path(w.path, setup.target_height);
  setup.achievable = w.achievable_tool_path;
  setup.intended = w.intended;
  return setup;
}

std::function<double(const TraceRow&)> tracking_of(const World& w) {
  const auto path = std::make_shared<const MovingAchievablePath>(
      w.path, w.achievable_tool_path, w.skin_seen_by_robot(), w.config.layer_height.target);
  return [path](const TraceRow& row) {
    return to_mm(path->distance(tracked_point(*path, row), Eigen::Vector3d::Zero()));
  };
}

}  // namespace ppfc::app
