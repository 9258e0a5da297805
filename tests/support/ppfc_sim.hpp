#pragma once

// ppfc-sim itself, run as a user runs it: the binary PPFC_SIM (a compile
// definition of the test's target) with shell words, its exit code and what
// it printed, kept in a folder of the test's own.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "temp_files.hpp"

namespace ppfc::test {

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

// ppfc-sim with args (shell words) after env (VAR=value words), its stdout
// and stderr kept in dir
inline Outcome ppfc_sim(const std::filesystem::path& dir, const std::string& args,
                        const std::string& env = "") {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command =
      env + " '" + PPFC_SIM + "' " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  Outcome o;
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  o.out = read_text(out);
  o.err = read_text(err);
  return o;
}

}  // namespace ppfc::test
