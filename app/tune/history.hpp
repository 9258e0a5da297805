#pragma once

// history.csv of ppfc-sim tune: one row per evaluation (its index, the
// parameters at %.17g, objective, feasible, violation, the recorded metrics),
// appended as each finishes, and tune_spec.json beside it: what made the
// history (everything of the tune file but its evaluation budget, with each
// scenario's hash at the first point, so that an edited scenario, overlay or
// set: counts). The folder follows the study engine's rule
// (study/study.hpp): refused without --resume or --restart; --restart
// starts it over; --resume keeps the complete rows (a half-written last row
// is dropped) when tune_spec.json is this tune's, and the optimiser replays
// them.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tune/optimizer.hpp"
#include "tune/tune_spec.hpp"

namespace ppfc::app {

inline constexpr const char* kHistoryFile = "history.csv";
inline constexpr const char* kTuneSpecFile = "tune_spec.json";

// history.csv's columns for this tune
std::vector<std::string> history_header(const TuneSpec& spec);

// one evaluation's row
std::string history_row(int index, const HistoryRecord& record);

// tune_spec.json's content
nlohmann::json spec_identity(const TuneSpec& spec);

// the folder's history by the rule above: empty, or the earlier call's
// evaluations. The caller holds the folder's FolderLock. Throws ppfc::Error.
HistoryCache open_history(const TuneSpec& spec, const std::filesystem::path& dir, bool resume,
                          bool restart);

}  // namespace ppfc::app
