#include "common/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// the pid the writer wrote into the lock file
std::string written_pid(int fd) {
  char pid[32] = "";
  const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
  return std::string(pid, n > 0 ? static_cast<size_t>(n) : 0);
}

}  // namespace

FolderLock::FolderLock(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string file = (std::filesystem::path(dir) / kFile).string();
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error("cannot create " + file);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    // readers hold it shared (a merge): the pid in the file is not theirs
    const bool read = ::flock(fd_, LOCK_SH | LOCK_NB) == 0;
    const std::string pid = written_pid(fd_);
    ::close(fd_);
    if (read) {
      throw Error(dir +
                  " is being read by another ppfc-sim (a merge); wait for it or choose "
                  "another --out");
    }
    throw Error(dir + " is in use by another ppfc-sim (pid " + pid +
                "); wait for it or choose another --out");
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(fd_, me.data(), me.size(), 0);
  }
}

FolderLock::~FolderLock() { ::close(fd_); }

FolderReadLock::FolderReadLock(const std::string& dir)
    : file_((std::filesystem::path(dir) / FolderLock::kFile).string()) {
  fd_ = ::open(file_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) return;  // no lock file: no writer
  if (::flock(fd_, LOCK_SH | LOCK_NB) != 0) {
    busy_ = true;
    writer_ = written_pid(fd_);
    ::close(fd_);
    fd_ = -1;
  }
}

FolderReadLock::~FolderReadLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace ppfc::app
