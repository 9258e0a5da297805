#pragma once

// One writer per output folder: an exclusive flock on DIR/.ppfc.lock, held
// while the object lives (a crashed or killed process releases it). A second
// ppfc-sim run, sweep or merge into the same folder is refused with the
// holder's pid.

#include <string>

namespace ppfc::app {

class FolderLock {
 public:
  // creates dir if needed; throws ppfc::Error when another process holds it
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  static constexpr const char* kFile = ".ppfc.lock";

 private:
  int fd_ = -1;
};

}  // namespace ppfc::app
