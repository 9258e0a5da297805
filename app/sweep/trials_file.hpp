#pragma once

// trials.csv, the table of a sweep: one row per trial (its number, its seed,
// the values drawn for it, then every metric of its run), and summary.json
// over its rows. Written as trials finish, read back to resume or merge.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "batch/study_table.hpp"
#include "common/csv.hpp"
#include "metrics/metrics.hpp"

namespace ppfc::app {

inline constexpr const char* kTrialsFile = "trials.csv";
inline constexpr const char* kSummaryFile = "summary.json";

using TrialsFile = CsvTable;

// the complete rows of a trials.csv (read_csv); throws ppfc::Error when its
// header is not a trials.csv's
TrialsFile read_trials(const std::filesystem::path& file);

// summary.json's content: the trial, failure and completed counts, and of
// each metric its label and unit (the metric registry) and the count, mean,
// std, p5, p50, p95 and max over the rows
nlohmann::json summarize(const TrialsFile& t);

// summary.json of a trials.csv
void write_summary(const std::string& trials_csv, const std::string& summary_json);

}  // namespace ppfc::app
