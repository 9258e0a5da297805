#include "cli/video_cli.hpp"

#include <cstdio>
#include <filesystem>
#include <regex>

#include "ppfc/error.hpp"
#include "report/fill_chart.hpp"

namespace ppfc::app {

void parse_size(const std::string& text, int& width, int& height) {
  static const std::regex size(R"(\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, size)) {
    throw Error("--size: expected WIDTHxHEIGHT in pixels (1280x720), found '" + text + "'");
  }
  width = std::stoi(m[1]);
  height = std::stoi(m[2]);
}

void VideoCli::add_options(CLI::App* c, const std::string& camera_help,
                           const std::string& size_help) {
  c->add_option("--camera", camera, camera_help);
  c->add_option("--size", size, size_help);
  c->add_option("--fps", options.fps, "video frames per second")->capture_default_str();
  c->add_option("--speed", options.speed, "sim seconds per video second")->capture_default_str();
  c->add_flag("--draft", options.draft,
              "frames without anti-aliasing, shadows or the floor's reflection: about a third of "
              "the time, a preview");
}

VideoOptions VideoCli::checked() const {
  VideoOptions o = options;
  if (!camera.empty()) o.camera = camera;
  if (!size.empty()) parse_size(size, o.width, o.height);
  check_video_options(o);
  return o;
}

void print_rendered(const std::vector<std::string>& files) {
  for (const std::string& f : files) std::printf("rendered %s\n", f.c_str());
}

std::vector<std::string> render_stills(const std::string& run_dir, const RenderOptions& options) {
  std::vector<std::string> files = render_run(run_dir, options);
  if (options.out.empty()) {
    if (std::string fill = write_fill_picture(run_dir); !fill.empty()) files.push_back(fill);
  }
  return files;
}

CLI::App* RenderCommand::add(CLI::App& app) {
  CLI::App* c = app.add_subcommand("render", "off-screen pictures or a video of a finished run");
  c->add_option("run_dir", run_dir, "a ppfc-sim run folder")->required();
  c->add_option("--out", options.out, "PNG file (one camera)");
  c->add_option("--video", video.file, "an H.264 video of the run (FILE.mp4) instead of stills");
  video.add_options(c,
                    "stills: closeup, wide or all (default all); video: closeup, wide or follow "
                    "(default follow)",
                    "WxH pixels (stills 1600x1200, video 1280x720)");
  c->add_flag("--quiet", video.options.quiet, "no progress bar on stderr");
  c->footer(
      "A video has N = ceil(T * fps / speed) + 1 frames (T the run's sim time), frame i at sim\n"
      "time min(i * speed / fps, T), encoded H.264 (yuv420p) by the ffmpeg program.");
  return c;
}

int RenderCommand::operator()() const {
  if (video.file.empty()) {
    if (video.options.draft) {
      throw Error(
          "--draft: drafts are a video's frames (--video FILE.mp4); stills are drawn in full");
    }
    RenderOptions o = options;
    if (!video.camera.empty()) o.camera = video.camera;
    if (!video.size.empty()) parse_size(video.size, o.width, o.height);
    print_rendered(render_stills(run_dir, o));
    return 0;
  }
  const VideoOptions o = video.checked();
  const int frames = render_video(run_dir, video.file, o);
  std::printf("rendered %s: %d frames, %dx%d at %g fps, %g sim s per video s\n", video.file.c_str(),
              frames, o.width, o.height, o.fps, o.speed);
  return 0;
}

}  // namespace ppfc::app
