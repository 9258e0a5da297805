#pragma once

// What the scenario loader's tests share (test_scenario.cpp,
// test_scenario_rules.cpp): a temporary tree that mirrors the repository
// (scenarios/, assets/panda/, scenes/) and the fixture that loads from it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "scenario/scenario_loader.hpp"
#include "test_support.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;

inline void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// a tree with the robot files where the defaults look for them
inline fs::path make_tree(const std::string& name) {
  const fs::path root =
      fs::temp_directory_path() / ("ppfc_scn_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(root);
  write_file(root / "assets/panda/panda_printhead.urdf", "<robot name='x'/>\n");
  write_file(root / "scenes/panda_printhead.xml", "<mujoco/>\n");
  fs::create_directories(root / "scenarios");
  return root;
}

class ScenarioTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { root_ = new fs::path(make_tree("a")); }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }

  static fs::path root() { return *root_; }
  // the name a string load uses in messages
  static std::string src() { return (root() / "scenarios" / "case.yaml").string(); }

  static Scenario load(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
    return load_scenario_string(yaml, src(), overrides);
  }

  // the message of the ScenarioError loading yaml throws
  static std::string error_of(const std::string& yaml,
                              const std::vector<std::string>& overrides = {}) {
    try {
      load(yaml, overrides);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "(no error)";
  }

  // the defaults as a load from scenarios/ resolves them
  static Scenario resolved_defaults(const std::string& name) {
    Scenario s;
    s.name = name;
    s.robot.urdf = (root() / "assets/panda/panda_printhead.urdf").string();
    s.robot.mjcf = (root() / "scenes/panda_printhead.xml").string();
    return s;
  }

  inline static fs::path* root_ = nullptr;
};

}  // namespace ppfc::app
