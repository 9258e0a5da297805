// Videos of finished runs (OSMesa frames into the ffmpeg program):
// ffprobe reads back H.264 of the size asked for with the frame count that
// the run's duration, --fps and --speed give; a frame from the middle shows
// more bead than one from the first second; runs side by side tile the
// picture and last as long as the longest; a draft is lighter than the full
// frame where they differ (no shadows); bad options are named.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "folder/run_folder.hpp"
#include "metrics/trace.hpp"
#include "ppfc/error.hpp"
#include "render/video.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";
// the nominal print: wider than the print head's barrel, which hides all of
// the short scenario's print from the follow camera
const std::string kNominal = std::string(PPFC_SOURCE_DIR) + "/scenarios/nominal.yaml";

bool have_program(const char* name) {
  return std::system((std::string("command -v ") + name + " > /dev/null 2>&1").c_str()) == 0;
}

// what a command printed on stdout
std::string output_of(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
    pclose(p);
  }
  return out;
}

// ffprobe's key=value lines of the first video stream, its frames counted by decoding
std::map<std::string, std::string> probe(const fs::path& video) {
  const std::string text = output_of(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of default=noprint_wrappers=1 '" +
      video.string() + "'");
  std::map<std::string, std::string> values;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) values[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return values;
}

// the frame shown at video time seconds, decoded to RGB (rows top-down)
std::vector<unsigned char> frame_at(const fs::path& video, double seconds, const fs::path& dir) {
  const fs::path raw = dir / "frame.rgb";
  fs::remove(raw);
  const std::string command = "ffmpeg -v error -y -ss " + std::to_string(seconds) + " -i '" +
                              video.string() + "' -frames:v 1 -f rawvideo -pix_fmt rgb24 '" +
                              raw.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(raw, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Pixels of the bead's colours left of the legend: the colour map runs from
// blue through green to red and the bead of a good print is green to cyan
// (small errors), strongly saturated; the skin is a pale flesh tone, the
// print head and the table grey. A pixel counts when its green or blue
// channel leads red by more than 60 (flesh has red first, grey has all
// three equal). The legend bar (the right fifth) is left out.
int bead_pixels(const std::vector<unsigned char>& rgb, int width, int height) {
  int count = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width * 4 / 5; ++x) {
      const unsigned char* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
      count += std::max(p[1], p[2]) > p[0] + 60;
    }
  }
  return count;
}

// a finished run of a scenario in dir, with --set overrides
void run_scenario(const fs::path& dir, const std::string& file = kShort,
                  const std::vector<std::string>& sets = {}) {
  const World w = build_world(compose_scenario(file, {}, sets));
  ASSERT_EQ(run_world(w, {dir.string(), true, false, {}}).metrics.outcome, Outcome::completed);
}

double run_duration(const fs::path& dir) { return load_run(dir).record.trace.back().t; }

TEST(Video, OfARunIsH264WithTheFramesAndSizeAskedAndTheBeadGrows) {
  ASSERT_TRUE(have_program("ffprobe")) << "ffprobe is missing: scripts/setup.sh installs ffmpeg";
  const fs::path dir = test::fresh_dir("video", "nominal");
  run_scenario(dir / "run", kNominal);
  VideoOptions o;  // the follow camera
  o.width = 480;
  o.height = 360;
  o.fps = 2;
  o.speed = 8;
  o.quiet = true;
  const fs::path video = dir / "print.mp4";
  const int frames = render_video((dir / "run").string(), video.string(), o);

  // N = ceil(T fps / speed) + 1: frame i at min(i speed / fps, T)
  const double t = run_duration(dir / "run");
  const int expected = static_cast<int>(std::ceil(t * 2 / 8.0 - 1e-9)) + 1;
  EXPECT_EQ(frames, expected) << "T = " << t;
  const auto info = probe(video);
  EXPECT_EQ(info.at("codec_name"), "h264");
  EXPECT_EQ(info.at("width"), "480");
  EXPECT_EQ(info.at("height"), "360");
  EXPECT_EQ(info.at("nb_read_frames"), std::to_string(expected));
  EXPECT_FALSE(fs::exists(dir / "print.part.mp4"));

  // the bead: some in the middle of the print, none yet at the start
  const double middle = 0.5 * expected / o.fps;
  const int early = bead_pixels(frame_at(video, 0.0, dir), 480, 360);
  const int mid = bead_pixels(frame_at(video, middle, dir), 480, 360);
  EXPECT_GT(mid, 200) << "middle " << middle << " s";
  EXPECT_GT(mid, 4 * early + 100) << "first second " << early << ", middle " << mid;

  // --draft: the same frames of the same scene without the shadows, the
  // floor's reflection and the anti-aliasing. Its bead is there (thinner:
  // no partly covered pixels), and where it is far from the full frame it
  // is lighter: no shadows, and the shadow-casting light drawn in the
  // scene's own pass, which lights the skin more (480x360: bead 306 of 446
  // pixels, 54086 pixels more than 48 levels off, 54053 of them lighter)
  o.draft = true;
  const fs::path draft = dir / "draft.mp4";
  EXPECT_EQ(render_video((dir / "run").string(), draft.string(), o), expected);
  EXPECT_EQ(probe(draft).at("nb_read_frames"), std::to_string(expected));
  const std::vector<unsigned char> full_mid = frame_at(video, middle, dir);
  const std::vector<unsigned char> draft_mid = frame_at(draft, middle, dir);
  ASSERT_EQ(draft_mid.size(), full_mid.size());
  const int draft_bead = bead_pixels(draft_mid, 480, 360);
  EXPECT_GT(draft_bead, mid / 2) << "full " << mid << ", draft " << draft_bead;
  int far_off = 0, lighter = 0;
  for (std::size_t i = 0; i + 2 < full_mid.size(); i += 3) {
    int most = 0, sum = 0;
    for (std::size_t c = i; c < i + 3; ++c) {
      most = std::max(most, std::abs(draft_mid[c] - full_mid[c]));
      sum += draft_mid[c] - full_mid[c];
    }
    far_off += most > 48;
    lighter += most > 48 && sum > 0;
  }
  EXPECT_GT(far_off, 1000);  // the shadows are gone
  EXPECT_GE(lighter, 0.99 * far_off) << far_off << " pixels off, " << lighter << " lighter";
}

