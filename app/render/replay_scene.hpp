#pragma once

// What a picture of a replayed run holds, for any OpenGL context: MuJoCo's
// model of the run's scene (the arm, the true skin) posed at a ReplayState,
// its mjvScene with the intended path (a thin dark line, where the plan
// meant to print on the patient) and the bead deposited so far (a tube
// along deposit.csv in a few meshes, render/bead_mesh.hpp, coloured by the
// layer-height error), both moved with the skin; the colour legend and the text overlay drawn
// through an mjrContext; and the camera presets. The caller owns the OpenGL context and its
// mjrContext (OSMesa off-screen in offscreen.hpp, or a window), made from model().

#include <mujoco/mujoco.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/bead_mesh.hpp"
#include "render/replay.hpp"
#include "render/shadow_fit.hpp"
#include "sim/mujoco_handles.hpp"

namespace ppfc::app {

// a camera preset: where the camera is, whether the picture is a close-up
// (which hides the arm's visual geoms, group 1, and the shadows), and
// whether the print head is drawn see-through (render/view_fit.hpp)
struct View {
  mjvCamera camera{};
  bool closeup = false;
  bool see_through_head = false;
};

// the presets: "closeup" looks down at the print area from the side away
// from the print head, "wide" shows the arm, the forearm and the table,
// "follow" looks steeply down at the nozzle wherever it is, the arm shown
const std::vector<std::string>& view_names();

// the preset name for replay at state (follow moves with the nozzle, the
// others stay put); throws ppfc::Error for a name not in view_names()
View make_view(const std::string& name, const Replay& replay, const ReplayState& state);

// lines of text drawn as two columns (titles, values) at a corner
using TextRows = std::vector<std::pair<std::string, std::string>>;

// How a picture is drawn. A still has the finest spheres and cylinders; a
// video's frames (and a window's) coarser ones, the same look. A draft is a
// video's frame without what costs most on a CPU rasteriser: the
// anti-aliasing (8 samples a pixel), the shadows (a pass from the light and
// one more pass of the scene) and the floor's reflection (a pass of the
// mirrored scene); the same scene, bead and overlay, in about a third of the
// time, its skin lit more brightly (docs/results/speed.md).
enum class Quality { still, video, draft };

class ReplayScene {
 public:
  // the scene of replay for pictures width x height (the offscreen buffers'
  // size), drawn at quality
  ReplayScene(const Replay& replay, int width, int height, Quality quality = Quality::still);
  ~ReplayScene();
  ReplayScene(const ReplayScene&) = delete;
  ReplayScene& operator=(const ReplayScene&) = delete;

  const mjModel* model() const { return model_.get(); }
  mjvScene& scene() { return *scene_; }

  // the arm and the skin at state, seen by camera, with the path and the bead
  void update(const ReplayState& state, const mjvCamera& camera, bool closeup,
              bool see_through_head = false);
  // then the bead, in context (made from model(), current on this thread):
  // its meshes that changed remade there, and added to the scene; and the
  // context's shadow map fitted to the view (render/shadow_fit.hpp)
  void draw_bead(mjrContext& context);

  // after mjr_render into viewport: the colour bar and its ticks on the right
  void draw_legend(const mjrRect& viewport, const mjrContext& context) const;
  // the overlay at the top left: scenario, seed, time, progress, tracking and
  // layer errors, the bead; extra rows at the bottom left
  void draw_overlay(const mjrRect& viewport, const ReplayState& state, const mjrContext& context,
                    const TextRows& extra = {}) const;

 private:
  void add_path(const Eigen::Vector3d& skin_offset);
  void add_region_edge(const Eigen::Vector3d& skin_offset);
  void add_beads(std::size_t count, const Eigen::Vector3d& skin_offset, bool closeup, double pixel);
  void add_capsules(const std::vector<BeadSegment>& segments, std::size_t from);
  mjvGeom* next_geom();

  const Replay& replay_;
  ModelPtr model_;
  BeadMeshes bead_;
  // the intended path's lines (one per piece), the skin at rest
  std::vector<Eigen::Matrix3Xd> path_lines_;
  Eigen::Vector3d print_centre_;  // of the path's box, the skin at rest
  // the bead of the last update(), for draw_bead()
  std::vector<BeadSegment> segments_;
  Eigen::Vector3d bead_offset_ = Eigen::Vector3d::Zero();
  double bead_radius_ = 0.0;
  int width_, height_;
  Quality quality_;
  DataPtr data_;
  std::optional<ShadowFit> shadow_fit_;
  float shadow_scale_ = 0.0f;  // of the last update(), for draw_bead()
  ScenePtr scene_;
  mjvOption option_{};
  int skin_body_ = -1, skin_mocap_ = -1;
  std::vector<int> head_geoms_;  // drawn see-through
  // a print over a region: its edge just above the true skin, a loop each (base frame)
  std::vector<Eigen::Matrix3Xd> region_edge_;
};

// draws rows at corner (mjGRID_*) of viewport with the context's shadowed font
void draw_text(const mjrRect& viewport, int corner, const TextRows& rows,
               const mjrContext& context);

}  // namespace ppfc::app
