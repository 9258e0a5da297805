#pragma once

// A skin seen from above along its frame's z: every point of the toolpath
// layer is a point (x, y) of the skin frame's plane, in metres, and the
// skin's surface over it is the first hit of a ray down the frame's -z (as
// the path planner projects, surface/path_planner.hpp). Points and normals
// come back in the skin frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "surface/surface_query.hpp"

namespace ppfc::app {

struct ChartPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // on the skin, skin frame, m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, outward, skin frame
  int face = -1;                                      // the mesh's face hit
};

class SkinChart {
 public:
  // surface in the robot base frame (as SurfaceQuery holds it), skin_frame
  // its skin frame there; both must outlive the chart
  SkinChart(const SurfaceQuery& surface, const Eigen::Isometry3d& skin_frame);

  // the skin under xy (skin frame, m), or nothing where the ray misses it
  std::optional<ChartPoint> at(const Eigen::Vector2d& xy) const;

  const SurfaceQuery& surface() const { return surface_; }
  const Eigen::Isometry3d& frame() const { return frame_; }

 private:
  const SurfaceQuery& surface_;
  Eigen::Isometry3d frame_;
  Eigen::Matrix3d to_skin_;  // the frame's rotation, transposed
  double start_height_ = 0.0;
  double max_distance_ = 0.0;
};

}  // namespace ppfc::app
