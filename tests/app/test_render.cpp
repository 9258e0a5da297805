// Off-screen pictures (OSMesa): a finished short run renders from both
// cameras into PNGs of the requested size; bad folders and cameras are named.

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
#include "render/render.hpp"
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
    // arm's white links in the wide view (measured 2026-12-24 at 640 x 480:
    // 610 / 2134 colours, the most common 8 / 25 %, luminance spread 69 / 76,
    // white 19 / 5.1 %; a blank frame has one colour and no spread)
    const Scene p = scene_of(f);
    const bool wide = std::string(name) == "render_wide.png";
    RecordProperty(std::string(name) + "_colours", static_cast<int>(p.colours));
    RecordProperty(std::string(name) + "_most_common", std::to_string(p.most_common));
    RecordProperty(std::string(name) + "_luminance_std", std::to_string(p.luminance_std));
    RecordProperty(std::string(name) + "_white", std::to_string(p.white));
    EXPECT_GT(p.colours, wide ? 1400u : 400u) << f;
    EXPECT_LT(p.most_common, 0.4) << f;
    EXPECT_GT(p.luminance_std, 45.0) << f;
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

}  // namespace
}  // namespace ppfc::app
