// The shipped gate covers PPFC+ and the CLIK baseline under the lab preset,
// and on every entry the metrics it did not gate before, and a
// change that only those metrics see fails it.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "check/baselines.hpp"
#include "check/check.hpp"
#include "metrics/metric_facts.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const fs::path kRegression = fs::path(PPFC_SOURCE_DIR) / "scenarios" / "regression";
const std::string kBaselines = (kRegression / "baselines.yaml").string();

const std::vector<std::string> kNewlyGated = {"bead_placement_max_mm", "true_gap_max_error_mm",
                                              "true_angle_max_deg",    "bead_volume_cv",
                                              "torque_clipping_steps", "sensor_invalid_readings",
                                              "sensor_nan_readings",   "solves_not_converged"};

bool gates(const BaselineEntry& e, const std::string& name) {
  return std::any_of(e.metrics.begin(), e.metrics.end(),
                     [&](const BaselineMetric& m) { return metric(m.metric).name == name; });
}

const BaselineEntry* entry(const std::vector<BaselineEntry>& entries, const std::string& name) {
  for (const BaselineEntry& e : entries) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

TEST(GateEntries, EveryEntryGatesTheMetricsNotGatedBefore) {
  const std::vector<BaselineEntry> entries = read_baselines(kBaselines);
  ASSERT_GE(entries.size(), 10u);
  for (const BaselineEntry& e : entries) {
    for (const std::string& metric : kNewlyGated)
      EXPECT_TRUE(gates(e, metric)) << e.name << "." << metric;
  }
}

TEST(GateEntries, PlusAndClikRunUnderTheLabPreset) {
  const std::vector<BaselineEntry> entries = read_baselines(kBaselines);
  const BaselineEntry* lab = entry(entries, "lab_raster");
  ASSERT_NE(lab, nullptr);
  for (const auto& [name, kind] :
       {std::pair<std::string, ControllerKind>{"lab_plus_raster", ControllerKind::ppfc},
        {"lab_clik_raster", ControllerKind::clik}}) {
    const BaselineEntry* e = entry(entries, name);
    ASSERT_NE(e, nullptr) << name;
    // the entry's scenario: the lab preset, and PPFC+ or CLIK over it
    Scenario s = load_scenario(e->file);
    for (const std::string& overlay : e->overlays) apply_overlay(s, overlay);
    EXPECT_TRUE(s.scan.enabled) << name;  // the lab's
    EXPECT_EQ(s.controller.kind, kind) << name;
    if (kind == ControllerKind::ppfc) {
      EXPECT_EQ(s.controller.projection, Projection::task) << name;  // PPFC+'s
    }
    // gated on at least what lab_raster is
    for (const BaselineMetric& m : lab->metrics) {
      const std::string gated = metric(m.metric).name;
      EXPECT_TRUE(gates(*e, gated)) << name << "." << gated;
    }
  }
}

// the names of the metrics a run of entry with these --set fails on
std::vector<std::string> failures(const std::string& name, const std::vector<std::string>& sets) {
  CheckOptions o;
  o.only = {name};
  o.sets = sets;
  o.jobs = 1;
  std::vector<std::string> out;
  for (const CheckRow& row : run_check(kBaselines, o).rows) {
    if (!row.pass) out.push_back(row.metric);
  }
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(GateEntries, TheSensorCountsFailTheGateWhenTheSensorChanges) {
  // the noisy sensor's dropouts twice as likely: its invalid readings fail
  const std::vector<std::string> dropouts =
      failures("noisy_sensor", {"rangefinder.dropout_prob=0.1"});
  EXPECT_TRUE(has(dropouts, "sensor_invalid_readings"));
  // a faulty driver's NaNs: the NaN count fails
  const std::vector<std::string> nans = failures("raster", {"rangefinder.nan_prob=0.01"});
  EXPECT_TRUE(has(nans, "sensor_nan_readings"));
}

}  // namespace
}  // namespace ppfc::app
