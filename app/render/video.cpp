#include "render/video.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <thread>

#include "common/parallel.hpp"
#include "common/progress.hpp"
#include "metrics/metrics.hpp"
#include "ppfc/error.hpp"
#include "render/encoder.hpp"
#include "render/frame_queue.hpp"
#include "render/offscreen.hpp"
#include "render/replay.hpp"
#include "render/replay_scene.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;

int video_frame_count(double duration, double fps, double speed) {
  return static_cast<int>(std::ceil(std::max(0.0, duration) * fps / speed - 1e-9)) + 1;
}

double video_frame_time(int i, double duration, double fps, double speed) {
  return std::min(i * speed / fps, duration);
}

void check_video_options(const VideoOptions& o) {
  const auto& cameras = view_names();
  if (std::find(cameras.begin(), cameras.end(), o.camera) == cameras.end()) {
    throw Error("--camera: expected closeup, wide or follow, found '" + o.camera + "'");
  }
  if (o.width < 64 || o.height < 64 || o.width > 8192 || o.height > 8192 || o.width % 2 != 0 ||
      o.height % 2 != 0) {
    throw Error(
        "--size: expected an even width and height in [64, 8192] (H.264 in yuv420p), "
        "found " +
        std::to_string(o.width) + "x" + std::to_string(o.height));
  }
  if (!(o.fps >= 1.0 && o.fps <= 240.0)) {
    throw Error("--fps: expected frames per second in [1, 240], found " + std::to_string(o.fps));
  }
  if (!(o.speed > 0.0 && std::isfinite(o.speed))) {
    throw Error("--speed: expected sim seconds per video second > 0, found " +
                std::to_string(o.speed));
  }
}

namespace {

// one run of the video: its replay and its tile's label
struct Run {
  explicit Run(const fs::path& dir) : replay(dir) {}
  Replay replay;
  TextRows label;
};

// what a video's frames are drawn from, shared by the threads that draw them
struct Video {
  std::vector<std::unique_ptr<Run>> runs;
  int columns = 1, rows = 1, frames = 0;
  double duration = 0.0;
  View fixed;  // the first run's preset
};

// the camera of frame at state: the preset's fixed place, or the nozzle's
View frame_view(const VideoOptions& o, const View& fixed, const Replay& r, const ReplayState& s) {
  return o.camera == "follow" ? make_view(o.camera, r, s) : fixed;
}

// a tile's label: its controller and the final metrics of its metrics.json
TextRows tile_label(const VideoTile& tile, const Replay& replay) {
  TextRows rows = {{"controller", tile.label}};
  if (!replay.metrics()) return rows.push_back({"metrics", "none (no metrics.json)"}), rows;
  const RunMetrics& m = *replay.metrics();
  const auto mm = [](double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3f mm", v);
    return std::string(text);
  };
  char completion[32];
  std::snprintf(completion, sizeof completion, "%.1f %%", 100.0 * m.path_completion);
  rows.insert(rows.end(), {{"outcome", outcome_text(m.outcome)},
                           {"final: tracking rms", mm(m.tracking_rms_mm)},
                           {"position rms", mm(m.position_rms_mm)},
                           {"layer rms", mm(m.layer_height_rms_error_mm)},
                           {"bead placement rms", mm(m.bead_placement_rms_mm)},
                           {"completion", completion}});
  return rows;
}

// tile's picture into frame (rows bottom-up) at column c and row r from the top
void place(const Picture& tile, int c, int r, Picture& frame) {
  const int rows = frame.height / tile.height;
  const std::size_t tile_row = static_cast<std::size_t>(tile.width) * 3;
  const std::size_t frame_row = static_cast<std::size_t>(frame.width) * 3;
  for (int y = 0; y < tile.height; ++y) {
    const std::size_t to =
        (static_cast<std::size_t>(rows - 1 - r) * tile.height + y) * frame_row + c * tile_row;
    std::copy_n(&tile.rgb[y * tile_row], tile_row, &frame.rgb[to]);
  }
}

}  // namespace

int render_video(const std::string& run_dir, const std::string& file, const VideoOptions& o) {
  return render_side_by_side({{run_dir, ""}}, file, o);
}

