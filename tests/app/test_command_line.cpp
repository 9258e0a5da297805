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
  EXPECT_NE(loud.out.find("PASSED: 29 checks, 0 failed"), std::string::npos) << loud.out;
  EXPECT_EQ(loud.err.rfind("plus_raster: 29 checks, 0 failed, ", 0), 0u) << loud.err;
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
  // --draft without a video: drafts are a video's
  const Outcome stills = ppfc_sim(dir, "render '" + (dir / "run").string() + "' --draft");
  EXPECT_EQ(stills.exit_code, 2) << stills.err;
  EXPECT_NE(stills.err.find("--draft: drafts are a video's frames"), std::string::npos)
      << stills.err;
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

// bad input is exit 2 on every subcommand, before anything is written
TEST(CommandLine, EverySubcommandRefusesBadInputWithExitCodeTwo) {
  const fs::path dir = test::fresh_dir("command_line", "exit_two");
  const std::string out = " --out '" + (dir / "out").string() + "'";
  const std::string missing = "'" + (dir / "missing.yaml").string() + "'";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"run", "run " + kShort + out + " --set controller.kd=1"},
      {"validate", "validate " + kShort + " --overlay " + missing},
      {"render", "render '" + (dir / "no_run").string() + "'"},
      {"keys", "keys --bogus"},
      {"sweep", "sweep " + missing + out},
      {"merge", "merge '" + (dir / "no_shard").string() + "'" + out},
      {"check", "check " + missing},
      {"compare", "compare " + kShort + " --controllers paper,mpc" + out},
      {"budget",
       "budget " + kShort + " --preset " + missing + " --controllers paper --seeds 1" + out},
      {"tune", "tune " + missing + out},
      {"an unknown option", "compare " + kShort + " --controllers paper --bogus" + out},
  };
  // every file under dir but the outputs ppfc_sim keeps there
  const auto written = [&dir] {
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name != "stdout.txt" && name != "stderr.txt") files.push_back(e.path().string());
    }
    return files;
  };
  for (const auto& [what, args] : bad) {
    const Outcome o = ppfc_sim(dir, args);
    EXPECT_EQ(o.exit_code, 2) << what << ": " << o.err;
    EXPECT_FALSE(o.err.empty()) << what;
    // nothing at all: no --out folder, no run folder, no file it named
    EXPECT_EQ(written(), std::vector<std::string>{}) << what;
  }
}

// compare's controller files and budget's presets are overlays: a misspelled
// key, a repeated key, a YAML tag and a relative file that is not there are
// each refused with exit 2, the message naming file, line and key
TEST(CommandLine, MalformedComparePresetAndBudgetPresetAreRefusedWithFileLineAndKey) {
  const fs::path dir = test::fresh_dir("command_line", "bad_presets");
  const std::string f = (dir / "bad.yaml").string();
  struct Case {
    std::string what, text, expected;
  };
  const std::vector<Case> cases = {
      {"misspelled", "controler:\n  k_d: 1.0e+06\n",
       f + ":1:1: key 'controler': unknown key, did you mean 'controller'?"},
      {"repeated", "controller:\n  k_d: 1.0e+06\n  k_d: 2.0e+06\n",
       f + ":3:3: key 'controller.k_d': expected each key once, found it again (first at line 2)"},
      {"tagged", "controller:\n  k_d: !!float 1.0e+06\n", f + ":2:8: key 'controller.k_d': "},
      {"missing file", "skin:\n  source: mesh\n  mesh: missing.stl\n",
       f + ":3:3: key 'skin.mesh': expected an existing mesh file, found \"" +
           (dir / "missing.stl").string() + "\""},
  };
  for (const Case& c : cases) {
    std::ofstream(f) << c.text;
    const Outcome compare =
        ppfc_sim(dir, "compare " + kShort + " --controllers paper,'" + f +
                          "' --seeds 1 --quiet --out '" + (dir / "compare").string() + "'");
    EXPECT_EQ(compare.exit_code, 2) << c.what;
    EXPECT_NE(compare.err.find(c.expected), std::string::npos) << c.what << ": " << compare.err;
    const Outcome budget = ppfc_sim(dir, "budget " + kShort + " --preset '" + f +
                                             "' --controllers paper --seeds 1 --quiet --out '" +
                                             (dir / "budget").string() + "'");
    EXPECT_EQ(budget.exit_code, 2) << c.what;
    EXPECT_NE(budget.err.find(c.expected), std::string::npos) << c.what << ": " << budget.err;
    EXPECT_FALSE(fs::exists(dir / "compare" / "runs")) << c.what;
    EXPECT_FALSE(fs::exists(dir / "budget" / "runs")) << c.what;
  }
}

