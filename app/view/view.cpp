#include "view/view.hpp"

#include <GLFW/glfw3.h>

#include <cstdio>
#include <exception>
#include <thread>

#include "ppfc/error.hpp"
#include "render/replay.hpp"
#include "run/outputs.hpp"
#include "view/live_feed.hpp"
#include "view/playback.hpp"
#include "view/replay_window.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;

constexpr double kFrame = 1.0 / 60;  // s: the shortest time between two frames
// s: the same while a run goes, so that the window leaves the run its core
// and most of a second one (docs/results/speed.md)
constexpr double kLiveFrame = 1.0 / 20;

std::optional<PlayKey> play_key(int key) {
  switch (key) {
    case GLFW_KEY_SPACE:
      return PlayKey::pause;
    case GLFW_KEY_UP:
      return PlayKey::faster;
    case GLFW_KEY_DOWN:
      return PlayKey::slower;
    case GLFW_KEY_LEFT:
      return PlayKey::back;
    case GLFW_KEY_RIGHT:
      return PlayKey::forward;
    case GLFW_KEY_BACKSPACE:
      return PlayKey::restart;
    default:
      return std::nullopt;
  }
}

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", t);
  return text;
}

// state drawn into the window and saved as file
void shoot(ReplayWindow& window, const ReplayState& state, const TextRows& rows,
           const std::string& file) {
  window.draw(state, rows);
  window.save(file);
  window.window().swap();
}

// replay in window from playback until the window closes, extra rows under the replay's
void play(ReplayWindow& window, const Replay& replay, Playback playback, const TextRows& extra) {
  double last = Window::now();
  while (!window.window().closing()) {
    for (const int key : window.window().take_keys()) {
      if (window.handle(key)) continue;
      if (const std::optional<PlayKey> k = play_key(key)) playback.press(*k, replay.trace());
    }
    const double now = Window::now();
    playback.advance(now - last, replay.trace());
    last = now;
    TextRows rows = {{"replay", playback.text() + " (space, up/down, left/right)"}};
    rows.insert(rows.end(), extra.begin(), extra.end());
    window.draw(replay.at(playback.time()), rows);
    window.window().swap();
    window.window().wait(kFrame - (Window::now() - now));
  }
}

// the live window: the latest step while the run goes (the screenshot when
// it reaches the moment asked for), then the finished run replayed
void watch(ReplayWindow& window, Replay& live, LiveFeed& feed, const ViewOptions& o) {
  LiveBatch batch;
  while (!window.window().closing() && !batch.finished) {
    const double start = Window::now();
    batch = feed.take();
    live.append(batch.rows, batch.points);
    for (const int key : window.window().take_keys()) window.handle(key);
    if (live.trace().empty()) {
      window.window().wait(kFrame);
      continue;
    }
    const bool reached = o.at && live.duration() >= *o.at;
    if (!o.screenshot.empty() && (reached || batch.finished)) {
      if (!reached && o.at) {
        std::fprintf(stderr,
                     "ppfc-sim: warning: the run ended at %s, before --at %s: the screenshot "
                     "shows its end\n",
                     seconds(live.duration()).c_str(), seconds(*o.at).c_str());
      }
      const double moment = reached ? *o.at : live.duration();
      shoot(window, live.at(moment), {{"live", "the run as it reached " + seconds(moment)}},
            o.screenshot);
      return;
    }
    window.draw(live.at(live.duration()),
                {{"live", "printing (the window shows the latest step)"}});
    window.window().swap();
    window.window().wait(kLiveFrame - (Window::now() - start));
  }
  // a run that failed (no outcome) has nothing to replay
  if (window.window().closing() || live.trace().empty() || batch.outcome.empty()) return;
  play(window, live, Playback(live.duration(), 1.0), {{"run", "finished: " + batch.outcome}});
}

// the window for replay as o asks, closing after o.close_after if given
std::unique_ptr<ReplayWindow> open_window(const Replay& replay, const ViewOptions& o) {
  auto window =
      std::make_unique<ReplayWindow>(replay, o.camera, o.look, o.width, o.height, o.draft);
  if (o.close_after) window->window().close_at(Window::now() + *o.close_after);
  return window;
}

void print_frame_rate(const ReplayWindow& window) {
  std::printf("window: %s\n", window.frame_rate().c_str());
}

}  // namespace

void view_run(const std::string& run_dir, const ViewOptions& o) {
  const Replay replay{fs::path(run_dir)};
  const double at = o.at.value_or(o.screenshot.empty() ? 0.0 : replay.duration());
  if (at > replay.duration()) {
    throw Error("view: --at " + seconds(at) + " is after the end of the run in " + run_dir + " (" +
                seconds(replay.duration()) + ")");
  }
  const std::unique_ptr<ReplayWindow> window = open_window(replay, o);
  Playback playback(at, o.speed);
  if (o.screenshot.empty()) {
    play(*window, replay, playback, {});
    return print_frame_rate(*window);
  }
  playback.press(PlayKey::pause, replay.trace());
  shoot(*window, replay.at(at), {{"replay", playback.text()}}, o.screenshot);
}

RunResult run_viewed(const World& world, RunOptions options, const ViewOptions& view,
                     const std::function<void(const RunResult&)>& finished) {
  Replay live(run_setup(world), tracking_of(world));
  LiveFeed feed;
  std::unique_ptr<ReplayWindow> window = open_window(live, view);
  // the run hands its steps over without waiting, and the rest at its end
  options.keep_trace = true;
  const RecordObserver offer = [&feed](const std::vector<TraceRow>& trace,
                                       const std::vector<DepositPoint>& deposit) {
    feed.offer(trace, deposit);
  };
  RunResult result;
  std::exception_ptr failure;
  std::thread run([&] {
    try {
      result = run_world(world, options, offer);
      feed.finish(result.trace, result.deposit, outcome_text(result.metrics.outcome));
      if (finished) finished(result);
    } catch (...) {
      failure = std::current_exception();
      feed.finish({}, {}, "");
    }
  });
  // the run ends on every way out of the window
  try {
    watch(*window, live, feed, view);
  } catch (...) {
    feed.close();
    run.join();
    throw;
  }
  if (view.screenshot.empty()) print_frame_rate(*window);
  window.reset();
  feed.close();
  run.join();
  if (failure) std::rethrow_exception(failure);
  return result;
}

}  // namespace ppfc::app