namespace {

// the runs, their shared colour scale and camera, the frames
Video load_video(const std::vector<VideoTile>& tiles, const VideoOptions& o) {
  Video v;
  const int n = static_cast<int>(tiles.size());
  v.columns = n <= 3 ? n : static_cast<int>(std::ceil(std::sqrt(n)));
  v.rows = (n + v.columns - 1) / v.columns;
  for (const VideoTile& t : tiles) {
    v.runs.push_back(std::make_unique<Run>(t.run_dir));
    if (n > 1) v.runs.back()->label = tile_label(t, v.runs.back()->replay);
    v.duration = std::max(v.duration, v.runs.back()->replay.duration());
  }
  // the same colour scale in every tile, the widest
  double scale = 0.0;
  for (const auto& run : v.runs) scale = std::max(scale, run->replay.scale_mm());
  for (const auto& run : v.runs) run->replay.set_scale_mm(scale);
  // the same camera in every tile: the first run's preset
  const Replay& first = v.runs.front()->replay;
  v.fixed = make_view(o.camera, first, first.at(0.0));
  v.frames = video_frame_count(v.duration, o.fps, o.speed);
  return v;
}

// frames worker, worker + workers, ... into queue, drawn in an OSMesa
// context of this thread with a scene and a MuJoCo context per run
void draw_frames(const Video& v, const VideoOptions& o, int worker, int workers,
                 FrameQueue& queue) {
  const OffscreenCanvas canvas(o.width, o.height);
  std::vector<std::unique_ptr<ReplayScene>> scenes;
  std::vector<ContextPtr> contexts;
  for (const auto& run : v.runs) {
    scenes.push_back(std::make_unique<ReplayScene>(run->replay, o.width, o.height,
                                                   o.draft ? Quality::draft : Quality::video));
    contexts.push_back(canvas.make_context(*scenes.back()));
  }
  Picture tile;
  for (int i = worker; i < v.frames && queue.wait_turn(i); i += workers) {
    Picture frame{v.columns * o.width, v.rows * o.height, {}};
    frame.rgb.assign(static_cast<std::size_t>(frame.width) * frame.height * 3, 0);
    const double t = video_frame_time(i, v.duration, o.fps, o.speed);
    for (std::size_t k = 0; k < v.runs.size(); ++k) {
      const Run& run = *v.runs[k];
      const ReplayState state = run.replay.at(t);
      canvas.draw(*scenes[k], *contexts[k], state, frame_view(o, v.fixed, run.replay, state), tile,
                  run.label);
      const int c = static_cast<int>(k) % v.columns, r = static_cast<int>(k) / v.columns;
      place(tile, c, r, frame);
    }
    queue.put(i, std::move(frame));
  }
}

}  // namespace

// Frames on every core: a thread per core draws every workers-th frame in
// its own OSMesa context, the encoder takes them in order.
int render_side_by_side(const std::vector<VideoTile>& tiles, const std::string& file,
                        const VideoOptions& o) {
  check_video_options(o);
  if (tiles.empty()) throw Error("render --video: no run to render");
  find_encoder();  // before the runs are loaded
  const Video v = load_video(tiles, o);
  VideoEncoder encoder(file, v.columns * o.width, v.rows * o.height, o.fps);
  Progress progress("video " + fs::path(file).filename().string(), v.frames, o.quiet);
  const int workers = worker_count(o.threads, static_cast<std::size_t>(v.frames));
  FrameQueue queue(2 * workers);
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(workers));
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) {
    threads.emplace_back([&, w] {
      try {
        draw_frames(v, o, w, workers, queue);
      } catch (...) {
        failures[static_cast<std::size_t>(w)] = std::current_exception();
        queue.stop();
      }
    });
  }
  const auto join = [&] {
    queue.stop();
    for (std::thread& t : threads) t.join();
  };
  try {
    Picture frame;
    for (int i = 0; i < v.frames && queue.take(i, frame); ++i) {
      encoder.write(frame);
      progress.update(i + 1);
    }
  } catch (...) {
    join();
    throw;
  }
  join();
  for (const std::exception_ptr& f : failures) {
    if (f) std::rethrow_exception(f);
  }
  encoder.finish();
  progress.finish();
  return v.frames;
}

}  // namespace ppfc::app
