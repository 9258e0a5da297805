#pragma once

// What a picture of a replayed run holds, for any OpenGL context: MuJoCo's
// model of the run's scene (the arm, the true skin) posed at a ReplayState,
// its mjvScene with the intended path (a thin dark line, where the plan
// meant to print on the patient) and the bead deposited so far (capsules
// along deposit.csv, coloured by the layer-height error), both moved with
// the skin; the colour legend and the text overlay drawn through an
// mjrContext; and the camera presets. The caller owns the OpenGL context and
// its mjrContext (OSMesa off-screen in offscreen.hpp, or a window), made
// from model().

#include <mujoco/mujoco.h>

#include <string>
#include <utility>
#include <vector>

#include "render/replay.hpp"
#include "sim/mujoco_handles.hpp"

namespace ppfc::app {

// a camera preset: where the camera is, and whether the picture is a close-up
// (which hides the arm's visual geoms, group 1, and the shadows)
struct View {
  mjvCamera camera{};
  bool closeup = false;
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

class ReplayScene {
 public:
  // the scene of replay, with offscreen buffers up to width x height; for a
  // video, with coarser primitives (a frame costs half as much)
  ReplayScene(const Replay& replay, int width, int height, bool video = false);
  ~ReplayScene();
  ReplayScene(const ReplayScene&) = delete;
  ReplayScene& operator=(const ReplayScene&) = delete;

  const mjModel* model() const { return model_.get(); }
  mjvScene& scene() { return *scene_; }

  // the arm and the skin at state, seen by camera, with the path and the bead
  void update(const ReplayState& state, const mjvCamera& camera, bool closeup);

  // after mjr_render into viewport: the colour bar and its ticks on the right
  void draw_legend(const mjrRect& viewport, const mjrContext& context) const;
  // the overlay at the top left: scenario, seed, time, progress, tracking and
  // layer errors, the bead; extra rows at the bottom left
  void draw_overlay(const mjrRect& viewport, const ReplayState& state, const mjrContext& context,
                    const TextRows& extra = {}) const;

 private:
  void add_path(const Eigen::Vector3d& skin_offset);
  void add_region_edge(const Eigen::Vector3d& skin_offset);
  void add_beads(std::size_t count, const Eigen::Vector3d& skin_offset, bool closeup);
  mjvGeom* next_geom();

  const Replay& replay_;
  ModelPtr model_;
  DataPtr data_;
  ScenePtr scene_;
  mjvOption option_{};
  int skin_body_ = -1, skin_mocap_ = -1;
  // a print over a region: its edge on the true skin, a loop each (base frame)
  std::vector<Eigen::Matrix3Xd> region_edge_;
};

// draws rows at corner (mjGRID_*) of viewport with the context's shadowed font
void draw_text(const mjrRect& viewport, int corner, const TextRows& rows,
               const mjrContext& context);

}  // namespace ppfc::app
