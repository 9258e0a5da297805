// ppfc-kill-at-rows: a study killed with SIGKILL at a row of its table that is
// known in advance, not at whatever row a poll happened to see.
//
//   ppfc-kill-at-rows [--timeout S] [--then 'SHELL COMMAND'] TABLE ROWS -- PROGRAM ARGS...
//
// PROGRAM runs traced (ptrace): every thread of it stops at the end of each
// system call it makes, and at each stop the table's complete rows are
// counted (the lines after the header that end in a newline). At the first
// stop where TABLE holds ROWS of them the process is held there (every other
// thread with it), --then's command runs while it holds its folder (a second
// writer, say), and the process is killed with SIGKILL. A row is one write
// under the study's lock (batch/study_table.cpp), and the thread that made it
// is held with that lock, so the table has exactly ROWS rows when the kill
// lands, and the study cannot have finished.
//
// Exit 0: killed at ROWS rows (printed: "killed at N rows"); 1: the program
// ended before (its exit printed); 3: --then's command failed (the program
// is killed all the same); 4: no ROWS rows within --timeout seconds (default
// 600; the program is killed); 2: usage or a tracing error.

#include <signal.h>
#include <sys/ptrace.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

// the lines after the header that are complete (a half-written row is not)
long complete_rows(const std::string& table) {
  std::ifstream in(table, std::ios::binary);
  if (!in) return 0;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  long lines = 0;
  for (char c : text) lines += c == '\n';
  return lines > 0 ? lines - 1 : 0;
}

int usage() {
  std::fprintf(stderr,
               "usage: ppfc-kill-at-rows [--timeout S] [--then 'COMMAND'] TABLE ROWS -- "
               "PROGRAM ARGS...\n");
  return 2;
}

struct Options {
  double timeout_s = 600;
  std::string then, table;
  long rows = 0;
  std::vector<char*> program;
};

bool parse(int argc, char** argv, Options& o) {
  int i = 1;
  for (; i < argc && std::strcmp(argv[i], "--") != 0; ++i) {
    const std::string a = argv[i];
    if (a == "--timeout" && i + 1 < argc) {
      o.timeout_s = std::atof(argv[++i]);
    } else if (a == "--then" && i + 1 < argc) {
      o.then = argv[++i];
    } else if (o.table.empty()) {
      o.table = a;
    } else if (o.rows == 0) {
      o.rows = std::atol(a.c_str());
    } else {
      return false;
    }
  }
  for (++i; i < argc; ++i) o.program.push_back(argv[i]);
  o.program.push_back(nullptr);
  return !o.table.empty() && o.rows > 0 && o.program.size() > 1;
}

// the traced child: stops itself so that the parent sets its options first
pid_t start_traced(std::vector<char*>& program) {
  const pid_t pid = fork();
  if (pid == 0) {
    ptrace(PTRACE_TRACEME, 0, nullptr, nullptr);
    raise(SIGSTOP);
    execvp(program[0], program.data());
    std::perror(program[0]);
    _exit(127);
  }
  return pid;
}

// SIGKILL to the whole process and every stopped thread of it reaped
void kill_all(pid_t pid) {
  kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(-1, &status, __WALL) > 0) {
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) return usage();
  const pid_t pid = start_traced(o.program);
  if (pid < 0) return std::perror("fork"), 2;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFSTOPPED(status)) return std::perror("waitpid"), 2;
  // threads are traced as they are made; PTRACE_O_EXITKILL: no orphan if this process dies
  const long options = PTRACE_O_TRACESYSGOOD | PTRACE_O_TRACECLONE | PTRACE_O_TRACEFORK |
                       PTRACE_O_TRACEVFORK | PTRACE_O_EXITKILL;
  if (ptrace(PTRACE_SETOPTIONS, pid, nullptr, options) != 0) {
    std::perror("ptrace(PTRACE_SETOPTIONS)");
    kill_all(pid);
    return 2;
  }
  ptrace(PTRACE_SYSCALL, pid, nullptr, nullptr);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout_s);
  for (;;) {
    const pid_t who = waitpid(-1, &status, __WALL);
    if (who < 0) return std::perror("waitpid"), 2;
    if (who == pid && (WIFEXITED(status) || WIFSIGNALED(status))) {
      std::printf("ended by itself before %ld rows (%s %d) with %ld rows\n", o.rows,
                  WIFEXITED(status) ? "exit" : "signal",
                  WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status),
                  complete_rows(o.table));
      return 1;
    }
    if (!WIFSTOPPED(status)) continue;  // a thread that ended
    const int sig = WSTOPSIG(status);
    const bool syscall_stop = sig == (SIGTRAP | 0x80);
    if (syscall_stop && complete_rows(o.table) >= o.rows) {
      // held here: this thread in its stop, the others stopped with it
      kill(pid, SIGSTOP);
      const long rows = complete_rows(o.table);
      const int then = o.then.empty() ? 0 : std::system(o.then.c_str());
      kill_all(pid);
      std::printf("killed at %ld rows\n", rows);
      if (then != 0) {
        std::printf("--then '%s' failed (%d)\n", o.then.c_str(), then);
        return 3;
      }
      return rows == o.rows ? 0 : 1;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill_all(pid);
      std::printf("no %ld rows in %s within %g s (%ld rows)\n", o.rows, o.table.c_str(),
                  o.timeout_s, complete_rows(o.table));
      return 4;
    }
    // pass on a signal meant for the program; swallow the tracing's own stops
    // (system calls, exec's SIGTRAP, clone events, a new thread's first SIGSTOP)
    const bool own = syscall_stop || sig == SIGTRAP || sig == SIGSTOP || (status >> 16) != 0;
    const int deliver = own ? 0 : sig;
    ptrace(PTRACE_SYSCALL, who, nullptr, reinterpret_cast<void*>(static_cast<long>(deliver)));
  }
}
