#pragma once

// Video frames drawn on several threads and written by one, in order: a
// worker draws frame i once it is within `window` frames of the next one
// to write (so that at most that many wait in memory), the writer takes
// them one after the other. Either side can stop the other (a failure).

#include <condition_variable>
#include <map>
#include <mutex>

#include "render/offscreen.hpp"

namespace ppfc::app {

class FrameQueue {
 public:
  explicit FrameQueue(int window) : window_(window) {}

  // a worker: waits until frame i may be drawn; false once stopped
  bool wait_turn(int i) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return stopped_ || i < next_ + window_; });
    return !stopped_;
  }
  void put(int i, Picture picture) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ready_.emplace(i, std::move(picture));
    changed_.notify_all();
  }
  // the writer: frame i, the next one in order (waits for it); false once stopped
  bool take(int i, Picture& picture) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return stopped_ || ready_.count(i) > 0; });
    if (stopped_) return false;
    picture = std::move(ready_.at(i));
    ready_.erase(i);
    next_ = i + 1;
    changed_.notify_all();
    return true;
  }
  void stop() {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<int, Picture> ready_;
  int next_ = 0;
  const int window_;
  bool stopped_ = false;
};

}  // namespace ppfc::app
