#pragma once

#include <algorithm>
#include <array>

namespace ppfc {

// SolveMode::deadline's estimate of what one more SQP iteration costs, and
// the decision whether to start it. The solver calls checkpoint() between
// iterations (after an accepted step, and before an outer iteration poses
// its segments again); each call records the interval since the last one.
// The estimate is the longest interval of the last kWindow, so that an
// iteration as slow as the slowest seen lately still fits, and one that
// took longer than the whole deadline is left out: that is the scheduler
// taking the core (a slice is milliseconds), which no estimate can plan
// for, and keeping it would cut every solve of the window to its first
// iteration. Sized once; nothing allocates.
class IterationBudget {
 public:
  static constexpr int kWindow = 256;

  // a solve starts at start_s, to end by start_s + deadline_s
  void start(double start_s, double deadline_s) {
    last_s_ = start_s;
    end_s_ = start_s + deadline_s;
    deadline_s_ = deadline_s;
  }
  // the interval since the last checkpoint recorded; true when another
  // iteration, as long as the estimate, would still end by the deadline
  bool allows_another(double now_s) {
    record(now_s - last_s_);
    last_s_ = now_s;
    return now_s + estimate_s() <= end_s_;
  }
  double estimate_s() const { return worst_s_; }
  int samples() const { return count_; }

 private:
  void record(double interval_s) {
    if (!(interval_s >= 0.0 && interval_s <= deadline_s_)) return;
    const double dropped = window_[next_];
    window_[next_] = interval_s;
    next_ = (next_ + 1) % kWindow;
    count_ = std::min(count_ + 1, kWindow);
    if (interval_s >= worst_s_) {
      worst_s_ = interval_s;
    } else if (dropped >= worst_s_) {
      worst_s_ = *std::max_element(window_.begin(), window_.begin() + count_);
    }
  }

  std::array<double, kWindow> window_{};
  int next_ = 0, count_ = 0;
  double worst_s_ = 0.0, last_s_ = 0.0, end_s_ = 0.0, deadline_s_ = 0.0;
};

}  // namespace ppfc
