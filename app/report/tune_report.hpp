#pragma once

// A tune's summary.md and tune.png, from its history.csv (evaluation, the
// parameters, objective, feasible, violation, the recorded metrics): per
// quantity its value at the first evaluation, at the best feasible one and
// its range over the feasible ones; the picture, the objective of each
// feasible evaluation with the best so far, and each parameter's value per
// evaluation.

#include <filesystem>
#include <string>

#include "report/chart.hpp"
#include "report/table.hpp"

namespace ppfc::app {

inline constexpr const char* kTunePng = "tune.png";

// the row of the best feasible evaluation (lowest objective, the earliest of
// equals); -1 when none is feasible
int best_feasible_row(const Table& history);

Table tune_summary_table(const Table& history);
Chart tune_chart(const Table& history, const std::string& title);

// summary.md and tune.png in dir from dir/history.csv
void write_tune_report(const std::filesystem::path& dir, const std::string& name);

}  // namespace ppfc::app
