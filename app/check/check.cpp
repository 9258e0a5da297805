#include "check/check.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_write.hpp"
#include "common/parallel.hpp"
#include "metrics/metrics.hpp"
#include "ppfc/error.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using namespace detail;

struct Expected {
  std::string metric;
  double value = 0, tolerance = 0;
};

struct Entry {
  std::string name, file;  // file: absolute
  std::string file_as_written;
  std::string overlay, overlay_as_written;  // optional, laid over the scenario
  std::vector<Expected> metrics;
};

std::vector<Entry> read_baselines(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError({file, 0, 0}, "", "cannot read the baselines file");
  std::ostringstream text;
  text << in.rdbuf();
  const YAML::Node root = parse_yaml_document(text.str(), file);
  const SourceMark top{file, 1, 1};
  if (!root.IsMap() || !root["scenarios"] || !root["scenarios"].IsMap()) {
    fail(top, "scenarios", "expected a map 'scenarios:' of name -> {file, metrics}");
  }
  const std::string dir = fs::absolute(file).parent_path().string();
  const nlohmann::json known = to_json(RunMetrics{});
  std::vector<Entry> out;
  for (const auto& s : root["scenarios"]) {
    Entry e;
    e.name = s.first.Scalar();
    const SourceMark at = mark_of(s.second, top);
    const std::string key = "scenarios." + e.name;
    if (!s.second.IsMap() || !s.second["file"] || !s.second["metrics"] ||
        !s.second["metrics"].IsMap()) {
      fail(at, key, "expected {file: SCENARIO, metrics: {name: {value, tolerance}}}");
    }
    e.file_as_written =
        read_string(s.second["file"], {mark_of(s.second["file"], at), key + ".file", dir});
    const fs::path f = fs::path(e.file_as_written).is_absolute()
                           ? fs::path(e.file_as_written)
                           : fs::path(dir) / e.file_as_written;
    if (!fs::is_regular_file(f)) {
      fail(mark_of(s.second["file"], at), key + ".file",
           "expected an existing scenario file, found " + quote(f.string()));
    }
    e.file = f.lexically_normal().string();
    if (const YAML::Node o = s.second["overlay"]) {
      e.overlay_as_written = read_string(o, {mark_of(o, at), key + ".overlay", dir});
      const fs::path of = fs::path(e.overlay_as_written).is_absolute()
                              ? fs::path(e.overlay_as_written)
                              : fs::path(dir) / e.overlay_as_written;
      if (!fs::is_regular_file(of)) {
        fail(mark_of(o, at), key + ".overlay",
             "expected an existing overlay file, found " + quote(of.string()));
      }
      e.overlay = of.lexically_normal().string();
    }
    for (const auto& m : s.second["metrics"]) {
      Expected x;
      x.metric = m.first.Scalar();
      const std::string mkey = key + ".metrics." + x.metric;
      const SourceMark mat = mark_of(m.first, at);
      if (!known.contains(x.metric) || !known.at(x.metric).is_number()) {
        fail(mat, mkey, "not a numeric metric of metrics.json");
      }
      if (!m.second.IsMap() || !m.second["value"] || !m.second["tolerance"]) {
        fail(mark_of(m.second, mat), mkey, "expected {value: X, tolerance: T}");
      }
      x.value = read_number(m.second["value"],
                            {mark_of(m.second["value"], mat), mkey + ".value", dir}, any_number());
      x.tolerance = read_number(m.second["tolerance"],
                                {mark_of(m.second["tolerance"], mat), mkey + ".tolerance", dir},
                                non_negative());
      e.metrics.push_back(x);
    }
    out.push_back(e);
  }
  if (out.empty()) fail(top, "scenarios", "expected at least one scenario");
  return out;
}

bool larger_is_better(const std::string& metric) {
  return metric == "path_completion" || metric == "path_coverage";
}

