#include "compare/budget.hpp"

#include <chrono>
#include <filesystem>

#include "common/atomic_write.hpp"
#include "compare/compare.hpp"
#include "ppfc/error.hpp"
#include "scenario/overlay.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string>& zero_calibration_sets() {
  static const std::vector<std::string> sets = {"calibration.translation_mm=[0, 0, 0]",
                                                "calibration.rotation_deg=[0, 0, 0]"};
  return sets;
}

// one run's spec: the controller's, with the source's changes between its
// overlay and the seed
RunSpec budget_spec(const std::string& file, const CompareController& c, const BudgetSource& source,
                    const std::string& preset, int seed) {
  RunSpec spec = controller_spec(file, c, seed);
  if (source.zero_calibration) {
    spec.sets.insert(spec.sets.end(), zero_calibration_sets().begin(),
                     zero_calibration_sets().end());
  }
  if (!source.sections.empty()) spec.overlays.push_back({preset, source.sections});
  spec.row.source = source.name;
  return spec;
}

}  // namespace

std::vector<BudgetSource> budget_sources(const std::string& preset) {
  std::vector<BudgetSource> out = {{kSourceNone, true, {}}, {kSourceCalibration, false, {}}};
  BudgetSource all{kSourceAll, false, {}};
  for (const OverlayEntry& e : overlay_entries(preset)) {
    if (!e.section) {
      throw ScenarioError(e.mark, e.name,
                          "expected a section of error models (rangefinder:, patient:, ...), "
                          "found a top-level key");
    }
    all.sections.push_back(e.name);
    if (e.name == kSourceCalibration) {
      out[1].sections = {e.name};
    } else {
      out.push_back({e.name, true, {e.name}});
    }
  }
  out.push_back(all);
  return out;
}

BatchOutcome run_budget(const BudgetOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (o.scenarios.empty()) throw Error("budget: expected at least one scenario file");
  if (o.seeds < 1) throw Error("--seeds: expected at least 1, found " + std::to_string(o.seeds));
  if (o.preset.empty()) throw Error("--preset: expected an overlay file with the error models");
  const std::vector<CompareController> controllers = resolve_controllers(o.controllers, o.data_dir);
  const std::vector<std::string> stems = scenario_stems(o.scenarios, "budget");
  const std::vector<BudgetSource> sources = budget_sources(o.preset);

  std::vector<RunSpec> specs;
  for (std::size_t f = 0; f < o.scenarios.size(); ++f) {
    for (const CompareController& c : controllers) {
      for (const BudgetSource& source : sources) {
        for (int seed = 1; seed <= o.seeds; ++seed) {
          RunSpec spec = budget_spec(o.scenarios[f], c, source, o.preset, seed);
          spec.row.scenario = stems[f];
          spec.row.run_dir = "runs/" + stems[f] + "/" + c.name + "/" + source.name + "/seed_" +
                             std::to_string(seed);
          specs.push_back(std::move(spec));
        }
      }
    }
  }

  const auto write_tables = [&](const std::vector<RunRow>& rows) {
    const fs::path dir(o.out_dir);
    write_file_atomically((dir / kBudgetCsv).string(), budget_csv(rows));
    write_file_atomically((dir / kBudgetMd).string(), budget_markdown(rows, o.metrics, o.preset));
    write_batch_report(dir, runs_table(rows, budget_columns()), budget_report());
  };
  const BatchOptions batch{o.out_dir, kBudgetCsv, "an error budget", o.jobs,
                           o.resume,  o.on_run,   write_tables};
  BatchOutcome outcome;
  run_batch(specs, batch, outcome);
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

std::vector<std::string> budget_columns() {
  return run_columns({"scenario", "controller", "seed", "source", "run_dir"});
}

BatchReport budget_report() {
  return {"ppfc-sim budget",
          {"scenario", "controller", "source"},
          {"bead_placement_rms_mm", "bead_on_target", "true_gap_rms_error_mm", "true_angle_rms_deg",
           "tracking_rms_mm", "layer_height_rms_error_mm"},
          {"source"},
          {"scenario", "controller"},
          kBudgetPng};
}

}  // namespace ppfc::app
