#include "view/playback.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

namespace {

double end_of(const std::vector<TraceRow>& trace) { return trace.empty() ? 0.0 : trace.back().t; }

// 2x, 1x, 1/4x
std::string speed_text(double speed) {
  if (speed >= 1.0) return std::to_string(static_cast<long>(std::lround(speed))) + "x";
  return "1/" + std::to_string(static_cast<long>(std::lround(1.0 / speed))) + "x";
}

}  // namespace

Playback::Playback(double start, double speed)
    : time_(std::max(start, 0.0)), speed_(std::clamp(speed, kSlowest, kFastest)) {}

void Playback::advance(double wall_s, const std::vector<TraceRow>& trace) {
  if (paused_) return;
  time_ += speed_ * std::max(wall_s, 0.0);
  if (time_ >= end_of(trace)) {
    time_ = end_of(trace);
    paused_ = true;
  }
}

void Playback::press(PlayKey key, const std::vector<TraceRow>& trace) {
  switch (key) {
    case PlayKey::pause:
      // at the end, space plays the run again from its start
      if (paused_ && time_ >= end_of(trace)) time_ = 0.0;
      paused_ = !paused_;
      break;
    case PlayKey::faster:
      speed_ = std::min(2.0 * speed_, kFastest);
      break;
    case PlayKey::slower:
      speed_ = std::max(0.5 * speed_, kSlowest);
      break;
    case PlayKey::back:
      step(-1, trace);
      break;
    case PlayKey::forward:
      step(+1, trace);
      break;
    case PlayKey::restart:
      time_ = 0.0;
      break;
  }
}

// paused, on the row rows away from the one shown (the last at or before the time)
void Playback::step(int rows, const std::vector<TraceRow>& trace) {
  paused_ = true;
  if (trace.empty()) return;
  const auto after = std::upper_bound(trace.begin(), trace.end(), time_,
                                      [](double t, const TraceRow& r) { return t < r.t; });
  const long shown = std::max<long>(0, (after - trace.begin()) - 1);
  const long last = static_cast<long>(trace.size()) - 1;
  time_ = trace[static_cast<std::size_t>(std::clamp(shown + rows, 0L, last))].t;
}

std::string Playback::text() const {
  return std::string(paused_ ? "paused" : "playing") + " at " + speed_text(speed_);
}

}  // namespace ppfc::app
