#include <cmath>
#include <filesystem>

#include "check/check.hpp"
#include "check/check_report.hpp"
#include "common/atomic_write.hpp"
#include "common/csv.hpp"
#include "common/text.hpp"
#include "report/table.hpp"

namespace ppfc::app {

namespace {

std::string cell(double v) { return std::isfinite(v) ? full_precision(v) : ""; }

// the rows as check.csv has them
Table check_rows(const CheckResult& result) {
  Table t{{"scenario", "metric", "baseline", "now", "tolerance", "pass", "verdict"}, {}};
  for (const CheckRow& r : result.rows) {
    const bool outcome = r.metric == "outcome";
    t.rows.push_back({r.scenario, r.metric, outcome ? "" : cell(r.baseline),
                      outcome ? "" : cell(r.now), outcome ? "" : cell(r.tolerance),
                      r.pass ? "1" : "0", r.verdict});
  }
  return t;
}

}  // namespace

void write_check_files(const CheckResult& result, const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const Table t = check_rows(result);
  std::string csv = csv_row(t.header) + "\n";
  for (const auto& row : t.rows) csv += csv_row(row) + "\n";
  write_file_atomically((fs::path(dir) / kCheckCsv).string(), csv);
  const std::string table = check_table(result);
  // the verdict: the table's last line
  const std::size_t last = table.rfind('\n', table.size() - 2);
  const std::string verdict = table.substr(last + 1, table.size() - last - 2);
  write_check_report(dir, result, table, verdict);
}

}  // namespace ppfc::app
