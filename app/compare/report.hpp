#pragma once

// compare.csv and compare.md from the runs of ppfc-sim compare.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ppfc::app {

struct CompareRow {
  std::string scenario;  // the file's stem
  std::string controller;
  int seed = 0;
  std::string run_dir;     // relative to the compare folder
  nlohmann::json metrics;  // the run's metrics.json; null when it did not run
  std::string error;       // why not
};

// one line per run, the header first (compare_columns())
std::string compare_csv(const std::vector<CompareRow>& rows);

// the Markdown table, one row per scenario and controller in the order they
// first appear in rows, then one line per scenario naming the best
// controller on tracking rms, angle rms and layer height
std::string compare_markdown(const std::vector<CompareRow>& rows);

}  // namespace ppfc::app
