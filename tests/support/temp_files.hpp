#pragma once

// Files for the testbed's tests: a fresh folder of the test's own (ctest runs
// each test case as its own process, so the process id keeps them apart),
// a file's text, and the message of the error a call throws.
//
// Every folder fresh_dir and temp_file make is removed when the test process
// ends with every test passed; a failed test keeps them, and says where, for
// a look at what it wrote.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ppfc/error.hpp"

namespace ppfc::test {

// the folders a test process made, removed at its end unless a test failed
class TempFolders {
 public:
  static TempFolders& instance() {
    static TempFolders folders;
    return folders;
  }
  void add(const std::filesystem::path& dir) { dirs_.push_back(dir); }
  TempFolders(const TempFolders&) = delete;
  TempFolders& operator=(const TempFolders&) = delete;
  ~TempFolders() {
    const bool failed = ::testing::UnitTest::GetInstance()->Failed();
    for (const std::filesystem::path& dir : dirs_) {
      std::error_code ec;
      if (!failed) {
        std::filesystem::remove_all(dir, ec);
      } else if (std::filesystem::exists(dir, ec)) {
        std::fprintf(stderr, "a test failed: its files are kept in %s\n", dir.c_str());
      }
    }
  }

 private:
  // made after gtest's own instance, so gone before it
  TempFolders() { ::testing::UnitTest::GetInstance(); }
  std::vector<std::filesystem::path> dirs_;
};

// an empty folder <temp>/ppfc_<suite>_<name>_<pid>, removed at the process's end
inline std::filesystem::path fresh_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) /
      ("ppfc_" + suite + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  TempFolders::instance().add(dir);
  return dir;
}

// a file name in a folder of the process's own (<temp>/ppfc_<suite>_files_<pid>)
inline std::string temp_file(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("ppfc_" + suite + "_files_" + std::to_string(::getpid()));
  if (!std::filesystem::exists(dir)) {
    std::filesystem::create_directories(dir);
    TempFolders::instance().add(dir);
  }
  return (dir / name).string();
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// the message of the ppfc::Error that f throws ("" if none)
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// a CSV file's numeric columns by header name, read here without the
// testbed's readers (an independent reading of a run folder's files)
inline std::map<std::string, std::vector<double>> csv_columns(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; c < names.size() && std::getline(cells, cell, ','); ++c) {
      out[names[c]].push_back(cell == "nan" ? std::nan("") : std::atof(cell.c_str()));
    }
  }
  return out;
}

}  // namespace ppfc::test
