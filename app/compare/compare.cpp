#include "compare/compare.hpp"

#include <filesystem>

#include "common/atomic_write.hpp"
#include "common/paths.hpp"
#include "compare/compare_markdown.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kBuiltIn = "paper, plus, clik";
const std::vector<std::string> kCompareLabels = {"scenario", "controller", "seed", "run_dir"};

bool is_yaml(const std::string& name) {
  const std::string ext = fs::path(name).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

}  // namespace

RunSpec controller_spec(const std::string& scenario_file, const CompareController& c, int seed) {
  RunSpec spec;
  spec.job.scenario_file = scenario_file;
  spec.job.layers.push_back({"", {}, {"controller.kind=" + c.kind}, "--controllers " + c.name});
  if (!c.overlay.empty()) spec.job.layers.push_back({c.overlay, {}, {}, c.overlay});
  spec.job.seed = static_cast<std::uint64_t>(seed);
  spec.labels.controller = c.name;
  spec.labels.seed = seed;
  return spec;
}

std::vector<CompareController> resolve_controllers(const std::vector<std::string>& names,
                                                   const std::string& data_dir) {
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
      c.overlay = (fs::path(data_dir) / "scenarios" / "tuned" / "plus.yaml").string();
    } else if (is_yaml(name) && fs::is_regular_file(resolve_path(name, ""))) {
      c.name = fs::path(name).stem().string();
      c.overlay = resolve_path(name, "").string();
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

std::string compare_run_dir(const std::string& stem, const std::string& controller, int seed) {
  return "runs/" + stem + "/" + controller + "/seed_" + std::to_string(seed);
}

std::vector<CompareGroup> compare_groups(const CompareOptions& o) {
  const std::vector<CompareController> controllers = resolve_controllers(o.controllers, o.data_dir);
  std::vector<CompareGroup> groups;
  for (const std::string& stem : scenario_stems(o.scenarios, "compare")) {
    for (int seed = 1; seed <= o.seeds; ++seed) {
      CompareGroup g{stem + "_seed_" + std::to_string(seed), {}, {}};
      for (const CompareController& c : controllers) {
        g.controllers.push_back(c.name);
        g.run_dirs.push_back(compare_run_dir(stem, c.name, seed));
      }
      groups.push_back(std::move(g));
    }
  }
  return groups;
}

namespace {

// every (scenario, controller, seed) triple, with the command line's overlays and sets
std::vector<RunSpec> compare_specs(const CompareOptions& o) {
  const std::vector<CompareController> controllers = resolve_controllers(o.controllers, o.data_dir);
  const std::vector<std::string> stems = scenario_stems(o.scenarios, "compare");
  std::vector<RunSpec> specs;
  for (std::size_t f = 0; f < o.scenarios.size(); ++f) {
    for (const CompareController& c : controllers) {
      for (int seed = 1; seed <= o.seeds; ++seed) {
        RunSpec spec = controller_spec(o.scenarios[f], c, seed);
        spec.job.overlays = o.overlays;
        spec.job.sets = o.sets;
        spec.labels.scenario = stems[f];
        spec.labels.run_dir = compare_run_dir(stems[f], c.name, seed);
        specs.push_back(std::move(spec));
      }
    }
  }
  return specs;
}

}  // namespace

CompareOutcome run_compare(const CompareOptions& o) {
  if (o.scenarios.empty()) throw Error("compare: expected at least one scenario file");
  if (o.seeds < 1) throw Error("--seeds: expected at least 1, found " + std::to_string(o.seeds));
  ControllerRunsOptions runs = runs_options(o, kCompareCsv, "comparison", kCompareLabels);
  // the end of the study: its Markdown and its picture from the rows
  runs.write_tables = [&](const StudyRows& rows) {
    write_file_atomically((fs::path(o.out_dir) / kCompareMd).string(), compare_markdown(rows));
    return write_group_report(o.out_dir, rows, compare_report());
  };
  return run_controller_study(compare_specs(o), runs);
}

std::vector<std::string> compare_columns() { return study_header(kCompareLabels); }

GroupReport compare_report() {
  return {
      "ppfc-sim compare",
      {"scenario", "controller"},
      {MetricId::tracking_rms_mm, MetricId::angle_rms_deg, MetricId::layer_height_rms_error_mm,
       MetricId::path_coverage, MetricId::bead_placement_rms_mm, MetricId::true_gap_rms_error_mm},
      {"scenario"},
      {"controller"},
      kComparePng};
}

}  // namespace ppfc::app
