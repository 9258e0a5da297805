#include "render/offscreen.hpp"

#include <algorithm>
#include <string>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// the size, checked before an OSMesa buffer is made for it
int checked_size(int width, int height) {
  if (width < 64 || height < 64 || width > 8192 || height > 8192) {
    throw Error("render: width and height must be in [64, 8192], found " + std::to_string(width) +
                " x " + std::to_string(height));
  }
  return width;
}

// MuJoCo's font scale for a picture h pixels high: 200 % at 1200, 100 % at 480-749, in
// steps of 50 from 50 %
int font_scale(int h) { return std::clamp(50 * ((h + 150) / 300), 50, 300); }

}  // namespace

OffscreenCanvas::OffscreenCanvas(int width, int height)
    : width_(checked_size(width, height)), height_(height), gl_(width, height) {}

ContextPtr OffscreenCanvas::make_context(const ReplayScene& scene) const {
  ContextPtr context = make_default_context();
  mjr_makeContext(scene.model(), context.get(), font_scale(height_));
  mjr_setBuffer(mjFB_OFFSCREEN, context.get());
  if (context->currentBuffer != mjFB_OFFSCREEN) {
    throw Error("MuJoCo: the offscreen buffer is not available in this OpenGL context");
  }
  return context;
}

void OffscreenCanvas::draw(ReplayScene& scene, mjrContext& context, const ReplayState& state,
                           const View& view, Picture& picture, const TextRows& extra) const {
  scene.update(state, view.camera, view.closeup, view.see_through_head);
  scene.draw_bead(context);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &context);
  mjr_render(viewport, &scene.scene(), &context);
  scene.draw_legend(viewport, context);
  scene.draw_overlay(viewport, state, context, extra);
  picture.width = width_;
  picture.height = height_;
  picture.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  mjr_readPixels(picture.rgb.data(), nullptr, viewport, &context);
}

}  // namespace ppfc::app
