#pragma once

// A tune's summary.md and tune.png, from its evaluations (typed, as the
// optimiser recorded or replayed them): per quantity (each parameter, the
// objective, the violation, each recorded metric) its value at the first
// evaluation, at the best feasible one and its range over the feasible ones;
// the picture, the objective of each feasible evaluation with the best so
// far, and each parameter's value per evaluation.

#include <filesystem>
#include <string>
#include <vector>

#include "report/chart.hpp"
#include "report/table.hpp"
#include "tune/optimizer.hpp"

namespace ppfc::app {

inline constexpr const char* kTunePng = "tune.png";

// a tune's evaluations and the names of what they hold
struct TuneHistory {
  std::vector<std::string> parameters;  // the keys, in the order of each record's x
  std::vector<std::string> recorded;    // recorded_metrics(spec), in the order of recorded
  std::vector<HistoryRecord> records;   // evaluation i at i
};

// the best feasible evaluation (lowest objective, the earliest of equals);
// -1 when none is feasible
int best_feasible_row(const TuneHistory& history);

Table tune_summary_table(const TuneHistory& history);
Chart tune_chart(const TuneHistory& history, const std::string& title);

// summary.md and tune.png in dir; summary.md's text
std::string write_tune_report(const std::filesystem::path& dir, const std::string& name,
                              const TuneHistory& history);

}  // namespace ppfc::app
