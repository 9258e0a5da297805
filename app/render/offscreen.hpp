#pragma once

// Replayed runs drawn off-screen: an OSMesa context (no display, no GPU) of
// one size, one MuJoCo rendering context per scene drawn in it, and a
// picture read back as RGB rows, bottom-up as OpenGL reads them.

#include <memory>
#include <vector>

#include "render/image.hpp"
#include "render/replay_scene.hpp"

namespace ppfc::app {

// an RGB picture, rows bottom-up
struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

class OffscreenCanvas {
 public:
  // throws ppfc::Error for a size outside [64, 8192] or an OSMesa failure
  OffscreenCanvas(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  // MuJoCo's rendering context for scene's model in this canvas, drawing
  // into its offscreen buffer, with a font sized for the canvas
  ContextPtr make_context(const ReplayScene& scene) const;

  // scene at state through view, with its legend and overlay (and extra
  // overlay rows), read into picture
  void draw(ReplayScene& scene, mjrContext& context, const ReplayState& state, const View& view,
            Picture& picture, const TextRows& extra = {}) const;

 private:
  int width_, height_;
  OsMesa gl_;
};

}  // namespace ppfc::app
