// The window (ppfc-sim view and run --view, under a virtual display,
// xvfb-run, which scripts/setup.sh installs: a missing xvfb-run fails these
// tests): a screenshot from the middle of a short run shows the arm and the
// bead; run --view leaves the same results as a run without it, bit for bit
// (the machine's timings aside); without a display both say what to do and
// exit 2. The replay's clock and the live slot are checked without a window.

#include <gtest/gtest.h>
#include <png.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/metric_facts.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"
#include "view/live_feed.hpp"
#include "view/playback.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

// a short raster large enough for its bead to show beside the print head's
// barrel (40 mm wide): 600 mm^2 at 12 mm/s, about 35 s of sim time
const std::string kScenario = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";
const std::vector<std::string> kSets = {"path.area_mm2=600", "path.speed_mm_s=12"};
// a camera that has the arm's base, the print head and the print in view
const std::string kLook = "--look 135,-20,0.35";

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

// a shell command line, its stdout and stderr kept in dir
Outcome shell(const fs::path& dir, const std::string& command) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const int status =
      std::system((command + " > '" + out.string() + "' 2> '" + err.string() + "'").c_str());
  Outcome o;
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  o.out = test::read_text(out);
  o.err = test::read_text(err);
  return o;
}

std::string ppfc_sim(const std::string& args) { return std::string("'") + PPFC_SIM + "' " + args; }

// ppfc-sim under a virtual display of its own. In the sanitizer build it is
// checked for memory errors but not for leaks: Mesa's software renderer
// behind the window is unloaded when the window closes, so LeakSanitizer can
// no longer name the driver's leftovers and tests/lsan.supp cannot match them.
Outcome on_display(const fs::path& dir, const std::string& args) {
  const Outcome o = shell(dir, "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" " +
                                   std::string("xvfb-run -a ") + ppfc_sim(args));
  EXPECT_NE(o.exit_code, 127) << "xvfb-run is missing: scripts/setup.sh installs xvfb";
  return o;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// the short run, finished in dir; returns its duration
double short_run(const fs::path& dir) {
  const RunResult r =
      run_world(build_world(load_scenario(kScenario, kSets)), {dir.string(), true, true, {}});
  EXPECT_EQ(r.metrics.outcome, app::Outcome::completed);
  return r.trace.back().t;
}

// what a screenshot holds: the bead's pixels (saturated colours, the legend's
// column aside: nothing else in the scene is) and the arm's (near white, the
// overlay's text and the legend aside: the arm's links are the only white)
struct Pixels {
  int width = 0, height = 0;
  long bead = 0, arm = 0;
};

Pixels count_pixels(const fs::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Pixels p;
  if (!png_image_begin_read_from_file(&image, file.c_str())) {
    ADD_FAILURE() << file << ": " << image.message;
    return p;
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) << file;
  p.width = static_cast<int>(image.width);
  p.height = static_cast<int>(image.height);
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const unsigned char* c = &rgb[3 * (static_cast<std::size_t>(y) * p.width + x)];
      const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
      const bool legend = x > 3 * p.width / 4, text = x < p.width / 3 && y < p.height / 3;
      if (!legend && hi > 60 && hi - lo > 0.6 * hi) ++p.bead;
      if (!legend && !text && lo > 190 && hi - lo < 20) ++p.arm;
    }
  }
  return p;
}

