#pragma once

// One writer per output folder: an exclusive flock on DIR/.ppfc.lock, held
// while the object lives (a crashed or killed process releases it). A second
// ppfc-sim run, sweep or merge into the same folder is refused with the
// holder's pid (the writer writes its pid into the file), or, when the
// folder is being read (FolderReadLock), with that.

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

// A reader's hold on a folder (merge reads its shard folders under one): a
// shared flock on DIR/.ppfc.lock while the object lives, so that no writer
// starts on it meanwhile. Never creates the file (a folder without one has
// no writer) and never throws: busy() says that a writer holds the folder,
// writer() its pid as it wrote it.
class FolderReadLock {
 public:
  explicit FolderReadLock(const std::string& dir);
  ~FolderReadLock();
  FolderReadLock(const FolderReadLock&) = delete;
  FolderReadLock& operator=(const FolderReadLock&) = delete;

  bool busy() const { return busy_; }
  const std::string& writer() const { return writer_; }
  const std::string& file() const { return file_; }

 private:
  int fd_ = -1;
  bool busy_ = false;
  std::string writer_, file_;
};

}  // namespace ppfc::app
