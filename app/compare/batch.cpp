#include "compare/batch.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "common/folder_lock.hpp"
#include "common/parallel.hpp"
#include "ppfc/error.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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

// one run into its folder, its metrics (or why not) into row
void run_one(const Scenario& scenario, const fs::path& run_dir, RunRow& row) {
  try {
    fs::create_directories(run_dir);
    RunOptions options;
    options.out_dir = run_dir.string();
    options.quiet = true;
    run_world(build_world(scenario), options);
    row.metrics = finished_metrics(run_dir);
    if (!row.metrics.is_object()) row.error = "no metrics.json written";
  } catch (const std::exception& e) {
    row.metrics = nullptr;
    row.error = e.what();
  }
}

}  // namespace

Scenario spec_scenario(const RunSpec& spec) {
  Scenario s = load_scenario(spec.scenario_file, spec.sets);
  for (const OverlayLayer& layer : spec.overlays) {
    if (layer.sections.empty()) {
      apply_overlay(s, layer.file);
    } else {
      apply_overlay(s, layer.file, layer.sections);
    }
  }
  apply_override(s, "seed", std::to_string(spec.row.seed), "--seeds");
  validate_scenario(s, spec.scenario_file);
  return s;
}

std::vector<RunRow> run_batch(const std::vector<RunSpec>& specs, const BatchOptions& o,
                              BatchOutcome& outcome) {
  const auto start = std::chrono::steady_clock::now();
  // every run's scenario first: a file that does not load stops the command
  // before any run
  std::vector<Scenario> scenarios;
  std::vector<RunRow> rows;
  for (const RunSpec& spec : specs) {
    scenarios.push_back(spec_scenario(spec));
    rows.push_back(spec.row);
  }

  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  FolderLock lock(dir.string());
  if (!o.resume && fs::exists(dir / o.table)) {
    throw Error(dir.string() + " already holds " + o.table_holds + " (" + (dir / o.table).string() +
                "); --resume continues it, or choose another --out");
  }
  std::vector<std::size_t> pending;
  outcome = BatchOutcome{};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    json done = o.resume ? finished_metrics(dir / rows[i].run_dir, scenario_hash(scenarios[i]))
                         : json(nullptr);
    if (done.is_object()) {
      rows[i].metrics = std::move(done);
      ++outcome.skipped;
    } else {
      pending.push_back(i);
    }
  }

  std::mutex mutex;
  parallel_for(pending.size(), o.jobs, [&](std::size_t k) {
    const std::size_t i = pending[k];
    const auto run_start = std::chrono::steady_clock::now();
    run_one(scenarios[i], dir / rows[i].run_dir, rows[i]);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    std::lock_guard<std::mutex> guard(mutex);
    if (o.on_run) o.on_run(run_line(rows[i], seconds));
  });
  outcome.runs = static_cast<int>(pending.size());
  for (const RunRow& r : rows) {
    outcome.failures += !r.metrics.is_object() || r.metrics["outcome"] != "completed";
  }
  if (o.write_tables) o.write_tables(rows);
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rows;
}

std::vector<std::string> scenario_stems(const std::vector<std::string>& files,
                                        const std::string& command) {
  if (files.empty()) throw Error(command + ": expected at least one scenario file");
  std::vector<std::string> stems;
  for (const std::string& file : files) {
    const std::string stem = fs::path(file).stem().string();
    if (std::find(stems.begin(), stems.end(), stem) != stems.end()) {
      throw Error(command + ": two scenario files named '" + stem + "' (" + file +
                  "): their run folders would be the same");
    }
    stems.push_back(stem);
  }
  return stems;
}

std::string run_line(const RunRow& r, double seconds) {
  char text[400];
  if (!r.metrics.is_object()) {
    std::snprintf(text, sizeof text, "%s: error: %s", r.run_dir.c_str(), r.error.c_str());
    return text;
  }
  const json& m = r.metrics;
  // the bead's placement on the skin, where metrics.json has it
  std::string bead;
  if (m.contains("bead_placement_rms_mm") && m["bead_placement_rms_mm"].is_number()) {
    char part[64];
    std::snprintf(part, sizeof part, ", bead placement rms %.4f mm",
                  m["bead_placement_rms_mm"].get<double>());
    bead += part;
  }
  if (m.contains("bead_on_target") && m["bead_on_target"].is_number()) {
    char part[64];
    std::snprintf(part, sizeof part, ", on target %.1f %%",
                  100 * m["bead_on_target"].get<double>());
    bead += part;
  }
  std::snprintf(text, sizeof text,
                "%s: %s, tracking rms %.4f mm (max %.4f), angle rms %.4f deg, layer height rms "
                "%.4f mm, bead volume cv %.3f%s, %.1f s",
                r.run_dir.c_str(), m.value("outcome", "").c_str(), m.value("tracking_rms_mm", 0.0),
                m.value("tracking_max_mm", 0.0), m.value("angle_rms_deg", 0.0),
                m.value("layer_height_rms_error_mm", 0.0), m.value("bead_volume_cv", 0.0),
                bead.c_str(), seconds);
  return text;
}

}  // namespace ppfc::app
