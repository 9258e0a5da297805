#include "run/outputs.hpp"

#include <memory>

#include "metrics/metrics.hpp"
#include "run/robot.hpp"
#include "run/truth.hpp"
#include "surface/mesh_io.hpp"

namespace ppfc::app {

RunSetup run_setup(const World& w) {
  const Scenario& s = w.scenario;
  RunSetup setup;
  setup.scenario = s.name;
  setup.seed = s.seed;
  setup.dof = w.model.dof();
  setup.target_height = s.layer_height.target_mm * 1e-3;
  setup.path_speed = s.path.speed_mm_s * 1e-3;
  const SceneLayout layout = scene_layout(w);
  setup.scene = {s.robot.mjcf, layout.movable_skin, layout.rangefinder_offset,
                 layout.rangefinder_direction};
  setup.skin_stl = to_binary_stl(w.true_skin);
  setup.path_points = w.path.points();
  setup.path_normals = w.path.normals();
  setup.desired_tool_path = desired_tool_path(w.path, setup.target_height);
  setup.achievable = w.achievable_tool_path;
  setup.intended = w.intended;
  return setup;
}

std::function<double(const TraceRow&)> tracking_of(const World& w) {
  const auto path = std::make_shared<const MovingAchievablePath>(
      w.path, w.achievable_tool_path, w.skin_seen_by_robot(),
      w.scenario.layer_height.target_mm * 1e-3);
  return [path](const TraceRow& row) {
    return path->distance(tracked_point(*path, row), Eigen::Vector3d::Zero()) * 1e3;
  };
}

}  // namespace ppfc::app