// the sweep, tune and baselines files: the same four mistakes, each refused
// with exit 2 and a message naming file, line and key
TEST(CommandLine, MalformedSweepTuneAndBaselinesFilesAreRefusedWithFileLineAndKey) {
  const fs::path dir = test::fresh_dir("command_line", "bad_study_files");
  const std::string f = (dir / "bad.yaml").string(), missing = (dir / "missing.stl").string();
  const std::string sweep = "base: " + kShort + "\ntrials: 2\n";
  const std::string tune = "scenarios: [" + kShort + "]\nalgorithm: sbplx\nobjective:\n" +
                           "  tracking_rms_mm: {weight: 1.0, scale: 0.05}\nparameters:\n" +
                           "  layer_height.gain: {min: 1, max: 8}\n";
  const std::string entry = "scenarios:\n  s:\n    file: " + kShort + "\n    metrics:\n";
  struct Case {
    std::string command, text, expected;
  };
  const std::vector<Case> cases = {
      {"sweep", sweep + "trails: 3\n", f + ":3:1: key 'trails': "},
      {"sweep", sweep + "trials: 3\n", f + ":3:1: key 'trials': expected each key once"},
      {"sweep", sweep + "seed: !!int 3\n", f + ":3:7: key 'seed': expected a value without a tag"},
      {"sweep", sweep + "set:\n  skin.source: mesh\n  skin.mesh: missing.stl\n",
       f + ":5:14: key 'set.skin.mesh': expected an existing file, found \"" + missing + "\""},
      {"tune", tune + "algorthm: sbplx\n", f + ":7:1: key 'algorthm': "},
      {"tune", tune + "algorithm: cobyla\n", f + ":7:1: key 'algorithm': expected each key once"},
      {"tune", tune + "seed: !!int 3\n", f + ":7:7: key 'seed': expected a value without a tag"},
      {"tune", tune + "set: {skin.source: mesh, skin.mesh: missing.stl}\n",
       f + ":7:37: key 'set.skin.mesh': expected an existing file, found \"" + missing + "\""},
      {"check", entry + "      tracking_rms: {value: 0.1, tolerance: 0.01}\n",
       f + ":5:7: key 'scenarios.s.metrics.tracking_rms': "},
      {"check",
       entry + "      tracking_rms_mm: {value: 0.1, tolerance: 0.01}\n" +
           "      tracking_rms_mm: {value: 0.1, tolerance: 0.01}\n",
       f + ":6:7: key 'scenarios.s.metrics.tracking_rms_mm': expected each key once"},
      {"check", entry + "      tracking_rms_mm: !!map {value: 0.1, tolerance: 0.01}\n",
       f + ":5:24: key 'scenarios.s.metrics.tracking_rms_mm': expected a value without a tag"},
      {"check", "scenarios:\n  s:\n    file: missing.yaml\n",
       f + ":3:11: key 'scenarios.s.file': expected an existing scenario file"},
  };
  for (const Case& c : cases) {
    std::ofstream(f) << c.text;
    const std::string out = c.command == "check" ? "" : " --out '" + (dir / "out").string() + "'";
    const Outcome o = ppfc_sim(dir, c.command + " '" + f + "' --quiet" + out);
    EXPECT_EQ(o.exit_code, 2) << c.text;
    EXPECT_NE(o.err.find(c.expected), std::string::npos) << c.text << "\n" << o.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "trials.csv")) << c.text;
    EXPECT_FALSE(fs::exists(dir / "out" / "history.csv")) << c.text;
  }
}

}  // namespace
}  // namespace ppfc::app
