#pragma once

// A finished run as an H.264 video (ppfc-sim render RUN_DIR --video FILE):
// the arm moving over the skin (moved by the patient's motion), the bead
// growing behind the nozzle in the colours of the stills, the legend, and an
// overlay with the time, the progress along the path and the current
// tracking and layer errors. And several runs of one scenario and seed side
// by side (ppfc-sim compare --video): one tile per run, the same camera and
// the same sim time in every tile, each labelled with its controller and its
// final metrics; a run that ended earlier holds its last frame.
//
// Frames: a run of duration T (its last trace row) at `speed` sim seconds per
// video second and `fps` frames per second has
//   N = ceil(T * fps / speed) + 1
// frames (ceil with a 1e-9 allowance for rounding), frame i showing sim time
// min(i * speed / fps, T): the first frame is the start, the last the end.

#include <string>
#include <vector>

namespace ppfc::app {

// sim seconds per video second unless --speed says otherwise: the nominal
// run (84 s of sim time) in 21 s of video
inline constexpr double kDefaultVideoSpeed = 4.0;

struct VideoOptions {
  std::string camera = "follow";   // closeup, wide or follow (replay_scene.hpp)
  int width = 1280, height = 720;  // of the video, or of each tile side by side
  double fps = 30.0;
  double speed = kDefaultVideoSpeed;
  bool quiet = false;  // no progress bar on stderr
  int threads = 0;     // frames drawn at once, each on a thread of its own (0: a core each)
  bool draft = false;  // frames at Quality::draft (replay_scene.hpp), else Quality::video
};

// N above
int video_frame_count(double duration, double fps, double speed);
// frame i's sim time
double video_frame_time(int i, double duration, double fps, double speed);

// Throws ppfc::Error naming the option (--camera, --size, --fps, --speed)
// when it is out of range: a size must be even (yuv420p), in [64, 8192].
void check_video_options(const VideoOptions& options);

// run_dir's video into file (its folder must exist); returns its frame count.
// Throws ppfc::Error for bad options, a folder that is not a finished run,
// a missing encoder (before any frame is drawn) or an encoder that failed.
int render_video(const std::string& run_dir, const std::string& file, const VideoOptions& options);

// one tile of a side-by-side video: a run folder and its name
struct VideoTile {
  std::string run_dir;
  std::string label;  // the controller
};

// the tiles side by side in one video (columns: all of them up to 3, else
// ceil(sqrt(n)); rows as needed; each tile options.width x options.height),
// labelled with their metrics.json; returns the frame count, that of the
// longest run
int render_side_by_side(const std::vector<VideoTile>& tiles, const std::string& file,
                        const VideoOptions& options);

}  // namespace ppfc::app
