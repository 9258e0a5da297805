#pragma once

// The camera's depth scan of the skin and the surface the planner rebuilds
// from it.
//
// The model: a regular grid of scan.spacing_mm in the skin frame's xy plane
// over the true skin's extent (nodes on its edge moved inside it by 1e-6
// spacings, where a ray from above would graze a side). Each node looks down
// the frame's -z onto the true skin (as surface_below does); the camera at
// scan.camera_mm sees that point unless another part of the skin is in front
// of it (occluded) or its view meets the skin further than max_incidence_deg
// from the outward normal (grazing; a point facing away from the camera
// counts here too). A seen point becomes a sample moved along the camera ray
// by Gaussian noise of std noise_std_mm, one draw per grid node in grid order
// whether it is seen or not, so a seed gives the same noise at a node
// whatever is seen elsewhere.
//
// The rebuilt surface: at each sample a least-squares plane (PCA) through
// the samples within normal_radius_mm, measured in the grid's plane (a disk
// of grid nodes, so that a radius of one spacing always holds the node's
// four grid neighbours, on a slope too), gives the normal, turned towards
// the camera; the sample is moved onto its plane (a degree-1 moving
// least-squares projection). This smooths positions and normals alike, and
// biases the points inward by about r^2 / (4 R) on a surface curved with
// radius R both ways (r^2 / (8 R) across a cylinder). With scan.fit quadric
// the sample goes instead onto the least-squares quadric over that plane
// through the same neighbours (w = a + b u + c v + d u^2 + e u v + f v^2 in
// the plane's frame, the node at its centre; the plane where six
// coefficients are not determined): no bias where the skin is a quadric on
// the fit's scale, at the cost of more noise. The grid's cells whose
// four corners have planes become two triangles each.
//
// Sources: the depth error of stereo or structured light grows as
// z^2 dd / (f B); a plane fit to N samples of std sz over a patch of width L
// tilts by sz sqrt(12 / N) / L per axis, a disk of radius r being the patch
// L = sqrt(3) r.

#include <Eigen/Geometry>
#include <cstdint>

#include "surface/mesh.hpp"
#include "surface/params.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app {

struct SkinScan {
  TriangleMesh surface;  // rebuilt, robot base frame (m), unit outward vertex normals
  int grid_nodes = 0;    // grid nodes over the skin's extent
  int samples = 0;       // nodes that gave a sample
  int grazing = 0;       // left out: the camera ray meets the skin beyond max_incidence_deg
  int occluded = 0;      // left out: another part of the skin is in front
  int missed = 0;        // left out: no skin under the node
};

// The scan of `truth` (the true skin, base frame) whose skin frame is
// `skin_frame` (base frame, its z out of the skin), noise seeded with seed.
// Throws ppfc::Error naming the key for bad settings, and saying why when
// the scan sees no surface to rebuild (the camera inside or under the skin,
// every view grazing, samples that form no grid cell).
SkinScan scan_skin(const ScanParams& scan, const SurfaceQuery& truth,
                   const Eigen::Isometry3d& skin_frame, std::uint64_t seed);

}  // namespace ppfc::app
