// One rule for relative file names (common/paths.hpp): a name written in a
// file resolves against that file's folder, whatever the working directory;
// a name on the command line against the working directory. One test per
// kind of file that names files: sweep (set: and choice), tune (set:), an
// overlay (compare's controller, budget's preset), baselines (file and
// overlays), and the command line (--set, --controllers).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "check/baselines.hpp"
#include "compare/compare.hpp"
#include "scenario/scenario_loader.hpp"
#include "scenario/sweep_spec.hpp"
#include "study/jobs.hpp"
#include "temp_files.hpp"
#include "tune/tune_spec.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";

// a folder with files/ holding two (empty) meshes, and the working directory
// moved to another folder, so that a name resolved against it would miss them
struct Folders {
  fs::path root, files, elsewhere;
  explicit Folders(const std::string& name)
      : root(test::fresh_dir("paths", name)), files(root / "files"), elsewhere(root / "elsewhere") {
    fs::create_directories(files);
    fs::create_directories(elsewhere);
    std::ofstream(files / "a.stl") << "solid a\nendsolid a\n";
    std::ofstream(files / "b.stl") << "solid b\nendsolid b\n";
    fs::current_path(elsewhere);
  }
  ~Folders() { fs::current_path(root); }
  std::string at(const std::string& name) const {
    return (files / name).lexically_normal().string();
  }
};

TEST(RelativePaths, ASweepsSetAndChoiceResolveAgainstTheSweepFile) {
  const Folders f("sweep");
  const fs::path file = f.files / "probe.yaml";
  std::ofstream(file)
      << "base: " << kShort << "\ntrials: 4\nseed: 3\n"
      << "set:\n  skin.source: mesh\n  skin.mesh: a.stl\n"
      << "parameters:\n  skin.mesh: {distribution: choice, values: [a.stl, b.stl]}\n";
  const SweepSpec spec = load_sweep(file.string());
  bool saw_b = false;
  for (int t = 0; t < 4; ++t) {
    const std::string mesh = trial_scenario(spec, draw_trial(spec, t)).skin.mesh;
    EXPECT_TRUE(mesh == f.at("a.stl") || mesh == f.at("b.stl")) << mesh;
    saw_b = saw_b || mesh == f.at("b.stl");
  }
  EXPECT_TRUE(saw_b);  // the choice was drawn, not only set:
}

TEST(RelativePaths, ATuneFilesSetResolvesAgainstTheTuneFile) {
  const Folders f("tune");
  const fs::path file = f.files / "probe.yaml";
  std::ofstream(file) << "scenarios: [" << kShort << "]\nseeds: [1]\n"
                      << "set: {skin.source: mesh, skin.mesh: b.stl}\nalgorithm: sbplx\n"
                      << "parameters:\n  layer_height.gain: {min: 1, max: 8}\n"
                      << "objective:\n  tracking_rms_mm: {weight: 1.0, scale: 0.05}\n";
  const TuneSpec spec = load_tune(file.string());
  EXPECT_EQ(tune_scenario(spec, kShort, 1, {2.0}).skin.mesh, f.at("b.stl"));
}

TEST(RelativePaths, AnOverlaysFilesResolveAgainstTheOverlay) {
  const Folders f("overlay");
  const fs::path overlay = f.files / "mesh.yaml";
  std::ofstream(overlay) << "skin:\n  source: mesh\n  mesh: a.stl\n";
  // as compare's controller overlay, and as a section of budget's preset
  JobSpec job;
  job.scenario_file = kShort;
  job.layers.push_back({overlay.string(), {}, {}, overlay.string()});
  EXPECT_EQ(compose_job(job).skin.mesh, f.at("a.stl"));
  job.layers = {{overlay.string(), {"skin"}, {}, overlay.string()}};
  EXPECT_EQ(compose_job(job).skin.mesh, f.at("a.stl"));
}

TEST(RelativePaths, ABaselinesFilesScenarioAndOverlaysResolveAgainstIt) {
  const Folders f("baselines");
  fs::copy_file(kShort, f.files / "short.yaml");
  std::ofstream(f.files / "mesh.yaml") << "skin:\n  source: mesh\n  mesh: a.stl\n";
  const fs::path file = f.files / "baselines.yaml";
  std::ofstream(file) << "scenarios:\n  short:\n    file: short.yaml\n    overlays: [mesh.yaml]\n"
                      << "    metrics:\n      tracking_rms_mm: {value: 0.1, tolerance: 0.01}\n";
  const std::vector<BaselineEntry> entries = read_baselines(file.string());
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].file, f.at("short.yaml"));
  ASSERT_EQ(entries[0].overlays.size(), 1u);
  EXPECT_EQ(entries[0].overlays[0], f.at("mesh.yaml"));
}

TEST(RelativePaths, TheCommandLineResolvesAgainstTheWorkingDirectory) {
  const Folders f("command_line");
  fs::current_path(f.files);
  const Scenario s = compose_scenario(kShort, {}, {"skin.source=mesh", "skin.mesh=b.stl"});
  EXPECT_EQ(s.skin.mesh, f.at("b.stl"));
  std::ofstream(f.files / "gains.yaml") << "controller:\n  k_d: 1.0e+06\n";
  const std::vector<CompareController> c = resolve_controllers({"gains.yaml"}, PPFC_SOURCE_DIR);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].overlay, f.at("gains.yaml"));
}

}  // namespace
}  // namespace ppfc::app
