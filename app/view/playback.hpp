#pragma once

// The replay's clock: the sim time shown, how fast it runs against the wall
// clock, paused or not. Space pauses (at the end it starts again), up and
// down double and halve the speed, left and right pause and step by one
// trace row (one control period), Backspace goes back to the start. No
// window here: the keys come as PlayKey.

#include <string>
#include <vector>

#include "metrics/trace.hpp"

namespace ppfc::app {

enum class PlayKey { pause, faster, slower, back, forward, restart };

class Playback {
 public:
  static constexpr double kSlowest = 1.0 / 64, kFastest = 64.0;

  // at sim time start, playing at speed (sim seconds per wall second,
  // clamped to [kSlowest, kFastest])
  Playback(double start, double speed);

  // wall_s later: the time moves on by speed * wall_s while playing, and
  // stops (paused) at the trace's end
  void advance(double wall_s, const std::vector<TraceRow>& trace);
  void press(PlayKey key, const std::vector<TraceRow>& trace);

  double time() const { return time_; }
  double speed() const { return speed_; }
  bool paused() const { return paused_; }
  // "playing at 2x", "paused at 1/4x"
  std::string text() const;

 private:
  void step(int rows, const std::vector<TraceRow>& trace);

  double time_, speed_;
  bool paused_ = false;
};

}  // namespace ppfc::app
