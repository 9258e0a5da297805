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

#include "common/csv.hpp"
#include "metrics/metrics.hpp"

namespace ppfc::app {

inline constexpr const char* kTrialsFile = "trials.csv";
inline constexpr const char* kSummaryFile = "summary.json";

struct TrialsFile {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::uintmax_t complete_bytes = 0;  // up to the end of the last complete row
};

// the complete rows of a trials.csv; a last line without its newline or with
// the wrong number of cells (a crash while writing) is left out
TrialsFile read_trials(const std::filesystem::path& file);

// the columns trials.csv has after the parameters: every metric of a run
std::vector<std::string> metric_columns();
// a run's metrics as cells of those columns
std::vector<std::string> metric_cells(const RunMetrics& m);

// summary.json's content: the trial, failure and completed counts, and of
// each metric its label and unit (the metric registry) and the count, mean,
// std, p5, p50, p95 and max over the rows
nlohmann::json summarize(const TrialsFile& t);

// summary.json of a trials.csv
void write_summary(const std::string& trials_csv, const std::string& summary_json);

}  // namespace ppfc::app
