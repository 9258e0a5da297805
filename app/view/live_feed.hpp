#pragma once

// What a running print hands its window: the rows and deposit points
// recorded since the window last looked, through a slot the run never
// waits for. The run offers what is new after every control step; when the
// window holds the slot, the run goes on and the rows go with a later step.
// The window takes them at its own rate and draws the latest, dropping the
// frames it cannot keep up with.

#include <atomic>
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "metrics/trace.hpp"

namespace ppfc::app {

// what came since the last take
struct LiveBatch {
  std::vector<TraceRow> rows;
  std::vector<DepositPoint> points;
  bool finished = false;  // the run ended (the rows are all there)
  std::string outcome;    // then: the run's outcome (empty: the run failed)
};

class LiveFeed {
 public:
  // the run's side, after each control step, with everything recorded so
  // far: the part not yet handed over, unless the window holds the slot
  void offer(const std::vector<TraceRow>& trace, const std::vector<DepositPoint>& deposit);
  // the run's side, once at its end: the rest (waiting for the slot), and the outcome
  void finish(const std::vector<TraceRow>& trace, const std::vector<DepositPoint>& deposit,
              const std::string& outcome);
  // the window's side: what has come since the last take
  LiveBatch take();
  // the window's side: the window is gone, offers are dropped from now on
  void close() { closed_ = true; }

 private:
  void hand_over(const std::vector<TraceRow>& trace, const std::vector<DepositPoint>& deposit);

  std::mutex mutex_;
  LiveBatch pending_;  // guarded by mutex_
  std::atomic<bool> closed_{false};
  // the run's side only: how much of its trace and deposit is handed over
  std::size_t rows_sent_ = 0, points_sent_ = 0;
};

}  // namespace ppfc::app
