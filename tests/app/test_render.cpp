// Off-screen pictures (OSMesa): a finished short run renders from both
// cameras into PNGs of the requested size; bad folders and cameras are named;
// every camera preset shows the short print's bead, and the follow camera's
// shadow edges lie where a finer shadow map puts them.

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include "ppfc/error.hpp"
#include "render/offscreen.hpp"
#include "render/render.hpp"
#include "render/replay_scene.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

// a picture's pixels outside the overlay (the text panel at the top left,
// the gap's colour bar at the right): how many colours, the share of the most
// common one, the spread of the luminance (0-255) and the share of the near
// white, unsaturated pixels (the arm's links, the lit skin)
struct Scene {
  std::size_t colours = 0;
  double most_common = 0, luminance_std = 0, white = 0;
};

Scene scene_of(const fs::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Scene out;
  if (!png_image_begin_read_from_file(&image, file.c_str())) {
    ADD_FAILURE() << file << ": " << image.message;
    return out;
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) << file;
  const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
  std::map<int, long> histogram;
  double sum = 0, squares = 0, white = 0, n = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if ((x < 0.55 * w && y < 0.4 * h) || (x > 0.82 * w && y > 0.17 * h && y < 0.77 * h)) continue;
      const unsigned char* c = &rgb[3 * (static_cast<std::size_t>(y) * w + x)];
      ++histogram[c[0] << 16 | c[1] << 8 | c[2]];
      const double l = 0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2];
      sum += l;
      squares += l * l;
      const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
      white += lo > 190 && hi - lo < 20;
      ++n;
    }
  }
  long most = 0;
  for (const auto& entry : histogram) most = std::max(most, entry.second);
  out.colours = histogram.size();
  out.most_common = most / n;
  out.luminance_std = std::sqrt(std::max(0.0, squares / n - (sum / n) * (sum / n)));
  out.white = white / n;
  return out;
}

// width and height from a PNG's IHDR chunk
std::pair<std::uint32_t, std::uint32_t> png_size(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char head[24] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature, signature + 8, head)) << file;
  const auto be = [&](int at) {
    return (std::uint32_t(head[at]) << 24) | (std::uint32_t(head[at + 1]) << 16) |
           (std::uint32_t(head[at + 2]) << 8) | std::uint32_t(head[at + 3]);
  };
  return {be(16), be(20)};
}

