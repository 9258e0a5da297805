// Off-screen pictures (OSMesa): a finished short run renders from both
// cameras into PNGs of the requested size; bad folders and cameras are named.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "ppfc/error.hpp"
#include "render/render.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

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
  o.width = 320;
  o.height = 240;
  const std::vector<std::string> files = render_run(dir.string(), o);
  ASSERT_EQ(files.size(), 2u);  // closeup, wide
  for (const char* name : {"render_closeup.png", "render_wide.png"}) {
    const fs::path f = dir / name;
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_EQ(png_size(f), std::make_pair(320u, 240u)) << f;
    // a picture, not a blank frame: compressed RGB of this size is far above 1 kB
    EXPECT_GT(fs::file_size(f), 10000u) << f;
  }

  o.camera = "top";
  EXPECT_THROW(render_run(dir.string(), o), Error);
  try {
    render_run((dir / "nowhere").string(), {});
    ADD_FAILURE() << "rendered a folder that is not a run";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.yaml is missing"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ppfc::app
