#include "render/view_fit.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

void see_through(mjvScene& scene, const std::vector<int>& geoms, float alpha) {
  for (int i = 0; i < scene.ngeom; ++i) {
    mjvGeom& g = scene.geoms[i];
    if (g.objtype == mjOBJ_GEOM && std::find(geoms.begin(), geoms.end(), g.objid) != geoms.end()) {
      g.rgba[3] = std::min(g.rgba[3], alpha);
    }
  }
}

double pixel_size(const mjvScene& scene, const Eigen::Vector3d& p, int height) {
  const mjvGLCamera& c = scene.camera[0];
  const Eigen::Vector3d eye(c.pos[0], c.pos[1], c.pos[2]);
  const Eigen::Vector3d forward(c.forward[0], c.forward[1], c.forward[2]);
  const double depth = std::max(static_cast<double>(c.frustum_near), (p - eye).dot(forward));
  return (c.frustum_top - c.frustum_bottom) / c.frustum_near * depth / std::max(1, height);
}

}  // namespace ppfc::app
