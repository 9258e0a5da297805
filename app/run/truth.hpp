#pragma once

// The skin as it is at each instant, against the nozzle as it is: the skin at
// its rest place moved by the patient's motion (a translation, so a point of
// the world is taken to the rest skin by subtracting the skin's offset), and
// the plant's own nozzle pose, not the controller's forward kinematics. The
// truth metrics (what the skin got) come from these; the robot-view metrics
// keep the controller's kinematics.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "metrics/polyline_distance.hpp"
#include "metrics/trace.hpp"
#include "ppfc/path.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app {

// The gap along the axis from the tip to the skin (m), both at the skin's
// rest place: the distance to the first surface the axis meets, negative
// when the tip is inside the skin (minus the distance back along the axis
// to the surface), NaN when the axis meets no skin.
double signed_gap(const SurfaceQuery& skin, const Eigen::Vector3d& tip,
                  const Eigen::Vector3d& axis);

// the true nozzle at a control instant, in the skin's own frame
struct NozzleTruth {
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();    // the rest skin's coordinates
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // towards the skin
  double gap = 0.0;                                 // signed_gap, m
};
NozzleTruth nozzle_truth(const SurfaceQuery& skin, const Eigen::Isometry3d& nozzle_pose,
                         const Eigen::Vector3d& skin_offset);

// The achievable tool path (World::achievable_tool_path: each p_d,k carried
// along n_d,k onto the true skin, lifted by h_d) while the skin has moved:
// the same construction on the moved skin. A query finds the nearest
// segment of the path at rest and carries the segments around it onto the
// moved skin (the motion moves the path by far less than its segments are
// long, so the nearest moved segment is among them).
class MovingAchievablePath {
 public:
  MovingAchievablePath(const Path& path, const Eigen::Matrix3Xd& at_rest, const SurfaceQuery& skin,
                       double target_gap);
  // the distance from p to the path with the skin moved by offset (at rest:
  // exactly the distance to World::achievable_tool_path)
  double distance(const Eigen::Vector3d& p, const Eigen::Vector3d& offset) const;
  // p taken back by the path's own move where it is nearest (the moved
  // segment's points less their rest places, interpolated there), so that
  // p against the path at rest is p against the moved path: the tracking,
  // speed and coverage of a moving skin from the metrics of one at rest
  Eigen::Vector3d to_rest(const Eigen::Vector3d& p, const Eigen::Vector3d& offset) const;

 private:
  static constexpr int kWindow = 4;  // segments either side of the nearest at rest
  Eigen::Vector3d moved_point(int k, const Eigen::Vector3d& offset) const;

  const Path& path_;
  PolylineDistance at_rest_;
  const SurfaceQuery& skin_;
  double target_gap_;
};

// The tool position the tracking metrics measure at a row: its p taken back
// by the skin's motion and by the robot's own view of its nozzle (the row's
// skin_offset and belief) to the achievable path's frame, the path at rest;
// p itself on a skin at rest for a robot that is its own model
Eigen::Vector3d tracked_point(const MovingAchievablePath& path, const TraceRow& row);

}  // namespace ppfc::app
