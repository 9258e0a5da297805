#include "budget/budget.hpp"

#include <filesystem>

#include "common/atomic_write.hpp"
#include "compare/compare.hpp"
#include "ppfc/error.hpp"
#include "scenario/overlay.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kBudgetLabels = {"scenario", "controller", "seed", "source",
                                                "run_dir"};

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
  // the zeroed calibration beside controller.kind, before the controller's overlay
  std::vector<std::string>& defining = spec.job.layers.front().sets;
  if (source.zero_calibration) {
    defining.insert(defining.end(), zero_calibration_sets().begin(), zero_calibration_sets().end());
  }
  if (!source.sections.empty()) spec.job.layers.push_back({preset, source.sections, {}, preset});
  spec.labels.source = source.name;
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

namespace {

// every (scenario, controller, source, seed), with the command line's overlays and sets
std::vector<RunSpec> budget_specs(const BudgetOptions& o) {
  const std::vector<CompareController> controllers = resolve_controllers(o.controllers, o.data_dir);
  const std::vector<std::string> stems = scenario_stems(o.scenarios, "budget");
  const std::vector<BudgetSource> sources = budget_sources(o.preset);
  std::vector<RunSpec> specs;
  for (std::size_t f = 0; f < o.scenarios.size(); ++f) {
    for (const CompareController& c : controllers) {
      for (const BudgetSource& source : sources) {
        for (int seed = 1; seed <= o.seeds; ++seed) {
          RunSpec spec = budget_spec(o.scenarios[f], c, source, o.preset, seed);
          spec.job.overlays = o.overlays;
          spec.job.sets = o.sets;
          spec.labels.scenario = stems[f];
          spec.labels.run_dir = "runs/" + stems[f] + "/" + c.name + "/" + source.name + "/seed_" +
                                std::to_string(seed);
          specs.push_back(std::move(spec));
        }
      }
    }
  }
  return specs;
}

}  // namespace

StudyOutcome run_budget(const BudgetOptions& o) {
  if (o.scenarios.empty()) throw Error("budget: expected at least one scenario file");
  if (o.seeds < 1) throw Error("--seeds: expected at least 1, found " + std::to_string(o.seeds));
  if (o.preset.empty()) throw Error("--preset: expected an overlay file with the error models");
  ControllerRunsOptions runs = runs_options(o, kBudgetCsv, "budget", kBudgetLabels);
  // the end of the study: its Markdown and its picture from the rows
  runs.write_tables = [&](const StudyRows& rows) {
    write_file_atomically((fs::path(o.out_dir) / kBudgetMd).string(),
                          budget_markdown(rows, o.metrics, o.preset));
    return write_group_report(o.out_dir, rows, budget_report());
  };
  return run_controller_study(budget_specs(o), runs);
}

std::vector<std::string> budget_columns() { return study_header(kBudgetLabels); }

GroupReport budget_report() {
  return {"ppfc-sim budget",
          {"scenario", "controller", "source"},
          {MetricId::bead_placement_rms_mm, MetricId::bead_on_target,
           MetricId::true_gap_rms_error_mm, MetricId::true_angle_rms_deg, MetricId::tracking_rms_mm,
           MetricId::layer_height_rms_error_mm},
          {"source"},
          {"scenario", "controller"},
          kBudgetPng};
}

}  // namespace ppfc::app