TEST(Video, SideBySideTilesTheRunsAndLastsAsLongAsTheLongest) {
  ASSERT_TRUE(have_program("ffprobe")) << "ffprobe is missing: scripts/setup.sh installs ffmpeg";
  const fs::path dir = test::fresh_dir("video", "side_by_side");
  run_scenario(dir / "paper");
  run_scenario(dir / "clik", kShort, {"controller.kind=clik"});
  VideoOptions o;
  o.width = 160;
  o.height = 120;
  o.fps = 5;
  o.speed = 2.0;
  o.quiet = true;
  const std::string paper = (dir / "paper").string(), clik = (dir / "clik").string();
  const fs::path video = dir / "compare.mp4";
  // four tiles: two columns, two rows
  const int frames = render_side_by_side(
      {{paper, "paper"}, {clik, "clik"}, {paper, "paper"}, {clik, "clik"}}, video.string(), o);
  const double t = std::max(run_duration(dir / "paper"), run_duration(dir / "clik"));
  const int expected = static_cast<int>(std::ceil(t * 5 / 2.0 - 1e-9)) + 1;
  EXPECT_EQ(frames, expected);
  const auto info = probe(video);
  EXPECT_EQ(info.at("codec_name"), "h264");
  EXPECT_EQ(info.at("width"), "320");
  EXPECT_EQ(info.at("height"), "240");
  EXPECT_EQ(info.at("nb_read_frames"), std::to_string(expected));

  // three tiles sit in one row
  render_side_by_side({{paper, "paper"}, {clik, "clik"}, {paper, "again"}},
                      (dir / "row.mp4").string(), o);
  const auto row = probe(dir / "row.mp4");
  EXPECT_EQ(row.at("width"), "480");
  EXPECT_EQ(row.at("height"), "120");
}

TEST(Video, BadOptionsNameTheOption) {
  const auto message = [](VideoOptions o) {
    return test::error_of([&] { check_video_options(o); });
  };
  VideoOptions o;
  EXPECT_EQ(message(o), "");
  o.width = 321;  // odd: yuv420p needs even sizes
  EXPECT_EQ(message(o).rfind("--size: ", 0), 0u) << message(o);
  o = {};
  o.height = 32;
  EXPECT_EQ(message(o).rfind("--size: ", 0), 0u) << message(o);
  o = {};
  o.fps = 0;
  EXPECT_EQ(message(o).rfind("--fps: ", 0), 0u) << message(o);
  o = {};
  o.speed = -1;
  EXPECT_EQ(message(o).rfind("--speed: ", 0), 0u) << message(o);
  o = {};
  o.speed = std::nan("");
  EXPECT_EQ(message(o).rfind("--speed: ", 0), 0u) << message(o);
  o = {};
  o.camera = "top";
  EXPECT_EQ(message(o), "--camera: expected closeup, wide or follow, found 'top'");
}

}  // namespace
}  // namespace ppfc::app
