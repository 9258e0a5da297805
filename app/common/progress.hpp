#pragma once

#include <chrono>
#include <string>

namespace ppfc::app {

// Progress on stderr: a bar with percentage and ETA on a terminal, a line
// now and then otherwise (logs, CI), nothing when quiet.
class Progress {
 public:
  Progress(std::string label, double total, bool quiet);
  ~Progress();
  void update(double done);
  void finish();

 private:
  void draw(double done, bool final);

  std::string label_;
  double total_;
  bool quiet_, terminal_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  int last_decile_ = -1;
};

}  // namespace ppfc::app