TEST(View, ScreenshotAtTheMiddleShowsTheArmAndTheBead) {
  const fs::path dir = test::fresh_dir("view", "screenshot");
  const double middle = 0.5 * short_run(dir / "run");
  const std::string view = "view " + quoted(dir / "run") + " " + kLook + " --screenshot ";
  const Outcome start = on_display(dir, view + quoted(dir / "start.png") + " --at 0");
  ASSERT_EQ(start.exit_code, 0) << start.err;
  const Outcome mid =
      on_display(dir, view + quoted(dir / "middle.png") + " --at " + std::to_string(middle));
  ASSERT_EQ(mid.exit_code, 0) << mid.err;

  const Pixels at_start = count_pixels(dir / "start.png"),
               at_middle = count_pixels(dir / "middle.png");
  EXPECT_EQ(at_middle.width, 1280);
  EXPECT_EQ(at_middle.height, 800);
  // no bead before the print, a bead of some hundred pixels halfway
  EXPECT_LT(at_start.bead, 20);
  EXPECT_GT(at_middle.bead, 150);
  // the arm's base stands in the picture (a few percent of it) in both
  EXPECT_GT(at_start.arm, 10000);
  EXPECT_GT(at_middle.arm, 10000);
  // --draft: the window's frames without shadows or anti-aliasing, the bead
  // as much in view; --close-after closes a replay, printing its frame rate
  const Outcome draft = on_display(
      dir, view + quoted(dir / "draft.png") + " --at " + std::to_string(middle) + " --draft");
  ASSERT_EQ(draft.exit_code, 0) << draft.err;
  EXPECT_GT(count_pixels(dir / "draft.png").bead, 150);
  const Outcome timed =
      on_display(dir, "view " + quoted(dir / "run") + " --draft --close-after 1.5");
  ASSERT_EQ(timed.exit_code, 0) << timed.err;
  long frames = 0;
  double seconds = 0;
  ASSERT_EQ(std::sscanf(timed.out.c_str(), "window: %ld frames in %lf s", &frames, &seconds), 2)
      << timed.out;
  EXPECT_GE(frames, 1);  // how many is the machine's speed, not asserted
  EXPECT_GE(seconds, 0.0);
  // a moment after the run's end is refused before any window opens
  const Outcome late = shell(dir, ppfc_sim(view + quoted(dir / "late.png") + " --at 1000"));
  EXPECT_EQ(late.exit_code, 2);
  EXPECT_NE(late.err.find("is after the end of the run"), std::string::npos) << late.err;
}

// metrics.json as an object without the entries the machine sets (timings, wall time)
nlohmann::json machine_free_metrics(const fs::path& dir) {
  nlohmann::json m = nlohmann::json::parse(test::read_text(dir / "metrics.json"));
  for (auto it = m.begin(); it != m.end();) it = depends_on_machine(it.key()) ? m.erase(it) : ++it;
  return m;
}

TEST(View, RunWithTheWindowLeavesTheSameResultsBitForBit) {
  const fs::path dir = test::fresh_dir("view", "run_view");
  std::string run = "run '" + kScenario + "' --quiet";
  for (const std::string& s : kSets) run += " --set " + s;
  const Outcome plain = shell(dir, ppfc_sim(run + " --out " + quoted(dir / "plain")));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const Outcome viewed =
      on_display(dir, run + " --out " + quoted(dir / "viewed") + " --view " + kLook +
                          " --screenshot " + quoted(dir / "live.png") + " --at 17");
  ASSERT_EQ(viewed.exit_code, 0) << viewed.err;

  const nlohmann::json a = machine_free_metrics(dir / "plain"),
                       b = machine_free_metrics(dir / "viewed");
  EXPECT_GT(a.size(), 30u);
  for (const auto& [key, value] : a.items()) {
    ASSERT_TRUE(b.contains(key)) << key;
    EXPECT_EQ(value.dump(17), b.at(key).dump(17)) << key;
  }
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(test::read_text(dir / "plain" / "deposit.csv"),
            test::read_text(dir / "viewed" / "deposit.csv"));
  // and the window saw the run as it reached 17 s
  EXPECT_GT(count_pixels(dir / "live.png").bead, 150);
}

