#include "common/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ppfc::app {

namespace {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const int total = static_cast<int>(s + 0.5);
  char buf[32];
  if (total >= 3600) {
    std::snprintf(buf, sizeof buf, "%d:%02d:%02d", total / 3600, total / 60 % 60, total % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%02d:%02d", total / 60, total % 60);
  }
  return buf;
}

}  // namespace

Progress::Progress(std::string label, double total, bool quiet)
    : label_(std::move(label)),
      total_(std::max(total, 1e-12)),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (!finished_ && terminal_ && !quiet_) std::fputc('\n', stderr);
}

void Progress::update(double done) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (terminal_) {
    if (since < 0.2) return;
  } else {
    // a line per tenth, or every 30 s
    const int decile = static_cast<int>(10 * std::clamp(done / total_, 0.0, 1.0));
    if (decile == last_decile_ && since < 30) return;
    last_decile_ = decile;
  }
  last_draw_ = now;
  draw(done, false);
}

void Progress::finish() {
  if (quiet_ || finished_) return;
  draw(total_, true);
  finished_ = true;
}

void Progress::draw(double done, bool final) {
  const double fraction = std::clamp(done / total_, 0.0, 1.0);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : NAN;
  if (terminal_) {
    const int width = 30, filled = static_cast<int>(fraction * width + 0.5);
    std::fprintf(stderr, "\r%s [%s%s] %5.1f%%  %s elapsed, ETA %s ", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                 100 * fraction, format_duration(elapsed).c_str(), format_duration(eta).c_str());
    if (final) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "%s: %5.1f%%, %s elapsed, ETA %s\n", label_.c_str(), 100 * fraction,
                 format_duration(elapsed).c_str(), format_duration(eta).c_str());
  }
  std::fflush(stderr);
}

}  // namespace ppfc::app
