#include "run/fill_floor.hpp"

#include "metrics/bead.hpp"
#include "run/world.hpp"
#include "scenario/units.hpp"

namespace ppfc::app {

std::vector<double> perfect_fill_top(const World& w, const DepositedSurface& surface) {
  DepositedSurface perfect(surface.grid(), surface.skin(), surface.config());
  const RegionPlan& r = *w.region;
  const Eigen::Isometry3d to_true = w.robot_view.inverse();
  int layer = 0;
  for (int i = 0; i < r.pieces(); ++i) {
    if (r.layer_of_piece(i) != layer) {
      layer = r.layer_of_piece(i);
      perfect.begin_layer();
    }
    ExtruderFlow flow(w.config.extruder);
    const double speed = from_mm(r.speeds[static_cast<std::size_t>(i)]);
    const int first = r.first_point[static_cast<std::size_t>(i)];
    perfect.begin_stroke();
    Eigen::Vector3d last = Eigen::Vector3d::Zero();
    for (int k = first; k < first + r.paths[static_cast<std::size_t>(i)].size(); ++k) {
      const Eigen::Vector3d tip = to_true * w.achievable_tool_path.col(k);
      double volume = 0.0;
      if (k > first) {
        const double ds = (tip - last).norm(), dt = ds / speed;
        volume = flow.step(dt, ds) * dt;
      }
      perfect.deposit(tip, to_true.linear() * w.path.normals().col(k), volume);
      last = tip;
    }
    perfect.end_stroke();
  }
  return perfect.top();
}

}  // namespace ppfc::app
