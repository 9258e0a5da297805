#include "render/encoder.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "ppfc/error.hpp"
#include "render/offscreen.hpp"

extern char** environ;

namespace ppfc::app {

namespace fs = std::filesystem;

std::string find_encoder() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  throw Error(
      "render --video: no H.264 encoder: the program ffmpeg is not on PATH; install Debian's "
      "ffmpeg package (apt-get install ffmpeg, as scripts/setup.sh does)");
}

namespace {

// ffmpeg's command line: raw RGB frames on stdin, H.264 in yuv420p (what
// players expect) into file. x264's veryfast preset at crf 18: half the
// encoder's time of medium for a file of the same size on these pictures
// (docs/results/video.md)
std::vector<std::string> ffmpeg_arguments(const std::string& program, const fs::path& file,
                                          int width, int height, double fps) {
  std::ostringstream size, rate;
  size << width << "x" << height;
  rate << fps;
  return {program,     "-hide_banner", "-loglevel",  "error",       "-y",       "-f",
          "rawvideo",  "-pix_fmt",     "rgb24",      "-video_size", size.str(), "-framerate",
          rate.str(),  "-i",           "pipe:0",     "-an",         "-c:v",     "libx264",
          "-preset",   "veryfast",     "-crf",       "18",          "-pix_fmt", "yuv420p",
          "-movflags", "+faststart",   file.string()};
}

// program with args, its stdin the read end of a new pipe; returns the
// write end
pid_t spawn_with_pipe(const std::vector<std::string>& args, int& write_end) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw Error("render --video: cannot make a pipe to ffmpeg");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (failed != 0) {
    ::close(fds[1]);
    throw Error("render --video: cannot start " + args[0]);
  }
  write_end = fds[1];
  return pid;
}

}  // namespace

VideoEncoder::VideoEncoder(const fs::path& file, int width, int height, double fps)
    : file_(file), width_(width), height_(height) {
  if (width % 2 != 0 || height % 2 != 0) {
    throw Error("render --video: H.264 in yuv420p needs an even width and height, found " +
                std::to_string(width) + "x" + std::to_string(height));
  }
  const std::string program = find_encoder();
  partial_ = file.parent_path() / (file.stem().string() + ".part" + file.extension().string());
  // a reader that has gone (ffmpeg failed) gives a write error, not SIGPIPE
  std::signal(SIGPIPE, SIG_IGN);
  int fd = -1;
  pid_ = spawn_with_pipe(ffmpeg_arguments(program, partial_, width, height, fps), fd);
  pipe_ = ::fdopen(fd, "wb");
}

VideoEncoder::~VideoEncoder() {
  if (pipe_) std::fclose(pipe_);
  if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
  std::error_code ignored;
  if (pid_ > 0) fs::remove(partial_, ignored);
}

void VideoEncoder::write(const Picture& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw Error("render --video: a frame of another size than the video's");
  }
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = height_ - 1; y >= 0; --y) {
    if (std::fwrite(&frame.rgb[y * row], 1, row, pipe_) != row) {
      finish();  // throws with ffmpeg's status
      throw Error("render --video: ffmpeg stopped reading frames for " + file_.string());
    }
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (pid_ <= 0) return;
  const bool flushed = std::fclose(pipe_) == 0;
  pipe_ = nullptr;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  const bool ok = flushed && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::error_code ignored;
  if (!ok) {
    fs::remove(partial_, ignored);
    throw Error("render --video: ffmpeg failed writing " + file_.string() + " (exit status " +
                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                "; its message is above)");
  }
  fs::rename(partial_, file_);
}

}  // namespace ppfc::app
