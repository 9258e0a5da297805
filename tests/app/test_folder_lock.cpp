// The run folder's lock (common/folder_lock.hpp) against other processes:
// a holder is named by its own pid even before it wrote it into the lock
// file, and a lock file left behind by a process that died (killed, its pid
// still in the file) holds nothing: the next writer takes the folder.
// The holders here are child processes, so that their pid is not ours.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/folder_lock.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

// a child that takes the folder's lock as `take` says, tells the parent
// through a pipe, and waits to be killed; its pid
template <typename Take>
pid_t holding_child(Take take) {
  int ready[2];
  if (::pipe(ready) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(ready[0]);
    take();
    const char ok = 1;
    [[maybe_unused]] const ssize_t n = ::write(ready[1], &ok, 1);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  char ok = 0;
  [[maybe_unused]] const ssize_t n = ::read(ready[0], &ok, 1);
  ::close(ready[0]);
  return ok == 1 ? pid : -1;
}

void kill_child(pid_t pid) {
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
}

// a writer between its flock and writing its pid: the file still names the
// folder's previous writer (a pid that no longer runs)
TEST(FolderLock, AHolderIsNamedByItsPidBeforeItWroteIt) {
  const fs::path dir = test::fresh_dir("folder_lock", "unwritten");
  const fs::path file = dir / FolderLock::kFile;
  std::ofstream(file) << "999999999";
  const pid_t child = holding_child([&] {
    const int fd = ::open(file.c_str(), O_RDWR);
    if (fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) != 0) ::_exit(1);
  });
  ASSERT_GT(child, 0);
  const std::string message = test::error_of([&] { FolderLock second(dir.string()); });
  EXPECT_EQ(message, dir.string() + " is in use by another ppfc-sim (pid " + std::to_string(child) +
                         "); wait for it or choose another --out");
  {
    const FolderReadLock reading(dir.string());
    EXPECT_TRUE(reading.busy());
    EXPECT_EQ(reading.writer(), std::to_string(child));
  }
  kill_child(child);
  fs::remove_all(dir);
}

// a writer that holds the folder the ordinary way is named by its pid too
TEST(FolderLock, AWriterIsNamedByItsPid) {
  const fs::path dir = test::fresh_dir("folder_lock", "writer");
  const pid_t child = holding_child([&] { new FolderLock(dir.string()); });
  ASSERT_GT(child, 0);
  EXPECT_EQ(test::read_text(dir / FolderLock::kFile), std::to_string(child));
  EXPECT_NE(test::error_of([&] {
              FolderLock second(dir.string());
            }).find("(pid " + std::to_string(child) + ")"),
            std::string::npos);
  kill_child(child);
  fs::remove_all(dir);
}

// a writer killed while it held the folder leaves its lock file and its pid;
// the kernel released the lock with the process, so the folder is free:
// a reader finds no writer and the next writer takes it and writes its pid
TEST(FolderLock, AStaleLockFileOfAKilledWriterHoldsNothing) {
  const fs::path dir = test::fresh_dir("folder_lock", "stale");
  const pid_t child = holding_child([&] { new FolderLock(dir.string()); });
  ASSERT_GT(child, 0);
  kill_child(child);
  const fs::path file = dir / FolderLock::kFile;
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(test::read_text(file), std::to_string(child));
  EXPECT_FALSE(FolderReadLock(dir.string()).busy());
  EXPECT_EQ(test::error_of([&] {
              const FolderLock next(dir.string());
              EXPECT_EQ(test::read_text(file), std::to_string(::getpid()));
            }),
            "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ppfc::app
