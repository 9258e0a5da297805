#pragma once

// The print path: a planar pattern laid out in the (perceived) skin frame's
// xy plane and projected along that frame's -z onto the perceived surface.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "surface/params.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app {

struct PlannedPath {
  Eigen::Matrix3Xd points;                // on the surface, base frame, m
  Eigen::Matrix3Xd normals;               // INWARD unit normals (into the skin: the tool axis)
  std::vector<double> arc_length;         // from point 0, along the chords, m
  double max_normal_variation_deg = 0.0;  // largest angle between any two normals
  // raster and spiral: the path's length on the surface times the line
  // spacing; figure-eight: the bounding box of the pattern in the skin plane
  double area_mm2 = 0.0;
};

// The surface point under xy_mm (skin frame) when looking down the frame's
// -z from above the whole mesh, or nothing if the ray misses it.
std::optional<SurfaceHit> surface_below(const SurfaceQuery& surface,
                                        const Eigen::Isometry3d& skin_frame,
                                        const Eigen::Vector2d& xy_mm);

// Lays out path.pattern around path.centre_mm and places points along the
// projected 3D curve so that consecutive points are exactly
// path.point_spacing_mm apart (the last, shorter piece is dropped). Every
// point is a ray hit, so it lies on the surface. Throws ppfc::Error naming
// the point whose ray misses the mesh, a bad parameter, or a path with fewer
// than 2 points.
PlannedPath plan_path(const PathPatternParams& path, const SurfaceQuery& perceived,
                      const Eigen::Isometry3d& perceived_skin_frame);

// the largest angle between any two of the unit vectors, degrees
double max_angle_between_deg(const Eigen::Matrix3Xd& unit_vectors);

}  // namespace ppfc::app