std::vector<CheckRow> check_one(const Entry& e, const std::vector<std::string>& overrides) {
  std::vector<CheckRow> rows;
  nlohmann::json now;
  std::string failure;
  try {
    Scenario scenario = load_scenario(e.file);
    if (!e.overlay.empty()) apply_overlay(scenario, e.overlay);
    for (const std::string& o : overrides) apply_override_string(scenario, o);
    validate_scenario(scenario, e.file);
    const World world = build_world(scenario);
    const RunResult r = run_world(world, {"", true, false, {}});
    now = to_json(r.metrics);
    if (r.metrics.outcome != "completed") failure = "the run ended with " + r.metrics.outcome;
  } catch (const std::exception& ex) {
    failure = ex.what();
  }
  CheckRow outcome{
      e.name, "outcome", 0, 0, 0, failure.empty(), failure.empty() ? "ok" : "FAILED: " + failure};
  rows.push_back(outcome);
  for (const Expected& x : e.metrics) {
    CheckRow row{e.name, x.metric, x.value, std::nan(""), x.tolerance, false, "FAILED: no result"};
    if (now.contains(x.metric)) {
      row.now = now.at(x.metric).get<double>();
      const double change = row.now - x.value;
      row.pass = std::abs(change) <= x.tolerance * (1 + 1e-12) + 1e-15;
      // errors and counts are worse when larger; how much of the path was printed is better
      const bool better = larger_is_better(x.metric) ? change > 0 : change < 0;
      row.verdict = row.pass ? "ok" : better ? "CHANGED (better)" : "WORSE";
    }
    rows.push_back(row);
  }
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

// a tolerance for a new baseline: 5 % of the value, at least the metric's floor
double default_tolerance(const std::string& metric, double value) {
  if (metric.find("violations") != std::string::npos || metric == "nozzle_contacts" ||
      metric == "solver_failures") {
    return 0.0;
  }
  // fractions of the path: a point of 0.5 mm is about 1e-3 of a short path
  if (metric == "path_completion" || metric == "path_coverage") return 5e-3;
  if (metric == "backtrack_mm") return std::max(0.05, 0.05 * std::abs(value));
  double floor = 0.005;  // mm
  if (metric.find("_deg") != std::string::npos) floor = 0.01;
  if (metric == "sim_duration_s") floor = 0.2;
  return std::max(floor, 0.05 * std::abs(value));
}

}  // namespace

CheckResult run_check(const std::string& baselines_file, const std::vector<std::string>& overrides,
                      int jobs) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Entry> entries = read_baselines(baselines_file);
  std::vector<std::vector<CheckRow>> per(entries.size());
  parallel_for(entries.size(), jobs,
               [&](std::size_t i) { per[i] = check_one(entries[i], overrides); });

  CheckResult result;
  for (const auto& rows : per) {
    for (const CheckRow& r : rows) {
      result.rows.push_back(r);
      result.passed = result.passed && r.pass;
    }
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
      std::snprintf(line, sizeof line, "%-24s %-28s %12s %12s %10s  %s\n", r.scenario.c_str(),
                    "outcome", "completed", r.pass ? "completed" : "-", "", r.verdict.c_str());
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
  const std::vector<Entry> entries = read_baselines(baselines_file);
  std::ostringstream y;
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  y << "# Baselines of the regression gate (ppfc-sim check). Rewritten on purpose by\n"
    << "# scripts/rebaseline.sh on " << date << "; tolerances are 5 % of each value with a\n"
    << "# floor per unit, zero for counts. Edit a tolerance by hand when it needs a reason.\n"
    << "scenarios:\n";
  for (const Entry& e : entries) {
    y << "  " << e.name << ":\n    file: " << e.file_as_written << "\n";
    if (!e.overlay.empty()) y << "    overlay: " << e.overlay_as_written << "\n";
    y << "    metrics:\n";
    for (const Expected& x : e.metrics) {
      double value = x.value;
      for (const CheckRow& r : result.rows) {
        if (r.scenario == e.name && r.metric == x.metric && std::isfinite(r.now)) value = r.now;
      }
      y << "      " << x.metric << ": {value: " << format_number(value)
        << ", tolerance: " << format_number(default_tolerance(x.metric, value)) << "}\n";
    }
  }
  write_file_atomically(baselines_file, y.str());
}

}  // namespace ppfc::app
