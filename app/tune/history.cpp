#include "tune/history.hpp"

#include <cstdlib>

#include "common/csv.hpp"
#include "common/text.hpp"
#include "metrics/metric_facts.hpp"
#include "ppfc/error.hpp"
#include "scenario/scenario_loader.hpp"
#include "study/study.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// one row's numbers; false when a cell is not one
bool row_numbers(const std::vector<std::string>& cells, std::vector<double>& v) {
  v.assign(cells.size(), 0.0);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    char* stop = nullptr;
    v[c] = std::strtod(cells[c].c_str(), &stop);
    if (cells[c].empty() || *stop != '\0') return false;
  }
  return true;
}

// the evaluations of history.csv's complete rows
HistoryCache history_records(const CsvTable& t, std::size_t parameters, const fs::path& file) {
  HistoryCache cache;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const std::string where = file.string() + ":" + std::to_string(k + 2) + ": ";
    std::vector<double> v;
    if (!row_numbers(t.rows[k], v)) throw Error(where + "expected numbers only");
    if (v[0] != static_cast<double>(k)) {
      throw Error(where + "expected evaluation " + std::to_string(k) + ", found " + t.rows[k][0]);
    }
    HistoryRecord r;
    r.x.assign(v.begin() + 1, v.begin() + 1 + parameters);
    r.evaluation.objective = v[1 + parameters];
    r.evaluation.feasible = v[2 + parameters] != 0;
    r.evaluation.violation = v[3 + parameters];
    r.evaluation.recorded.assign(v.begin() + 4 + parameters, v.end());
    cache.records.push_back(r);
  }
  return cache;
}

}  // namespace

std::vector<std::string> history_header(const TuneSpec& spec) {
  std::vector<std::string> header = {"evaluation"};
  for (const TuneParameter& p : spec.parameters) header.push_back(p.key);
  for (const char* c : {"objective", "feasible", "violation"}) header.push_back(c);
  for (const std::string& m : recorded_metrics(spec)) header.push_back(m);
  return header;
}

std::string history_row(int index, const HistoryRecord& r) {
  std::vector<std::string> cells = {std::to_string(index)};
  for (double x : r.x) cells.push_back(full_precision(x));
  cells.push_back(full_precision(r.evaluation.objective));
  cells.push_back(r.evaluation.feasible ? "1" : "0");
  cells.push_back(full_precision(r.evaluation.violation));
  for (double m : r.evaluation.recorded) cells.push_back(full_precision(m));
  return csv_row(cells);
}

json spec_identity(const TuneSpec& spec) {
  json params = json::array(), objective = json::array(), limits = json::array(),
       scenarios = json::array(), set = json::array();
  for (const TuneParameter& p : spec.parameters)
    params.push_back({{"key", p.key}, {"min", p.min}, {"max", p.max}, {"log", p.log}});
  for (const ObjectiveTerm& t : spec.objective)
    objective.push_back(
        {{"metric", metric(t.metric).name}, {"weight", t.weight}, {"scale", t.scale}});
  for (const MetricLimit& l : spec.limits) {
    json j = {{"metric", metric(l.metric).name}};
    if (l.has_min) j["min"] = l.min;
    if (l.has_max) j["max"] = l.max;
    limits.push_back(j);
  }
  for (const TuneSpec::Fixed& f : spec.set) set.push_back({{"key", f.key}, {"value", f.value}});
  for (const std::string& s : spec.scenarios) {
    // the scenario as resolved: an edit of the file breaks the replay too
    json seeds = json::array();
    for (std::uint64_t seed : spec.seeds) {
      const std::vector<double> starts = [&] {
        std::vector<double> v;
        for (const TuneParameter& p : spec.parameters) v.push_back(p.min);
        return v;
      }();
      seeds.push_back(scenario_hash(tune_scenario(spec, s, seed, starts)));
    }
    scenarios.push_back({{"file", s}, {"hashes", seeds}});
  }
  json identity = {{"tune", spec.file},
                   {"scenarios", scenarios},
                   {"seeds", spec.seeds},
                   {"set", set},
                   {"parameters", params},
                   {"objective", objective},
                   {"limits", limits},
                   {"outcome", spec.required_outcome ? outcome_text(*spec.required_outcome) : ""},
                   {"aggregate", spec.aggregate == Aggregate::mean ? "mean" : "max"},
                   {"algorithm", algorithm_name(spec.algorithm)},
                   {"initial_step", spec.initial_step},
                   {"seed", spec.seed}};
  // --overlay and --set make another tune too (recorded only when given)
  if (!spec.command_line_overlays.empty() || !spec.command_line_sets.empty()) {
    identity["command_line"] = {{"overlays", spec.command_line_overlays},
                                {"set", spec.command_line_sets}};
  }
  return identity;
}

HistoryCache open_history(const TuneSpec& spec, const fs::path& dir, bool resume, bool restart) {
  StudyFolder folder;
  folder.out_dir = dir.string();
  folder.journal = kHistoryFile;
  folder.kind = "tune";
  folder.header = history_header(spec);
  folder.identity_file = kTuneSpecFile;
  folder.identity = spec_identity(spec);
  folder.resume = resume;
  folder.restart = restart;
  return history_records(open_journal(folder), spec.parameters.size(), dir / kHistoryFile);
}

}  // namespace ppfc::app
