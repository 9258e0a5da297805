#pragma once

// A replayed print in a window: the picture of render/replay_scene.hpp (the
// arm, the skin, the path, the bead, the legend and the overlay) drawn by
// MuJoCo into the window's framebuffer, the mouse camera of view/window.hpp,
// the camera presets cycled with [ and ], F1 for the keys' help, Esc closes.

#include <filesystem>
#include <optional>
#include <string>

#include "render/replay.hpp"
#include "render/replay_scene.hpp"
#include "sim/mujoco_handles.hpp"
#include "view/window.hpp"

namespace ppfc::app {

// where a camera looks from: MuJoCo's free camera's angles (degrees) and
// distance (m) from the point it looks at
struct Look {
  double azimuth = 0, elevation = 0, distance = 1;
};

class ReplayWindow {
 public:
  // a window of width x height for replay (which outlives it), starting with
  // the camera preset `camera` (view_names()), seen from look if given (the
  // preset still says where it looks at), at Quality::draft or ::video;
  // throws ppfc::Error for an unknown preset or a machine without a display
  ReplayWindow(const Replay& replay, const std::string& camera, const std::optional<Look>& look,
               int width, int height, bool draft = false);

  Window& window() { return window_; }

  // the keys this window handles itself (camera presets, help, Esc); false
  // for the others
  bool handle(int key);
  // state drawn into the back buffer, with extra overlay rows
  void draw(const ReplayState& state, const TextRows& extra);
  // the frame drawn, as a PNG
  void save(const std::filesystem::path& file) const;
  // how many frames draw() drew, and how fast: "N frames in T s, F a second"
  std::string frame_rate() const;

 private:
  void use_preset(const ReplayState& state);
  std::string camera_text() const;

  const Replay& replay_;
  std::optional<Look> look_;  // the start preset's only
  int preset_;                // in view_names(), checked before the window opens
  Window window_;  // before the scene and the context: the OpenGL context they are made in
  ReplayScene scene_;
  ContextPtr context_;
  mjvCamera camera_{};
  bool closeup_ = false, see_through_ = false, camera_set_ = false, help_ = false;
  long frames_ = 0;
  double first_frame_ = 0.0;  // wall time, s
};

// the keys' help (F1)
const TextRows& view_help();

}  // namespace ppfc::app
