#pragma once

// The spot lights' shadow map fitted to the shadows a view shows.
//
// MuJoCo 2.2 draws a spot light's shadows through one depth map of
// vis.quality.shadowsize texels a side over a square frustum around the
// light's axis, fov = 2 * cutoff * mjrContext::shadowScale (render_gl3.c);
// a point outside that frustum is lit. The scene's light "top", 2.2 m above
// the table, covers 54 deg at the model's shadowscale 0.6: a texel is 0.5 mm
// at the skin, 3 to 8 pixels of the follow camera, whose shadow edges then
// show the texels' steps. A view needs the frustum to hold only the shadowed
// points it sees: found by rays from the camera on a grid over the picture
// (mj_ray; the skin's mesh by its box), each one's first hit that a ray to
// the light finds behind another body. The frustum holds them, each widened
// by its grid cell, in quarter octaves of shadowScale (a moving camera
// changes it seldom), never wider than the model's.
//
// The table, a box under everything whose only shadow falls on the floor
// around it, fills a narrow frustum's whole map with its bottom face: a cost
// that grows as the square of the narrowing. Where the camera sees neither
// the floor around the table nor a side of it (the camera above its top,
// inside its outline, the ring on the floor that its shadow covers hidden by
// it), the table is drawn as its top face alone, a plane, which casts
// nothing and looks the same from above.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

namespace ppfc::app {

class ShadowFit {
 public:
  // for model's scenes: its table (the box geom named "table", if any), its
  // lowest plane (the floor), the box of each mesh geom (the skin's)
  explicit ShadowFit(const mjModel* model);

  // mjrContext::shadowScale for scene (after mjv_updateScene of data) drawn
  // into a viewport of aspect width / height; turns the table into its top
  // face where that cannot be seen (as the header says)
  float fit(const mjData* data, mjvScene& scene, double aspect) const;

 private:
  struct Frustum;
  struct Hit {
    double distance = -1.0;
    int body = -1;
  };
  Hit first_hit(const mjData* data, const Eigen::Vector3d& from, const Eigen::Vector3d& direction,
                int exclude_body) const;
  double shadowed_extent(const mjData* data, const mjvLight& light, const Frustum& view) const;
  bool table_shadow_seen(const mjvGeom& table, const mjvLight& light, const Frustum& view) const;

  const mjModel* model_;
  int table_ = -1;
  double floor_z_;
  float default_scale_;
  // the mesh geoms and their vertices' boxes in the geom's frame
  struct SkinBox {
    int geom;
    Eigen::Vector3d centre, half;
  };
  std::vector<SkinBox> skin_boxes_;
};

}  // namespace ppfc::app
