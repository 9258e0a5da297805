#include "common/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// the pid the writer wrote into the lock file ("" when none is written)
std::string written_pid(int fd) {
  char pid[32] = "";
  const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
  std::string text(pid, n > 0 ? static_cast<size_t>(n) : 0);
  const std::size_t digits = text.find_first_not_of("0123456789");
  return text.substr(0, digits);
}

// the pid of the process holding a flock on fd's file, from the kernel's
// table (Linux's /proc/locks: "1: FLOCK  ADVISORY  WRITE 1234 fe:00:11142591
// 0 EOF", device in hex, inode in decimal); "" where there is none to read
std::string holder_pid(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return "";
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    if (line.find("->") != std::string::npos) continue;  // a waiter, not a holder
    char kind[16] = "", mode[16] = "";
    long pid = 0;
    unsigned dev_major = 0, dev_minor = 0;
    unsigned long inode = 0;
    if (std::sscanf(line.c_str(), "%*d: %15s %*s %15s %ld %x:%x:%lu", kind, mode, &pid, &dev_major,
                    &dev_minor, &inode) != 6) {
      continue;
    }
    if (std::string(kind) != "FLOCK" || pid <= 0) continue;
    if (dev_major == major(st.st_dev) && dev_minor == minor(st.st_dev) && inode == st.st_ino) {
      return std::to_string(pid);
    }
  }
  return "";
}

// who holds the folder: the kernel's word, else the pid the holder wrote
// (a holder that has not written its pid yet leaves its predecessor's)
std::string holder(int fd) {
  std::string pid = holder_pid(fd);
  if (pid.empty()) pid = written_pid(fd);
  return pid.empty() ? "unknown" : pid;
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
    const std::string pid = read ? "" : holder(fd_);
    ::close(fd_);
    if (read) {
      throw Error(dir +
                  " is being read by another ppfc-sim (a merge); wait for it or choose "
                  "another --out");
    }
    throw Error(dir + " is in use by another ppfc-sim (pid " + pid +
                "); wait for it or choose another --out");
  }
  // a lock file left by a process that died holds no lock (the kernel
  // released it): its pid is replaced by ours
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
    writer_ = holder(fd_);
    ::close(fd_);
    fd_ = -1;
  }
}

FolderReadLock::~FolderReadLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace ppfc::app
