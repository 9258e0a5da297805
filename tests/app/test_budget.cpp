// ppfc-sim budget on the short CI scenario with a two-section preset: one
// run per (controller, source, seed) with the scenario each source asks
// for, budget.md's numbers recomputed from budget.csv, --resume runs nothing
// again, and bad presets are refused naming file, line and key before any
// run. Also the overlay's section filter.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "budget/budget.hpp"
#include "ppfc/error.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";
const std::string kPlus = std::string(PPFC_SOURCE_DIR) + "/scenarios/tuned/plus.yaml";
const char* kPreset = "rangefinder:\n  noise_std_mm: 0.02\nsim:\n  command_latency_ms: 2.0\n";

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("budget", name); }

std::string read(const fs::path& file) { return test::read_text(file); }

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

// budget.csv as maps from column to cell (no cell of these runs is quoted)
std::vector<std::map<std::string, std::string>> read_table(const fs::path& file,
                                                           std::vector<std::string>& header) {
  std::vector<std::map<std::string, std::string>> rows;
  std::istringstream in(read(file));
  bool first = true;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (first) {
      header = cells;
      first = false;
      continue;
    }
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// one section of the resolved scenario, every key of it, as to_yaml writes it
std::string section_text(const Scenario& s, const std::string& section) {
  std::istringstream in(to_yaml(s));
  std::string out;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != ' ') inside = line == section + ":";
    if (inside) out += line + "\n";
  }
  return out;
}

