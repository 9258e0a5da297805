#pragma once

// The regression gate's summary.md and check.png, from its typed rows
// (check/check.hpp's CheckResult): the table the terminal shows, and per
// metric each entry's deviation from its baseline as a fraction of its
// tolerance, with the band of +-1 inside which it passes.

#include <filesystem>
#include <string>

#include "check/check.hpp"
#include "report/chart.hpp"
#include "report/table.hpp"

namespace ppfc::app {

inline constexpr const char* kCheckCsv = "check.csv";
inline constexpr const char* kCheckPng = "check.png";

// (now - baseline) / tolerance, 0 when now equals the baseline, +-inf beyond
// a tolerance of 0; NaN without a value now
double tolerance_fraction(double baseline, double now, double tolerance);

Chart check_chart(const CheckResult& result, const std::string& title);

// summary.md (the table as the terminal shows it, then the verdict line) and check.png in dir
void write_check_report(const std::filesystem::path& dir, const CheckResult& result,
                        const std::string& table_text, const std::string& verdict);

}  // namespace ppfc::app
