// ppfc-sim itself (the binary, PPFC_SIM): commands that build a scenario
// build it the same way, so one mistake gives one message and exit code 2
// everywhere; the gate refuses bad input before running; --quiet silences
// the progress on stderr.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "ppfc_sim.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kSource = PPFC_SOURCE_DIR;
const std::string kShort = kSource + "/scenarios/short.yaml";
const std::string kBaselines = kSource + "/scenarios/regression/baselines.yaml";

using test::Outcome;
using test::ppfc_sim;

TEST(CommandLine, RunAndValidateNameTheSameKeyForTheSameBadSet) {
  const fs::path dir = test::fresh_dir("command_line", "same_key");
  // the raster's line spacing below its point spacing (0.5 mm): the key set is the one named
  const std::string expected =
      "ppfc-sim: --set: key 'path.line_spacing_mm': expected greater than path.point_spacing_mm "
      "(0.5) for a raster, found 0.4\n";
  const Outcome validate = ppfc_sim(dir, "validate " + kShort + " --set path.line_spacing_mm=0.4");
  EXPECT_EQ(validate.exit_code, 2);
  EXPECT_EQ(validate.err, expected);
  const Outcome run = ppfc_sim(dir, "run " + kShort + " --set path.line_spacing_mm=0.4 --out '" +
                                        (dir / "run").string() + "' --quiet");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, expected);
  EXPECT_FALSE(fs::exists(dir / "run" / "metrics.json"));

  // the same through an overlay: its line is named by both
  const fs::path overlay = dir / "narrow.yaml";
  std::ofstream(overlay) << "# lines too close\npath:\n  line_spacing_mm: 0.4\n";
  const std::string at_line = "ppfc-sim: " + overlay.string() +
                              ":3:3: key 'path.line_spacing_mm': expected greater than "
                              "path.point_spacing_mm (0.5) for a raster, found 0.4\n";
  const std::string with_overlay = kShort + " --overlay '" + overlay.string() + "'";
  EXPECT_EQ(ppfc_sim(dir, "validate " + with_overlay).err, at_line);
  EXPECT_EQ(ppfc_sim(dir, "run " + with_overlay + " --out '" + (dir / "run").string() + "'").err,
            at_line);
  // and an overlay that fits passes validate
  std::ofstream(overlay) << "path:\n  line_spacing_mm: 1.5\n";
  const Outcome valid = ppfc_sim(dir, "validate " + with_overlay);
  EXPECT_EQ(valid.exit_code, 0) << valid.err;
  EXPECT_NE(valid.out.find(": valid; path of "), std::string::npos) << valid.out;
}

TEST(CommandLine, CheckRefusesAnUnknownSetKeyBeforeRunningAnything) {
  const fs::path dir = test::fresh_dir("command_line", "check_set");
  const Outcome o = ppfc_sim(dir, "check " + kBaselines + " --set nonexistent.key=1");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.rfind("ppfc-sim: --set: key 'nonexistent.key': unknown key, expected one of "
                        "name, seed, robot, ",
                        0),
            0u)
      << o.err;
  EXPECT_EQ(o.out, "");  // no table: nothing ran
  const Outcome near = ppfc_sim(dir, "check " + kBaselines + " --set controller.kd=1");
  EXPECT_EQ(near.exit_code, 2);
  EXPECT_NE(near.err.find("did you mean 'controller.k_d'?"), std::string::npos) << near.err;
}

TEST(CommandLine, CheckOnlyRunsTheNamedScenarioAndQuietSilencesItsProgress) {
  const fs::path dir = test::fresh_dir("command_line", "check_only");
  const Outcome loud = ppfc_sim(dir, "check " + kBaselines + " --only plus_raster");
  EXPECT_EQ(loud.exit_code, 0) << loud.out << loud.err;
  EXPECT_NE(loud.out.find("PASSED: 21 checks, 0 failed"), std::string::npos) << loud.out;
  EXPECT_EQ(loud.err.rfind("plus_raster: 21 checks, 0 failed, ", 0), 0u) << loud.err;
  const Outcome quiet = ppfc_sim(dir, "check " + kBaselines + " --only plus_raster --quiet");
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err, "");
}

TEST(CommandLine, CompareQuietWritesNoProgress) {
  const fs::path dir = test::fresh_dir("command_line", "compare");
  const std::string args = "compare " + kShort + " --controllers paper --seeds 1 --jobs 1 --out '";
  const Outcome loud = ppfc_sim(dir, args + (dir / "loud").string() + "'");
  EXPECT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_NE(loud.err.find("short"), std::string::npos) << loud.err;  // one line per run
  const Outcome quiet = ppfc_sim(dir, args + (dir / "quiet").string() + "' --quiet");
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_NE(quiet.out.find("compare: 1 runs"), std::string::npos) << quiet.out;
}

TEST(CommandLine, VideoRefusesBadOptionsAndAMissingEncoderWithExit2) {
  const fs::path dir = test::fresh_dir("command_line", "video");
  const std::string render =
      "render '" + (dir / "run").string() + "' --video '" + (dir / "print.mp4").string() + "' ";
  // each bad option named, before the run folder is even read
  for (const auto& [option, value] :
       std::vector<std::pair<std::string, std::string>>{{"--size", "641x480"},
                                                        {"--size", "big"},
                                                        {"--fps", "0"},
                                                        {"--speed", "-2"},
                                                        {"--speed", "fast"},
                                                        {"--camera", "top"}}) {
    const Outcome o = ppfc_sim(dir, render + option + " " + value);
    EXPECT_EQ(o.exit_code, 2) << option << " " << value << ": " << o.err;
    EXPECT_NE(o.err.find(option), std::string::npos) << o.err;
  }
  // no ffmpeg on PATH: said, exit 2, nothing written
  const Outcome none = ppfc_sim(dir, render, "PATH=/nonexistent");
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("ffmpeg is not on PATH"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir / "print.mp4"));
  // and run --video says so before the run
  const Outcome run = ppfc_sim(dir,
                               "run " + kShort + " --out '" + (dir / "run").string() +
                                   "' --quiet --video '" + (dir / "print.mp4").string() + "'",
                               "PATH=/nonexistent");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "metrics.json"));
}

}  // namespace
}  // namespace ppfc::app