// the formatting of budget.md's numbers, written again
std::string g4(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string signed_g4(double v) { return (v >= 0 ? "+" : "") + g4(v); }

BudgetOptions options(const fs::path& dir, const fs::path& preset) {
  BudgetOptions o;
  o.scenarios = {kShort};
  o.controllers = {"paper", "plus"};
  o.preset = preset.string();
  o.seeds = 2;
  o.out_dir = (dir / "out").string();
  o.data_dir = PPFC_SOURCE_DIR;
  // metrics of the robot's view and one of the skin's, all attributed
  o.metrics = {{MetricId::tracking_rms_mm},
               {MetricId::layer_height_rms_error_mm},
               {MetricId::bead_placement_rms_mm}};
  return o;
}

const std::vector<std::string> kSources = {"none", "calibration", "rangefinder", "sim", "all"};

// the scenario a source should give, built by hand
Scenario expected_scenario(const std::string& controller, const std::string& source, int seed) {
  Scenario e = load_scenario(kShort);
  if (controller == "plus") apply_overlay(e, kPlus);
  if (source != "calibration" && source != "all") {
    e.calibration.translation_mm = {0, 0, 0};
    e.calibration.rotation_deg = {0, 0, 0};
  }
  if (source == "rangefinder" || source == "all") e.rangefinder.noise_std_mm = 0.02;
  if (source == "sim" || source == "all") e.sim.command_latency_ms = 2.0;
  e.seed = static_cast<std::uint64_t>(seed);
  return e;
}

TEST(Budget, EverySourceRunsWithItsScenarioAndTheTablesComeFromTheCsv) {
  const fs::path dir = fresh_dir("table");
  const fs::path preset = write(dir / "preset.yaml", kPreset);
  const BudgetOptions o = options(dir, preset);
  const StudyOutcome first = run_budget(o);
  EXPECT_EQ(first.runs, 20);  // 1 scenario x 2 controllers x 5 sources x 2 seeds
  EXPECT_EQ(first.skipped, 0);
  EXPECT_EQ(first.failures, 0);

  const fs::path out(o.out_dir);
  std::vector<std::string> header;
  const auto rows = read_table(out / kBudgetCsv, header);
  EXPECT_EQ(header, budget_columns());
  EXPECT_EQ(std::vector<std::string>(header.begin(), header.begin() + 5),
            (std::vector<std::string>{"scenario", "controller", "seed", "source", "run_dir"}));
  ASSERT_EQ(rows.size(), 20u);

  // the rows in order, each with its folder, its seed and its source's scenario
  const Scenario base = load_scenario(kShort);
  ASSERT_NE(base.calibration.translation_mm, Vec3({0, 0, 0}));
  std::size_t i = 0;
  for (const std::string c : {"paper", "plus"}) {
    for (const std::string& source : kSources) {
      for (int seed = 1; seed <= 2; ++seed, ++i) {
        const auto& row = rows[i];
        SCOPED_TRACE(c + "/" + source + "/seed_" + std::to_string(seed));
        EXPECT_EQ(row.at("scenario"), "short");
        EXPECT_EQ(row.at("controller"), c);
        EXPECT_EQ(row.at("source"), source);
        EXPECT_EQ(row.at("seed"), std::to_string(seed));
        EXPECT_EQ(row.at("run_dir"),
                  "runs/short/" + c + "/" + source + "/seed_" + std::to_string(seed));
        EXPECT_EQ(row.at("outcome"), "completed");
        std::ifstream in(out / row.at("run_dir") / "metrics.json");
        const json m = json::parse(in);
        EXPECT_EQ(std::stod(row.at("tracking_rms_mm")), m.at("tracking_rms_mm").get<double>());
        EXPECT_EQ(m.at("seed").get<int>(), seed);

        const Scenario s = load_scenario((out / row.at("run_dir") / "scenario.yaml").string());
        const Scenario e = expected_scenario(c, source, seed);
        for (const char* section :
             {"calibration", "rangefinder", "sim", "controller", "layer_height", "path"}) {
          EXPECT_EQ(section_text(s, section), section_text(e, section)) << section;
        }
        EXPECT_EQ(s.seed, static_cast<std::uint64_t>(seed));
        // the same facts, spelled out
        const bool calibrated = source == "calibration" || source == "all";
        const Vec3 zero = {0, 0, 0};
        EXPECT_EQ(s.calibration.translation_mm,
                  calibrated ? base.calibration.translation_mm : zero);
        EXPECT_EQ(s.calibration.rotation_deg, calibrated ? base.calibration.rotation_deg : zero);
        EXPECT_EQ(s.rangefinder.noise_std_mm, source == "rangefinder" || source == "all"
                                                  ? 0.02
                                                  : base.rangefinder.noise_std_mm);
        EXPECT_EQ(s.sim.command_latency_ms,
                  source == "sim" || source == "all" ? 2.0 : base.sim.command_latency_ms);
        EXPECT_EQ(s.controller.k_d == base.controller.k_d, c == "paper");
      }
    }
  }

  // budget.md's cells, dominant sources and sums, recomputed from the csv
  const std::string md = read(out / kBudgetMd);
  const auto values = [&](const std::string& c, const std::string& source, const std::string& key) {
    std::vector<double> v;
    for (const auto& row : rows) {
      if (row.at("controller") == c && row.at("source") == source)
        v.push_back(std::stod(row.at(key)));
    }
    return v;
  };
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  };
  for (const std::string key :
       {"tracking_rms_mm", "layer_height_rms_error_mm", "bead_placement_rms_mm"}) {
    SCOPED_TRACE(key);
    for (const std::string& source : kSources) {
      std::string line = "| short | " + source + " |";
      for (const std::string c : {"paper", "plus"}) {
        const std::vector<double> v = values(c, source, key);
        ASSERT_EQ(v.size(), 2u);
        line += " " + g4(mean(v)) + " (max " + g4(*std::max_element(v.begin(), v.end())) + ") |";
      }
      EXPECT_NE(md.find(line + "\n"), std::string::npos) << line << "\n" << md;
    }
    for (const std::string c : {"paper", "plus"}) {
      const double none = mean(values(c, "none", key));
      std::string dominant;
      double largest = 0, squares = 0;
      for (const std::string source : {"calibration", "rangefinder", "sim"}) {
        const double d = mean(values(c, source, key)) - none;
        squares += d * d;
        if (dominant.empty() || d > largest) {
          dominant = source;
          largest = d;
        }
      }
      const std::string line =
          "- short, " + c + ": dominant source **" + dominant + "** (" + signed_g4(largest) +
          " over none); root-sum-square of the sources' increments " + g4(std::sqrt(squares)) +
          ", all's increment " + signed_g4(mean(values(c, "all", key)) - none) + "\n";
      EXPECT_NE(md.find(line), std::string::npos) << line << "\n" << md;
    }
  }
  // the third metric's table, under its registry title
  EXPECT_NE(md.find("## bead placement rms (mm)\n\n| scenario | source | paper | plus |"),
            std::string::npos)
      << md;
  for (const std::string c : {"paper", "plus"}) {
    long long contacts = 0, joints = 0, velocities = 0;
    for (const auto& row : rows) {
      if (row.at("controller") != c) continue;
      contacts += std::stoll(row.at("nozzle_contacts"));
      joints += std::stoll(row.at("joint_limit_violations"));
      velocities += std::stoll(row.at("velocity_limit_violations"));
    }
    const std::string line = "- " + c + ": 10/10 completed; nozzle contacts " +
                             std::to_string(contacts) + ", joint limit violations " +
                             std::to_string(joints) + ", velocity limit violations " +
                             std::to_string(velocities) + "\n";
    EXPECT_NE(md.find(line), std::string::npos) << line << "\n" << md;
  }

  // the sources change the runs: none and all differ, the two seeds differ
  EXPECT_NE(rows[0].at("scenario_hash"), rows[8].at("scenario_hash"));
  EXPECT_NE(rows[0].at("layer_height_rms_error_mm"), rows[8].at("layer_height_rms_error_mm"));

  // --resume: nothing runs again, the tables are the same
  const std::string csv = read(out / kBudgetCsv);
  BudgetOptions again = o;
  again.resume = true;
  const StudyOutcome second = run_budget(again);
  EXPECT_EQ(second.runs, 0);
  EXPECT_EQ(second.skipped, 20);
  EXPECT_EQ(read(out / kBudgetCsv), csv);
  EXPECT_EQ(read(out / kBudgetMd), md);
  // without it, the folder is refused
  EXPECT_THROW(run_budget(o), Error);
}

