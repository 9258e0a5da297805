// Kill and resume, for real: ppfc-sim sweep, compare and tune are started as
// processes, killed with SIGKILL once their table holds k rows, resumed with
// --resume, and the resumed table is the uninterrupted one row for row (the
// columns that depend on the machine's clock aside). And the one rule for an
// edited input: a resume whose scenario changed since is refused, --restart
// runs it again.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/csv.hpp"
#include "metrics/metric_facts.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";

// ppfc-sim with args, its output to dir/log.txt; waits and gives the exit code
int ppfc_sim(const fs::path& dir, const std::vector<std::string>& args) {
  std::string command = std::string("'") + PPFC_SIM + "'";
  for (const std::string& a : args) command += " '" + a + "'";
  command += " >> '" + (dir / "log.txt").string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// the complete data rows a table holds now (0 when it is not there yet)
std::size_t rows_in(const fs::path& table) {
  if (!fs::exists(table) || fs::file_size(table) == 0) return 0;
  return read_csv(table).rows.size();
}

// ppfc-sim with args killed with SIGKILL when `table` holds exactly k complete
// rows (tests/support/kill_at_rows.cpp stops it at every system call until
// then, so the kill cannot come after the study's end); what it printed
std::string kill_at_rows(const fs::path& dir, const std::vector<std::string>& args,
                         const fs::path& table, std::size_t k) {
  std::string command = std::string("'") + PPFC_KILL_AT_ROWS + "' --timeout 600 '" +
                        table.string() + "' " + std::to_string(k) + " -- '" + PPFC_SIM + "'";
  for (const std::string& a : args) command += " '" + a + "'";
  const fs::path log = dir / "killed.txt";
  command += " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  const std::string said = test::read_text(log);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << said;
  return said;
}

// a table's rows without the columns that depend on the machine
std::vector<std::vector<std::string>> machine_free_rows(const fs::path& table) {
  const CsvTable t = read_csv(table);
  std::vector<std::vector<std::string>> out;
  for (const std::vector<std::string>& row : t.rows) {
    std::vector<std::string> kept;
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (!depends_on_machine(t.header[c])) kept.push_back(t.header[c] + "=" + row[c]);
    }
    out.push_back(kept);
  }
  return out;
}

// the study killed after k rows and resumed, against the study run whole
void expect_kill_and_resume_match(const std::string& name, std::vector<std::string> args,
                                  const std::string& table, std::size_t k, std::size_t total) {
  const fs::path dir = test::fresh_dir("resume", name);
  const fs::path whole = dir / "whole", killed = dir / "killed";
  std::vector<std::string> with_out = args;
  with_out.insert(with_out.end(), {"--out", whole.string()});
  ASSERT_EQ(ppfc_sim(dir, with_out), 0) << test::read_text(dir / "log.txt");

  with_out = args;
  with_out.insert(with_out.end(), {"--out", killed.string()});
  ASSERT_LT(k, total);
  const std::string said = kill_at_rows(dir, with_out, killed / table, k);
  ASSERT_EQ(said, "killed at " + std::to_string(k) + " rows\n");
  ASSERT_EQ(rows_in(killed / table), k) << "the kill came before the end";
  with_out.push_back("--resume");
  ASSERT_EQ(ppfc_sim(dir, with_out), 0) << test::read_text(dir / "log.txt");

  const auto a = machine_free_rows(whole / table), b = machine_free_rows(killed / table);
  ASSERT_EQ(a.size(), total);
  ASSERT_EQ(b.size(), total);
  for (std::size_t i = 0; i < total; ++i) EXPECT_EQ(a[i], b[i]) << "row " << i + 1;
}

TEST(KillAndResume, SweepGivesTheUninterruptedTrials) {
  const fs::path dir = test::fresh_dir("resume", "sweep_file");
  const fs::path file = dir / "probe.yaml";
  std::ofstream(file) << "name: probe\nbase: " << kShort << "\nseed: 5\ntrials: 5\n"
                      << "set:\n  path.area_mm2: 20\nparameters:\n"
                      << "  rangefinder.noise_std_mm: {distribution: uniform, min: 0, max: 0.01}\n"
                      << "  seed: {distribution: integer, min: 1, max: 9}\n";
  expect_kill_and_resume_match("sweep", {"sweep", file.string(), "--jobs", "1", "--quiet"},
                               "trials.csv", 2, 5);
}

TEST(KillAndResume, CompareGivesTheUninterruptedRuns) {
  expect_kill_and_resume_match("compare",
                               {"compare", kShort, "--controllers", "paper,clik", "--seeds", "2",
                                "--set", "path.area_mm2=20", "--jobs", "1", "--quiet"},
                               "compare.csv", 1, 4);
}

TEST(KillAndResume, TuneGivesTheUninterruptedHistory) {
  const fs::path dir = test::fresh_dir("resume", "tune_file");
  const fs::path file = dir / "probe.yaml";
  std::ofstream(file) << "scenarios: [" << kShort << "]\nseeds: [1]\n"
                      << "set: {path.area_mm2: 20}\nalgorithm: sbplx\nmax_evaluations: 4\n"
                      << "parameters:\n  layer_height.gain: {min: 1, max: 8}\n"
                      << "objective:\n  tracking_rms_mm: {weight: 1.0, scale: 0.05}\n";
  expect_kill_and_resume_match("tune", {"tune", file.string(), "--jobs", "1", "--quiet"},
                               "history.csv", 2, 4);
}

// the one rule for an edited input: refused with exit 2 naming the row; --restart runs it again
TEST(KillAndResume, AnEditedInputRefusesTheResumeAndRestartRunsItAgain) {
  const fs::path dir = test::fresh_dir("resume", "edited");
  const fs::path overlay = dir / "gains.yaml", out = dir / "out";
  std::ofstream(overlay) << "path:\n  area_mm2: 20\n";
  const std::vector<std::string> args = {"compare", kShort,  "--controllers", "paper",
                                         "--seeds", "1",     "--overlay",     overlay.string(),
                                         "--quiet", "--out", out.string()};
  ASSERT_EQ(ppfc_sim(dir, args), 0) << test::read_text(dir / "log.txt");
  const std::string before = test::read_text(out / "compare.csv");
  const CsvTable first = read_csv(out / "compare.csv");
  const std::size_t hash =
      std::find(first.header.begin(), first.header.end(), "scenario_hash") - first.header.begin();
  ASSERT_LT(hash, first.header.size());
  std::ofstream(overlay) << "path:\n  area_mm2: 25\n";
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  fs::remove(dir / "log.txt");
  EXPECT_EQ(ppfc_sim(dir, resume), 2);
  const std::string log = test::read_text(dir / "log.txt");
  EXPECT_NE(log.find((out / "compare.csv").string() + ":2: short, paper, 1, runs/short/paper/seed_1"
                                                      ": its scenario_hash was "),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("--restart"), std::string::npos) << log;
  EXPECT_EQ(test::read_text(out / "compare.csv"), before);  // nothing lost
  std::vector<std::string> restart = args;
  restart.push_back("--restart");
  ASSERT_EQ(ppfc_sim(dir, restart), 0) << test::read_text(dir / "log.txt");
  const CsvTable again = read_csv(out / "compare.csv");
  ASSERT_EQ(again.rows.size(), 1u);  // started over: one row, of the edited overlay
  EXPECT_NE(again.rows[0][hash], first.rows[0][hash]);
  EXPECT_EQ(again.rows[0][0], "short");
}

}  // namespace
}  // namespace ppfc::app
