#include "view/replay_window.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "ppfc/error.hpp"
#include "render/image.hpp"

namespace ppfc::app {

namespace {

// the index of a preset in view_names()
int preset_index(const std::string& name) {
  const std::vector<std::string>& names = view_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw Error("view: unknown camera '" + name + "', expected closeup, wide or follow");
  }
  return static_cast<int>(it - names.begin());
}

std::string title(const Replay& replay) {
  return "ppfc-sim: " + replay.setup().scenario +
         (replay.dir().empty() ? " (live)" : " (" + replay.dir().string() + ")");
}

}  // namespace

const TextRows& view_help() {
  static const TextRows rows = {
      {"space", "pause / play (at the end: again)"},
      {"up, down", "speed x2, /2"},
      {"left, right", "pause and step one trace row"},
      {"backspace", "back to the start"},
      {"[ ]", "camera preset: closeup, wide, follow"},
      {"left drag", "rotate (shift: horizontally)"},
      {"right drag", "move (shift: horizontally)"},
      {"scroll, middle drag", "zoom"},
      {"F1", "this help"},
      {"Esc", "close"},
  };
  return rows;
}

ReplayWindow::ReplayWindow(const Replay& replay, const std::string& camera,
                           const std::optional<Look>& look, int width, int height, bool draft)
    : replay_(replay),
      look_(look),
      preset_(preset_index(camera)),
      window_(width, height, title(replay), draft ? 0 : 4),
      scene_(replay, width, height, draft ? Quality::draft : Quality::video),
      context_(make_default_context()) {
  mjr_makeContext(scene_.model(), context_.get(), window_.font_scale());
  mjr_setBuffer(mjFB_WINDOW, context_.get());
  window_.attach(scene_.model(), &scene_.scene(), &camera_);
}

bool ReplayWindow::handle(int key) {
  const int presets = static_cast<int>(view_names().size());
  switch (key) {
    case GLFW_KEY_RIGHT_BRACKET:
    case GLFW_KEY_LEFT_BRACKET:
      preset_ = (preset_ + (key == GLFW_KEY_RIGHT_BRACKET ? 1 : presets - 1)) % presets;
      camera_set_ = false;
      look_.reset();  // --look is the start preset's
      return true;
    case GLFW_KEY_F1:
      help_ = !help_;
      return true;
    case GLFW_KEY_ESCAPE:
      window_.close();
      return true;
    default:
      return false;
  }
}

// the preset's camera at state; the mouse moves it from there
void ReplayWindow::use_preset(const ReplayState& state) {
  const View view = make_view(view_names()[preset_], replay_, state);
  camera_ = view.camera;
  closeup_ = view.closeup;
  see_through_ = view.see_through_head;
  camera_set_ = true;
  if (look_) {
    camera_.azimuth = look_->azimuth;
    camera_.elevation = look_->elevation;
    camera_.distance = look_->distance;
  }
}

void ReplayWindow::draw(const ReplayState& state, const TextRows& extra) {
  if (frames_++ == 0) first_frame_ = Window::now();
  if (!camera_set_) use_preset(state);
  // follow keeps the nozzle at the centre, the mouse turning and zooming around it
  if (view_names()[preset_] == "follow") {
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = state.tool(i);
  }
  scene_.update(state, camera_, closeup_, see_through_);
  scene_.draw_bead(*context_);
  const mjrRect viewport = window_.viewport();
  mjr_setBuffer(mjFB_WINDOW, context_.get());
  mjr_render(viewport, &scene_.scene(), context_.get());
  scene_.draw_legend(viewport, *context_);
  TextRows rows = extra;
  rows.push_back({"camera", camera_text() + " ([ ] presets, F1 keys)"});
  scene_.draw_overlay(viewport, state, *context_, rows);
  if (help_) draw_text(viewport, mjGRID_BOTTOMLEFT, view_help(), *context_);
}

// the preset and where the camera looks from, as --camera and --look take them
std::string ReplayWindow::camera_text() const {
  char look[96];
  std::snprintf(look, sizeof look, " --look %.0f,%.0f,%.3f", camera_.azimuth, camera_.elevation,
                camera_.distance);
  return view_names()[preset_] + look;
}

std::string ReplayWindow::frame_rate() const {
  const double seconds = frames_ > 0 ? Window::now() - first_frame_ : 0.0;
  char text[96];
  std::snprintf(text, sizeof text, "%ld frames in %.1f s, %.1f a second", frames_, seconds,
                seconds > 0 ? static_cast<double>(frames_) / seconds : 0.0);
  return text;
}

void ReplayWindow::save(const std::filesystem::path& file) const {
  const mjrRect viewport = window_.viewport();
  std::vector<unsigned char> rgb(static_cast<std::size_t>(viewport.width) * viewport.height * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, context_.get());
  write_png(file, rgb, viewport.width, viewport.height);
}

}  // namespace ppfc::app