// the message of what run_budget throws, "" when it does not
std::string refusal(const BudgetOptions& o) {
  try {
    run_budget(o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Budget, PresetWithAnUnknownSectionOrKeyIsRefusedBeforeAnyRun) {
  const fs::path dir = fresh_dir("bad_preset");
  const fs::path section =
      write(dir / "section.yaml", "rangefinder:\n  noise_std_mm: 0.02\nscam:\n  enabled: true\n");
  std::string what = refusal(options(dir, section));
  EXPECT_EQ(what.rfind(section.string() + ":3:1: key 'scam': unknown key", 0), 0u) << what;

  const fs::path key =
      write(dir / "key.yaml", "sim:\n  command_latency_ms: 2.0\n  comand_latency: 1.0\n");
  what = refusal(options(dir, key));
  EXPECT_EQ(what.rfind(key.string() + ":3:3: key 'sim.comand_latency': unknown key", 0), 0u)
      << what;

  const fs::path value = write(dir / "value.yaml", "sim:\n  command_latency_ms: 9.0\n");
  what = refusal(options(dir, value));
  EXPECT_EQ(what.rfind(value.string() + ":2:3: key 'sim.command_latency_ms'", 0), 0u) << what;

  // a top-level key is no error model
  const fs::path top = write(dir / "top.yaml", "sim:\n  command_latency_ms: 2.0\nseed: 3\n");
  what = refusal(options(dir, top));
  EXPECT_EQ(what.rfind(top.string() + ":3:1: key 'seed': expected a section", 0), 0u) << what;

  const fs::path missing = dir / "missing.yaml";
  what = refusal(options(dir, missing));
  EXPECT_EQ(what.rfind(missing.string() + ": expected an overlay file", 0), 0u) << what;

  BudgetOptions controller = options(dir, write(dir / "good.yaml", kPreset));
  controller.controllers = {"paper", "mpc"};
  what = refusal(controller);
  EXPECT_NE(what.find("'mpc'"), std::string::npos) << what;

  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Budget, SourcesFollowThePresetsSections) {
  const fs::path dir = fresh_dir("sources");
  const fs::path preset =
      write(dir / "preset.yaml",
            "# a preset\nsim:\n  command_latency_ms: 2.0\ncalibration:\n"
            "  translation_mm: [0, 0, 1]\nrangefinder:\n  noise_std_mm: 0.02\n");
  const std::vector<BudgetSource> sources = budget_sources(preset.string());
  std::vector<std::string> names;
  for (const BudgetSource& s : sources) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"none", "calibration", "sim", "rangefinder", "all"}));
  EXPECT_TRUE(sources[0].sections.empty());
  EXPECT_TRUE(sources[0].zero_calibration);
  // the preset's calibration section is the calibration source's
  EXPECT_EQ(sources[1].sections, (std::vector<std::string>{"calibration"}));
  EXPECT_FALSE(sources[1].zero_calibration);
  EXPECT_EQ(sources[2].sections, (std::vector<std::string>{"sim"}));
  EXPECT_TRUE(sources[2].zero_calibration);
  EXPECT_EQ(sources[4].sections, (std::vector<std::string>{"sim", "calibration", "rangefinder"}));
  EXPECT_FALSE(sources[4].zero_calibration);
}

TEST(Overlay, SectionsRestrictWhatIsAppliedAndEveryKeyIsChecked) {
  const fs::path dir = fresh_dir("sections");
  const fs::path file = write(dir / "preset.yaml", kPreset);
  const Scenario base = load_scenario(kShort);
  Scenario s = base;
  apply_overlay(s, file.string(), {"sim"});
  EXPECT_EQ(s.sim.command_latency_ms, 2.0);
  EXPECT_EQ(s.rangefinder.noise_std_mm, base.rangefinder.noise_std_mm);
  // a known section the file does not hold changes nothing
  Scenario t = base;
  apply_overlay(t, file.string(), {"patient"});
  EXPECT_TRUE(same_settings(t, base));

  // a name that is no section: named with the file (and its line when written there)
  try {
    apply_overlay(s, file.string(), {"sim", "scam"});
    ADD_FAILURE() << "scam was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": key 'scam': expected a section", 0),
              0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'scan'"), std::string::npos) << e.what();
  }
  // a bad key outside the chosen sections is refused with its line all the same
  const fs::path bad = write(dir / "bad.yaml",
                             "sim:\n  command_latency_ms: 2.0\nrangefinder:\n"
                             "  noise: 0.1\n");
  try {
    apply_overlay(s, bad.string(), {"sim"});
    ADD_FAILURE() << "rangefinder.noise was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ":4:3: key 'rangefinder.noise'", 0), 0u)
        << e.what();
  }

  const std::vector<OverlayEntry> entries = overlay_entries(file.string());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].name, "rangefinder");
  EXPECT_EQ(entries[0].mark.line, 1);
  EXPECT_EQ(entries[1].name, "sim");
  EXPECT_EQ(entries[1].mark.line, 3);
  EXPECT_TRUE(entries[1].section);
}

}  // namespace
}  // namespace ppfc::app