TEST(Render, BothCamerasOfAFinishedRun) {
  const fs::path dir = test::fresh_dir("render", "run");
  const Scenario s = load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml");
  ASSERT_EQ(run_world(build_world(s), {dir.string(), true, false, {}}).metrics.outcome,
            Outcome::completed);

  RenderOptions o;
  o.width = 640;
  o.height = 480;
  const std::vector<std::string> files = render_run(dir.string(), o);
  ASSERT_EQ(files.size(), 2u);  // closeup, wide
  for (const char* name : {"render_closeup.png", "render_wide.png"}) {
    const fs::path f = dir / name;
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_EQ(png_size(f), std::make_pair(640u, 480u)) << f;
    // a picture, not a blank frame: a shaded scene beyond the overlay, the
    // arm's white links in the wide view (measured 2026-12-25 at 640 x 480:
    // 3513 / 2301 colours, the most common 4.3 / 25 %, luminance spread 41 / 76
    // (69 in the close-up while the sensor housing was an opaque dark box),
    // white 17 / 5.1 %; a blank frame has one colour and no spread)
    const Scene p = scene_of(f);
    const bool wide = std::string(name) == "render_wide.png";
    RecordProperty(std::string(name) + "_colours", static_cast<int>(p.colours));
    RecordProperty(std::string(name) + "_most_common", std::to_string(p.most_common));
    RecordProperty(std::string(name) + "_luminance_std", std::to_string(p.luminance_std));
    RecordProperty(std::string(name) + "_white", std::to_string(p.white));
    EXPECT_GT(p.colours, wide ? 1400u : 400u) << f;
    EXPECT_LT(p.most_common, 0.4) << f;
    EXPECT_GT(p.luminance_std, wide ? 45.0 : 30.0) << f;
    EXPECT_GT(p.white, wide ? 0.034 : 0.12) << f;
  }

  o.camera = "top";
  EXPECT_THROW(render_run(dir.string(), o), Error);
  try {
    render_run((dir / "nowhere").string(), {});
    ADD_FAILURE() << "rendered a folder that is not a run";
  } catch (const Error& e) {
    // load_run names the folder and the file that makes a run finished
    EXPECT_NE(std::string(e.what()).find("nowhere is not a finished ppfc-sim run"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("metrics.json is missing"), std::string::npos) << e.what();
  }
}

// a short run's folder, run once for the tests below
const fs::path& short_run() {
  static const fs::path dir = [] {
    const fs::path d = test::fresh_dir("render", "short");
    const Scenario s = load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml");
    EXPECT_EQ(run_world(build_world(s), {d.string(), true, false, {}}).metrics.outcome,
              Outcome::completed);
    return d;
  }();
  return dir;
}

constexpr int kWidth = 1280, kHeight = 720;  // the video's size

// the scene alone (no legend, no overlay) at state through view into context:
// RGB rows; the print head drawn with alpha 0 where hide_head, the shadows
// off where !shadows, the shadow map's frustum forced to scale where > 0
std::vector<unsigned char> picture(ReplayScene& scene, mjrContext& context,
                                   const ReplayState& state, const View& view,
                                   bool hide_head = false, bool shadows = true,
                                   float scale = 0.0f) {
  scene.update(state, view.camera, view.closeup, view.see_through_head);
  mjvScene& s = scene.scene();
  const int head = mj_name2id(scene.model(), mjOBJ_BODY, "print_head");
  for (int i = 0; hide_head && i < s.ngeom; ++i) {
    if (s.geoms[i].objtype == mjOBJ_GEOM && scene.model()->geom_bodyid[s.geoms[i].objid] == head) {
      s.geoms[i].rgba[3] = 0.0f;
    }
  }
  if (!shadows) s.flags[mjRND_SHADOW] = 0;
  scene.draw_bead(context);
  if (scale > 0) context.shadowScale = scale;
  const mjrRect viewport = {0, 0, kWidth, kHeight};
  mjr_setBuffer(mjFB_OFFSCREEN, &context);
  mjr_render(viewport, &s, &context);
  std::vector<unsigned char> rgb(3 * kWidth * kHeight);
  mjr_readPixels(rgb.data(), nullptr, viewport, &context);
  return rgb;
}

// pixels whose channels differ by more than threshold somewhere
std::size_t changed(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
                    int threshold) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); i += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[i + c] - b[i + c]));
    n += d > threshold;
  }
  return n;
}

double luminance(const unsigned char* c) { return 0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2]; }

// the shadow's pixels: 20 levels darker than with the shadows off
std::vector<bool> shadow_mask(const std::vector<unsigned char>& shadowed,
                              const std::vector<unsigned char>& lit) {
  std::vector<bool> mask(lit.size() / 3);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    mask[i] = luminance(&lit[3 * i]) - luminance(&shadowed[3 * i]) > 20.0;
  }
  return mask;
}

// the 99th percentile, over the pixels where two shadow masks differ, of the thinner of
// the horizontal and the vertical run of such pixels through each: the size of the
// steps by which one shadow's edge leaves the other's (pixels)
double step_size(const std::vector<bool>& a, const std::vector<bool>& b) {
  const auto differs = [&](int x, int y) {
    const std::size_t i = static_cast<std::size_t>(y) * kWidth + x;
    return x >= 0 && y >= 0 && x < kWidth && y < kHeight && a[i] != b[i];
  };
  std::vector<int> thickness;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (!differs(x, y)) continue;
      int h = 1, v = 1;
      while (differs(x - h, y)) ++h;  // a run's length from its far end
      for (int k = 1; differs(x + k, y); ++k) ++h;
      while (differs(x, y - v)) ++v;
      for (int k = 1; differs(x, y + k); ++k) ++v;
      thickness.push_back(std::min(h, v));
    }
  }
  if (thickness.empty()) return 0.0;
  std::sort(thickness.begin(), thickness.end());
  return thickness[thickness.size() * 99 / 100];
}

