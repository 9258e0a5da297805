#pragma once

// H.264 video through Debian's `ffmpeg` program: raw RGB frames go down a
// pipe into `ffmpeg -f rawvideo -pix_fmt rgb24 ... -c:v libx264 -pix_fmt
// yuv420p`. A separate program rather than libavcodec/libavformat: the
// testbed neither links nor builds against the codec libraries (stills and
// runs work without them), the encoder's options are ffmpeg's own
// documented command line, and a missing encoder is found at run time with
// a clear message instead of at build time.

#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace ppfc::app {

struct Picture;  // render/offscreen.hpp

// the ffmpeg program on PATH; throws ppfc::Error saying how to install it
// when there is none
std::string find_encoder();

class VideoEncoder {
 public:
  // starts ffmpeg writing file (through a temporary next to it, renamed when
  // finished) at fps frames per second of width x height (both even)
  VideoEncoder(const std::filesystem::path& file, int width, int height, double fps);
  // a video not finished is removed, and ffmpeg stopped
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // one frame, rows bottom-up as OpenGL reads them (flipped here)
  void write(const Picture& frame);
  // closes the pipe, waits for ffmpeg and renames the file; throws
  // ppfc::Error when ffmpeg failed
  void finish();
  int frames() const { return frames_; }

 private:
  std::filesystem::path file_, partial_;
  int width_, height_, frames_ = 0;
  pid_t pid_ = -1;
  std::FILE* pipe_ = nullptr;
};

}  // namespace ppfc::app
