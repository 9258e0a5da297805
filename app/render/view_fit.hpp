#pragma once

// What a view of the print shows (docs/results/video.md has the pictures):
//
// - the print head's barrel, cone and sensor housing see-through, where the
//   40 mm barrel and the 16 mm housing beside the nozzle would hide a print
//   smaller than them (the needle stays opaque);
// - the bead at least about two pixels wide, where its 1.2 mm would be less
//   than a pixel (the wide view).

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

namespace ppfc::app {

// the model's geoms in scene whose ids are in geoms drawn with opacity alpha
void see_through(mjvScene& scene, const std::vector<int>& geoms, float alpha);

// m: the size of a pixel at world point p in scene's camera (after
// mjv_updateScene), for a picture height pixels high
double pixel_size(const mjvScene& scene, const Eigen::Vector3d& p, int height);

}  // namespace ppfc::app
