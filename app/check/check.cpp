#include "check/check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>

#include "check/baselines.hpp"
#include "common/atomic_write.hpp"
#include "metrics/metric_facts.hpp"
#include "metrics/metrics.hpp"
#include "scenario/scenario_loader.hpp"
#include "study/jobs.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

namespace {

using namespace detail;

// the entries --only names (all when it names none), in the file's order
std::vector<BaselineEntry> selected(const std::vector<BaselineEntry>& entries,
                                    const std::vector<std::string>& only, const std::string& file) {
  if (only.empty()) return entries;
  std::vector<std::string> names;
  for (const BaselineEntry& e : entries) names.push_back(e.name);
  for (const std::string& name : only) {
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    const std::string hint = closest(name, names);
    fail({"--only", 0, 0}, name,
         "expected the name of a scenario of " + file + ", found none of that name" +
             (hint.empty() ? " (" + join(names, ", ") + ")" : ", did you mean '" + hint + "'?"));
  }
  std::vector<BaselineEntry> out;
  for (const BaselineEntry& e : entries) {
    if (std::find(only.begin(), only.end(), e.name) != only.end()) out.push_back(e);
  }
  return out;
}

// one metric against its baseline
CheckRow judge(const std::string& scenario, const BaselineMetric& x, const JobResult& run) {
  const MetricFacts& facts = metric(x.metric);
  CheckRow row{scenario, facts.name,         x.value, std::nan(""), x.tolerance,
               false,    "FAILED: no result"};
  if (!run.metrics) return row;
  row.now = metric_value(*run.metrics, x.metric);
  const double change = row.now - x.value;
  row.pass = std::abs(change) <= x.tolerance * (1 + 1e-12) + 1e-15;
  const Better better = facts.better;
  const bool improved = better == Better::higher ? change > 0 : change < 0;
  row.verdict = row.pass                    ? "ok"
                : better == Better::neither ? "CHANGED"
                : improved                  ? "CHANGED (better)"
                                            : "WORSE";
  return row;
}

// the entry's run, its outcome and every metric judged
std::vector<CheckRow> judge_entry(const BaselineEntry& e, const JobResult& run) {
  std::string failure = run.error;
  if (failure.empty() && !run.completed()) {
    failure = run.metrics ? std::string("the run ended with ") + outcome_text(run.metrics->outcome)
                          : std::string("the run did not run");
  }
  std::vector<CheckRow> rows{
      {e.name, "outcome", 0, 0, 0, failure.empty(), failure.empty() ? "ok" : "FAILED: " + failure}};
  for (const BaselineMetric& x : e.metrics) rows.push_back(judge(e.name, x, run));
  return rows;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

CheckResult run_check(const std::string& baselines_file, const CheckOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [](std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  };
  const std::vector<BaselineEntry> entries =
      selected(read_baselines(baselines_file), o.only, baselines_file);
  // every scenario before any run: bad input stops the gate here. The
  // entry's overlays, then --overlay, then --set, then the checks between keys
  std::vector<Job> jobs;
  for (const BaselineEntry& e : entries) {
    std::vector<std::string> overlays = e.overlays;
    overlays.insert(overlays.end(), o.overlays.begin(), o.overlays.end());
    jobs.push_back({compose_scenario(e.file, overlays, o.sets), "", {}, ""});
  }

  // the entries as jobs of the study engine, each judged as it finishes
  std::vector<std::vector<CheckRow>> per(entries.size());
  int done = 0;
  run_all_jobs(jobs, o.jobs, [&](std::size_t i, const JobResult& run) {
    per[i] = judge_entry(entries[i], run);
    int failed = 0;
    for (const CheckRow& r : per[i]) failed += !r.pass;
    char line[256];
    std::snprintf(line, sizeof line, "%s: %zu checks, %d failed, %.1f s (%d of %zu)",
                  entries[i].name.c_str(), per[i].size(), failed, run.seconds, ++done,
                  entries.size());
    if (o.on_scenario) o.on_scenario(line);
  });

  CheckResult result;
  for (const auto& rows : per) {
    for (const CheckRow& r : rows) {
      result.rows.push_back(r);
      result.passed = result.passed && r.pass;
    }
  }
  result.wall_time_s = seconds(start);
  return result;
}

std::string check_table(const CheckResult& result) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-24s %-28s %12s %12s %10s  %s\n", "scenario", "metric",
                "baseline", "now", "tolerance", "verdict");
  out << line;
  for (const CheckRow& r : result.rows) {
    if (r.metric == "outcome") {
      const char* completed = outcome_text(Outcome::completed);
      std::snprintf(line, sizeof line, "%-24s %-28s %12s %12s %10s  %s\n", r.scenario.c_str(),
                    "outcome", completed, r.pass ? completed : "-", "", r.verdict.c_str());
    } else {
      std::snprintf(line, sizeof line, "%-24s %-28s %12s %12s %10s  %s\n", r.scenario.c_str(),
                    r.metric.c_str(), number(r.baseline).c_str(), number(r.now).c_str(),
                    number(r.tolerance).c_str(), r.verdict.c_str());
    }
    out << line;
  }
  int failed = 0;
  for (const CheckRow& r : result.rows) failed += !r.pass;
  out << (result.passed ? "PASSED" : "REGRESSION") << ": " << result.rows.size() << " checks, "
      << failed << " failed, " << number(result.wall_time_s) << " s\n";
  return out.str();
}

void write_junit(const CheckResult& result, const std::string& file) {
  int failures = 0;
  for (const CheckRow& r : result.rows) failures += !r.pass;
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuite name=\"ppfc-sim check\" tests=\"" << result.rows.size() << "\" failures=\""
    << failures << "\" time=\"" << result.wall_time_s << "\">\n";
  for (const CheckRow& r : result.rows) {
    x << "  <testcase classname=\"" << xml_escape(r.scenario) << "\" name=\""
      << xml_escape(r.metric) << "\">";
    if (!r.pass) {
      x << "<failure message=\"" << xml_escape(r.verdict) << "\">" << xml_escape(r.metric)
        << ": baseline " << number(r.baseline) << ", now " << number(r.now) << ", tolerance "
        << number(r.tolerance) << "</failure>";
    }
    x << "</testcase>\n";
  }
  x << "</testsuite>\n";
  write_file_atomically(file, x.str());
}

void rewrite_baselines(const std::string& baselines_file, const CheckResult& result) {
  std::vector<BaselineEntry> entries = read_baselines(baselines_file);
  for (BaselineEntry& e : entries) {
    for (BaselineMetric& x : e.metrics) {
      for (const CheckRow& r : result.rows) {
        if (r.scenario == e.name && r.metric == metric(x.metric).name && std::isfinite(r.now)) {
          x.value = r.now;
        }
      }
    }
  }
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  write_file_atomically(baselines_file, baselines_text(entries, date));
}

}  // namespace ppfc::app
