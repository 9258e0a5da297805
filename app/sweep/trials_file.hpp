#pragma once

// trials.csv, the journal of a sweep: one row per trial (its number, its
// seed, the values drawn for it, then every metric of its run), read back to
// resume or merge; and summary.json over the trials' typed rows.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "common/csv.hpp"
#include "study/study_row.hpp"

namespace ppfc::app {

inline constexpr const char* kTrialsFile = "trials.csv";
inline constexpr const char* kSummaryFile = "summary.json";

using TrialsFile = CsvTable;

// the complete rows of a trials.csv (read_csv); throws ppfc::Error when its
// header is not a trials.csv's
TrialsFile read_trials(const std::filesystem::path& file);

// summary.json's content: the trial, failure and completed counts, and of
// each metric its label and unit (the metric registry) and the count, mean,
// std, p5, p50, p95 and max over the trials that ran
nlohmann::json summarize(const StudyRows& trials);

}  // namespace ppfc::app
