#include "compare/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "common/atomic_write.hpp"
#include "common/folder_lock.hpp"
#include "common/parallel.hpp"
#include "compare/report.hpp"
#include "ppfc/error.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kBuiltIn = "paper, plus, clik";

bool is_yaml(const std::string& name) {
  const std::string ext = fs::path(name).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

// one run to do: its scenario, resolved before anything runs
struct Triple {
  CompareRow row;
  Scenario scenario;
};

Scenario triple_scenario(const std::string& file, const CompareController& c, int seed) {
  Scenario s = load_scenario(file, {"controller.kind=" + c.kind});
  if (!c.overlay.empty()) apply_overlay(s, c.overlay);
  apply_override(s, "seed", std::to_string(seed), "--seeds");
  validate_scenario(s, file);
  return s;
}

// the run folder's metrics.json when it is there and whole (written
// atomically), and, given a hash, of a scenario with these settings (an
// overlay edited since is run again)
json finished_metrics(const fs::path& run_dir, const std::string& hash = "") {
  const fs::path file = run_dir / "metrics.json";
  if (!fs::exists(file)) return nullptr;
  std::ifstream in(file);
  json m = json::parse(in, nullptr, false);
  if (!m.is_object() || !m.contains("outcome")) return nullptr;
  if (!hash.empty() && m.value("scenario_hash", "") != hash) return nullptr;
  return m;
}

std::string run_line(const CompareRow& r, double seconds) {
  char text[320];
  if (!r.metrics.is_object()) {
    std::snprintf(text, sizeof text, "%s: error: %s", r.run_dir.c_str(), r.error.c_str());
    return text;
  }
  const json& m = r.metrics;
  std::snprintf(text, sizeof text,
                "%s: %s, tracking rms %.4f mm (max %.4f), angle rms %.4f deg, layer height rms "
                "%.4f mm, bead volume cv %.3f, %.1f s",
                r.run_dir.c_str(), m.value("outcome", "").c_str(), m.value("tracking_rms_mm", 0.0),
                m.value("tracking_max_mm", 0.0), m.value("angle_rms_deg", 0.0),
                m.value("layer_height_rms_error_mm", 0.0), m.value("bead_volume_cv", 0.0), seconds);
  return text;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::vector<CompareController> resolve_controllers(const std::vector<std::string>& names,
                                                   const std::string& source_dir) {
  if (names.empty()) throw Error(std::string("--controllers: expected some of ") + kBuiltIn);
  std::vector<CompareController> out;
  for (const std::string& name : names) {
    CompareController c;
    if (name == "paper") {
      c.name = name;
    } else if (name == "clik") {
      c.name = name;
      c.kind = "clik";
    } else if (name == "plus") {
      c.name = name;
      c.overlay = (fs::path(source_dir) / "scenarios" / "tuned" / "plus.yaml").string();
    } else if (is_yaml(name) && fs::is_regular_file(name)) {
      c.name = fs::path(name).stem().string();
      c.overlay = name;
    } else {
      throw Error("--controllers: unknown controller '" + name + "', expected one of " + kBuiltIn +
                  " or the path of an overlay .yaml file" +
                  (is_yaml(name) ? " (no such file)" : ""));
    }
    for (const CompareController& before : out) {
      if (before.name == c.name) {
        throw Error("--controllers: '" + name + "' names the controller '" + c.name +
                    "' a second time");
      }
    }
    out.push_back(c);
  }
  return out;
}

CompareOutcome run_compare(const CompareOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (o.scenarios.empty()) throw Error("compare: expected at least one scenario file");
  if (o.seeds < 1) throw Error("--seeds: expected at least 1, found " + std::to_string(o.seeds));
  const std::vector<CompareController> controllers =
      resolve_controllers(o.controllers, o.source_dir);

  // every triple's scenario first: a file that does not load stops the
  // command before any run
  std::vector<Triple> triples;
  std::vector<std::string> stems;
  for (const std::string& file : o.scenarios) {
    const std::string stem = fs::path(file).stem().string();
    if (std::find(stems.begin(), stems.end(), stem) != stems.end()) {
      throw Error("compare: two scenario files named '" + stem + "' (" + file +
                  "): their run folders would be the same");
    }
    stems.push_back(stem);
    for (const CompareController& c : controllers) {
      for (int seed = 1; seed <= o.seeds; ++seed) {
        Triple t;
        t.row.scenario = stem;
        t.row.controller = c.name;
        t.row.seed = seed;
        t.row.run_dir = "runs/" + stem + "/" + c.name + "/seed_" + std::to_string(seed);
        t.scenario = triple_scenario(file, c, seed);
        triples.push_back(std::move(t));
      }
    }
  }

  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  FolderLock lock(dir.string());
  if (!o.resume && fs::exists(dir / kCompareCsv)) {
    throw Error(dir.string() + " already holds a comparison (" + (dir / kCompareCsv).string() +
                "); --resume continues it, or choose another --out");
  }
  std::vector<std::size_t> pending;
  CompareOutcome outcome;
  for (std::size_t i = 0; i < triples.size(); ++i) {
    json done = o.resume ? finished_metrics(dir / triples[i].row.run_dir,
                                            scenario_hash(triples[i].scenario))
                         : json(nullptr);
    if (done.is_object()) {
      triples[i].row.metrics = std::move(done);
      ++outcome.skipped;
    } else {
      pending.push_back(i);
    }
  }

  std::mutex mutex;
  parallel_for(pending.size(), o.jobs, [&](std::size_t k) {
    Triple& t = triples[pending[k]];
    const auto run_start = std::chrono::steady_clock::now();
    try {
      const fs::path run_dir = dir / t.row.run_dir;
      fs::create_directories(run_dir);
      RunOptions options;
      options.out_dir = run_dir.string();
      options.quiet = true;
      run_world(build_world(t.scenario), options);
      t.row.metrics = finished_metrics(run_dir);
      if (!t.row.metrics.is_object()) t.row.error = "no metrics.json written";
    } catch (const std::exception& e) {
      t.row.metrics = nullptr;
      t.row.error = e.what();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    std::lock_guard<std::mutex> guard(mutex);
    if (o.on_run) o.on_run(run_line(t.row, seconds));
  });
  outcome.runs = static_cast<int>(pending.size());

  std::vector<CompareRow> rows;
  for (const Triple& t : triples) {
    rows.push_back(t.row);
    outcome.failures += !t.row.metrics.is_object() || t.row.metrics["outcome"] != "completed";
  }
  write_file_atomically((dir / kCompareCsv).string(), compare_csv(rows));
  write_file_atomically((dir / kCompareMd).string(), compare_markdown(rows));
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

bool plot_compare(const std::string& source_dir, const std::string& out_dir, std::string& how) {
  const std::string script = (fs::path(source_dir) / "scripts" / "plot_compare.py").string();
  // Debian's python3 (with python3-matplotlib) before whatever else is on PATH
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  how = python + " " + shell_quote(script) + " " + shell_quote(out_dir);
  if (!fs::exists(script)) return false;
  if (std::system((python + " -c 'import matplotlib, numpy' >/dev/null 2>&1").c_str()) != 0) {
    return false;
  }
  return std::system((how + " >/dev/null").c_str()) == 0;
}

}  // namespace ppfc::app
