#include "common/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

#include "ppfc/error.hpp"

namespace ppfc::app {

FolderLock::FolderLock(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string file = (std::filesystem::path(dir) / kFile).string();
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error("cannot create " + file);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = "";
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    throw Error(dir + " is in use by another ppfc-sim (pid " +
                std::string(pid, n > 0 ? static_cast<size_t>(n) : 0) +
                "); wait for it or choose another --out");
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(fd_, me.data(), me.size(), 0);
  }
}

FolderLock::~FolderLock() { ::close(fd_); }

}  // namespace ppfc::app