TEST(View, WithoutADisplayBothSayWhatToDoAndExit2) {
  const fs::path dir = test::fresh_dir("view", "no_display");
  short_run(dir / "run");
  for (const std::string& args :
       {"view " + quoted(dir / "run"),
        "run '" + kScenario + "' --quiet --view --out " + quoted(dir / "live")}) {
    const Outcome o = shell(dir, "env -u DISPLAY " + ppfc_sim(args));
    EXPECT_EQ(o.exit_code, 2) << args;
    EXPECT_NE(o.err.find("cannot open a window"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("DISPLAY is not set"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("xvfb-run -a"), std::string::npos) << o.err;
  }
  // nothing ran
  EXPECT_FALSE(fs::exists(dir / "live" / "metrics.json"));
}

// the replay's clock on a trace of rows 10 ms apart
std::vector<TraceRow> rows(int n) {
  std::vector<TraceRow> trace(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) trace[static_cast<std::size_t>(i)].t = 0.01 * i;
  return trace;
}

TEST(Playback, SpaceArrowsAndTheEnd) {
  const std::vector<TraceRow> trace = rows(101);  // 0 to 1 s
  Playback p(0.2, 1.0);
  p.advance(0.1, trace);
  EXPECT_DOUBLE_EQ(p.time(), 0.3);
  p.press(PlayKey::faster, trace);
  p.press(PlayKey::faster, trace);
  EXPECT_EQ(p.speed(), 4.0);
  EXPECT_EQ(p.text(), "playing at 4x");
  p.press(PlayKey::slower, trace);
  p.advance(0.1, trace);
  EXPECT_NEAR(p.time(), 0.5, 1e-12);
  // right pauses and steps one row; left steps back past it
  p.press(PlayKey::forward, trace);
  EXPECT_TRUE(p.paused());
  EXPECT_DOUBLE_EQ(p.time(), trace[51].t);
  p.press(PlayKey::back, trace);
  p.press(PlayKey::back, trace);
  EXPECT_DOUBLE_EQ(p.time(), trace[49].t);
  p.advance(1.0, trace);  // paused: the time stays
  EXPECT_DOUBLE_EQ(p.time(), trace[49].t);
  // played to the end it stops there; space then plays it again from the start
  p.press(PlayKey::pause, trace);
  p.advance(10.0, trace);
  EXPECT_TRUE(p.paused());
  EXPECT_DOUBLE_EQ(p.time(), 1.0);
  p.press(PlayKey::pause, trace);
  EXPECT_FALSE(p.paused());
  EXPECT_EQ(p.time(), 0.0);
  // the speed stays in [1/64, 64]
  for (int i = 0; i < 10; ++i) p.press(PlayKey::slower, trace);
  EXPECT_EQ(p.text(), "playing at 1/64x");
}

TEST(LiveFeed, EveryRowArrivesOnceAndInOrderWhateverTheWindowMissed) {
  std::vector<TraceRow> trace;
  std::vector<DepositPoint> deposit;
  LiveFeed feed;
  std::vector<TraceRow> seen;
  for (int i = 0; i < 50; ++i) {
    trace.push_back({});
    trace.back().t = i;
    if (i % 2 == 0) deposit.push_back({double(i), Eigen::Vector3d::Zero(), 0.0});
    feed.offer(trace, deposit);
    if (i % 7 == 0) {  // the window looks now and then
      const LiveBatch b = feed.take();
      seen.insert(seen.end(), b.rows.begin(), b.rows.end());
      EXPECT_FALSE(b.finished);
    }
  }
  feed.finish(trace, deposit, "completed");
  const LiveBatch last = feed.take();
  seen.insert(seen.end(), last.rows.begin(), last.rows.end());
  EXPECT_TRUE(last.finished);
  EXPECT_EQ(last.outcome, "completed");
  ASSERT_EQ(seen.size(), trace.size());
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i].t, trace[i].t) << i;
  // once the window is gone, offers are dropped
  feed.close();
  trace.push_back({});
  feed.offer(trace, deposit);
  EXPECT_TRUE(feed.take().rows.empty());
}

}  // namespace
}  // namespace ppfc::app
