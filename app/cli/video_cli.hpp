#pragma once

// ppfc-sim's command-line pieces for pictures and videos: the render
// command, and --video with its options (--fps, --speed, --camera, --size),
// shared by render, run and compare (whose videos are
// compare/compare_videos.hpp's).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "render/encoder.hpp"
#include "render/render.hpp"
#include "render/video.hpp"

namespace ppfc::app {

// --video FILE and the options that shape it
struct VideoCli {
  std::string file;    // "" when no video is asked for
  std::string size;    // WxH, "" for the default
  std::string camera;  // "" for the default
  VideoOptions options;

  // adds --camera, --size, --fps and --speed to c (--video itself is the
  // caller's: a file for render and run, a flag for compare)
  void add_options(CLI::App* c, const std::string& camera_help, const std::string& size_help);
  // the options with --camera and --size read (without --size: the size
  // already in options); throws ppfc::Error naming the bad option, before
  // any run or frame
  VideoOptions checked() const;
};

// "WxH" as width and height; throws ppfc::Error naming --size
void parse_size(const std::string& text, int& width, int& height);

// ppfc-sim render: off-screen pictures of a finished run, or its video
struct RenderCommand {
  std::string run_dir;
  RenderOptions options;
  VideoCli video;

  CLI::App* add(CLI::App& app);
  int operator()() const;
};

// the files written, one line each
void print_rendered(const std::vector<std::string>& files);
// render_run's stills, and fill.png of a filled wound (report/fill_chart.hpp)
// beside them when they go into the run folder
std::vector<std::string> render_stills(const std::string& run_dir, const RenderOptions& options);

}  // namespace ppfc::app