TEST(Render, EveryPresetShowsTheShortBead) {
  const Replay replay(short_run());
  const OffscreenCanvas canvas(kWidth, kHeight);
  ReplayScene scene(replay, kWidth, kHeight, Quality::video);
  const ContextPtr context = canvas.make_context(scene);
  const ReplayState end = replay.final_state();
  ReplayState bare = end;
  bare.beads = 0;
  for (const std::string& name : view_names()) {
    const View view = make_view(name, replay, end);
    // the bead's pixels: those it changes, with the print head as the view draws it and without
    const std::size_t seen =
        changed(picture(scene, *context, end, view), picture(scene, *context, bare, view), 12);
    const std::size_t open = changed(picture(scene, *context, end, view, true),
                                     picture(scene, *context, bare, view, true), 12);
    RecordProperty(name + "_bead_pixels", static_cast<int>(seen));
    RecordProperty(name + "_bead_pixels_without_head", static_cast<int>(open));
    // measured 2026-12-25 at 1280 x 720, seen / without the head: closeup 981 / 1226, wide
    // 23 / 25, follow 703 / 735 (the sensor housing opaque: 12 / 1133, 5 / 24, 34 / 663)
    EXPECT_GT(open, 20u) << name;
    EXPECT_GE(seen, 0.7 * open) << name << ": the print head hides the bead";
  }
}

TEST(Render, FollowShadowEdgesLieWhereAFinerMapPutsThem) {
  const Replay replay(short_run());
  const OffscreenCanvas canvas(kWidth, kHeight);
  ReplayScene scene(replay, kWidth, kHeight, Quality::video);
  const ContextPtr context = canvas.make_context(scene);
  // the reference: the same scene through a map of twice the texels a side
  ModelPtr finer = copy_model(*scene.model());
  finer->vis.quality.shadowsize = 2 * scene.model()->vis.quality.shadowsize;
  ContextPtr fine = make_default_context();
  mjr_makeContext(finer.get(), fine.get(), mjFONTSCALE_100);
  const ReplayState end = replay.final_state();
  const View view = make_view("follow", replay, end);
  const std::vector<unsigned char> lit = picture(scene, *context, end, view, false, false);
  const std::vector<bool> drawn = shadow_mask(picture(scene, *context, end, view), lit);
  const std::vector<bool> finer_mask = shadow_mask(picture(scene, *fine, end, view), lit);
  // the model's own frustum, for the shadows a fitted one must keep
  const std::vector<bool> whole = shadow_mask(
      picture(scene, *context, end, view, false, true, scene.model()->vis.map.shadowscale), lit);
  std::size_t differ = 0, shadowed = 0, whole_shadowed = 0;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    differ += drawn[i] != finer_mask[i];
    shadowed += drawn[i];
    whole_shadowed += whole[i];
  }
  const double steps = step_size(drawn, finer_mask);
  RecordProperty("differing_pixels", static_cast<int>(differ));
  RecordProperty("step_px", std::to_string(steps));
  RecordProperty("shadowed_share", std::to_string(static_cast<double>(shadowed) / drawn.size()));
  // measured 2026-12-25 at the short run's end: steps of 2 px (63 pixels differ; the
  // model's frustum, shadowScale 0.6: 4 px, 152), the shadow over 36 % of the picture
  EXPECT_GT(shadowed, 0.2 * drawn.size());  // the arm's shadow over the forearm and the table
  EXPECT_LT(steps, 3.0) << "shadow edges leave a twice finer map's by steps of " << steps << " px";
  EXPECT_GT(shadowed, 0.98 * whole_shadowed) << "the fitted map loses shadows";
}

}  // namespace
}  // namespace ppfc::app
