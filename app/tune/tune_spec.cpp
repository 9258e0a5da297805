#include "tune/tune_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "common/paths.hpp"
#include "metrics/metric_facts.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "scenario/schema.hpp"
#include "yaml/document.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using namespace detail;

constexpr int kMaxEvaluations = 100000;

// a scenario key (not a section), with the closest one as a suggestion
const Key& scenario_key(const std::string& path, const Site& key_site) {
  if (const Key* key = find_key(path)) return *key;
  std::vector<std::string> known;
  for (const Key& k : schema()) known.push_back(k.path);
  const std::string hint = closest(path, known);
  if (is_section(path)) {
    fail(key_site.mark, key_site.key,
         "expected a scenario key such as '" + path + "." + "...', found the section '" + path +
             "'");
  }
  fail(key_site.mark, key_site.key,
       hint.empty() ? "unknown scenario key (ppfc-sim keys lists them)"
                    : "unknown scenario key, did you mean '" + hint + "'?");
}

// the fields of a map as name -> (node, site)
struct Fields {
  std::map<std::string, std::pair<YAML::Node, Site>> f;
  Fields(const YAML::Node& node, const Site& site, const std::vector<std::string>& allowed) {
    for (const MapEntry& e : map_entries(node, site, allowed))
      f.emplace(e.name, std::make_pair(e.value, e.site));
  }
  bool has(const std::string& name) const { return f.count(name) != 0; }
  const YAML::Node& node(const std::string& name) const { return f.at(name).first; }
  const Site& site(const std::string& name) const { return f.at(name).second; }
};

TuneParameter read_parameter(const std::string& path, const YAML::Node& node, const Site& site,
                             const Site& key_site) {
  const Key& key = scenario_key(path, key_site);
  if (key.type != "number") {
    fail(key_site.mark, key_site.key,
         "expected a scenario key of real type (a number), found a key of type '" + key.type + "'");
  }
  const Fields f(node, site, {"min", "max", "scale", "start"});
  for (const char* needed : {"min", "max"}) {
    if (!f.has(needed))
      fail(site.mark, site.key, std::string("expected '") + needed + "' (the bounds)");
  }
  TuneParameter p;
  p.key = path;
  p.mark = key_site.mark;
  // the key's own type and range, read as the scenario loader would, naming this file
  Scenario scratch;
  key.read(f.node("min"), f.site("min"), scratch);
  key.read(f.node("max"), f.site("max"), scratch);
  p.min = read_number(f.node("min"), f.site("min"), any_number());
  p.max = read_number(f.node("max"), f.site("max"), any_number());
  if (!(p.max > p.min)) {
    fail(f.site("max").mark, f.site("max").key,
         "expected more than min (" + format_number(p.min) + "), found " + format_number(p.max));
  }
  if (f.has("scale")) {
    p.log = read_choice(f.node("scale"), f.site("scale"), {"linear", "log"}) == "log";
  }
  if (p.log && !(p.min > 0)) {
    fail(f.site("min").mark, f.site("min").key,
         "expected a positive min for scale: log, found " + format_number(p.min));
  }
  if (f.has("start")) {
    key.read(f.node("start"), f.site("start"), scratch);
    p.start = read_number(f.node("start"), f.site("start"), any_number());
    if (!(*p.start >= p.min && *p.start <= p.max)) {
      fail(f.site("start").mark, f.site("start").key,
           "expected a start within [" + format_number(p.min) + ", " + format_number(p.max) +
               "], found " + format_number(*p.start));
    }
  }
  return p;
}

ObjectiveTerm read_term(MetricId metric, const YAML::Node& node, const Site& site) {
  const Fields f(node, site, {"weight", "scale"});
  ObjectiveTerm t;
  t.metric = metric;
  if (f.has("weight")) t.weight = read_number(f.node("weight"), f.site("weight"), any_number());
  if (f.has("scale")) t.scale = read_number(f.node("scale"), f.site("scale"), positive());
  return t;
}

// limits.outcome: how every run must end
Outcome read_outcome(const YAML::Node& value, const Site& site) {
  const std::string text = read_string(value, site);
  const std::optional<Outcome> o = parse_outcome(text);
  if (!o)
    fail(site.mark, site.key,
         "expected an outcome (" + outcome_names() + "), found " + quote(text));
  return *o;
}

std::string resolve_scenario(const YAML::Node& item, const Site& site) {
  const fs::path resolved = resolve_path(read_string(item, site), site.base_dir);
  if (!fs::is_regular_file(resolved)) {
    fail(site.mark, site.key,
         "expected an existing scenario file, found " + quote(resolved.string()));
  }
  return resolved.string();
}

std::string origin_of(const SourceMark& m) {
  return m.file + ":" + std::to_string(m.line) + ":" + std::to_string(m.column);
}

// the scenario file with set: applied (errors name the set entry's line)
Scenario with_set(const TuneSpec& spec, const std::string& scenario_file) {
  Scenario s = load_scenario(scenario_file);
  const std::string dir = fs::path(spec.file).parent_path().string();
  for (const TuneSpec::Fixed& f : spec.set) {
    try {
      apply_override(s, f.key, f.value, origin_of(f.mark), dir);
    } catch (const ScenarioError& e) {
      throw ScenarioError(f.mark, "set." + f.key, e.detail() + " (in " + scenario_file + ")");
    }
  }
  return s;
}

// the top-level keys that are single values or lists
void read_top(TuneSpec& spec, const std::string& name, const YAML::Node& value, const Site& site) {
  if (name == "name") {
    spec.name = read_string(value, site);
  } else if (name == "scenarios") {
    const std::vector<YAML::Node> items = read_nonempty_list(value, site);
    for (std::size_t i = 0; i < items.size(); ++i)
      spec.scenarios.push_back(resolve_scenario(items[i], item_site(site, items[i], i)));
  } else if (name == "seeds") {
    spec.seeds.clear();
    const std::vector<YAML::Node> items = read_nonempty_list(value, site);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Site at = item_site(site, items[i], i);
      const std::uint64_t seed = read_unsigned64(items[i], at);
      if (std::find(spec.seeds.begin(), spec.seeds.end(), seed) != spec.seeds.end())
        fail(at.mark, at.key, "expected each seed once, found " + std::to_string(seed) + " again");
      spec.seeds.push_back(seed);
    }
  } else if (name == "aggregate") {
    spec.aggregate =
        read_choice(value, site, {"mean", "max"}) == "mean" ? Aggregate::mean : Aggregate::max;
  } else if (name == "algorithm") {
    const std::string a = read_choice(value, site, {"bobyqa", "sbplx", "neldermead", "cobyla"});
    spec.algorithm = a == "bobyqa"   ? Algorithm::bobyqa
                     : a == "sbplx"  ? Algorithm::sbplx
                     : a == "cobyla" ? Algorithm::cobyla
                                     : Algorithm::neldermead;
  } else if (name == "max_evaluations") {
    spec.max_evaluations = static_cast<int>(read_integer(value, site, {1, kMaxEvaluations}));
  } else if (name == "initial_step") {
    spec.initial_step =
        read_number(value, site, {0.0, 0.5, true, false, "a number in (0, 0.5]", "(0, 0.5]"});
  } else if (name == "seed") {
    spec.seed = read_unsigned64(value, site);
  }
}

}  // namespace

const char* algorithm_name(Algorithm a) {
  switch (a) {
    case Algorithm::bobyqa:
      return "bobyqa";
    case Algorithm::sbplx:
      return "sbplx";
    case Algorithm::neldermead:
      return "neldermead";
    case Algorithm::cobyla:
      return "cobyla";
  }
  return "?";
}

namespace {

// set: every key a scenario key of the value given, seed excepted
void read_set(TuneSpec& spec, const MapEntry& top_entry, const std::string& dir) {
  if (top_entry.value.IsNull()) return;
  for (const MapEntry& e : map_entries(top_entry.value, top_entry.site, {})) {
    const Site key_site{e.key_mark, e.site.key, dir};
    if (e.name == "seed") fail(e.key_mark, e.site.key, "expected the seeds in 'seeds:'");
    Scenario scratch;
    scenario_key(e.name, key_site).read(e.value, e.site, scratch);
    check_named_file(e.name, e.value, {e.site.mark, "set." + e.name, dir});
    spec.set.push_back({e.name, flow_text(e.value), e.site.mark});
  }
}

// parameters:, objective: and limits:, each a map of at least one entry
void read_terms(TuneSpec& spec, const MapEntry& top_entry, const std::string& dir) {
  const std::string& name = top_entry.name;
  if (top_entry.value.IsNull() && name == "limits") return;
  const std::vector<MapEntry> items = map_entries(top_entry.value, top_entry.site, {});
  if (items.empty()) fail(top_entry.site.mark, name, "expected at least one entry");
  for (const MapEntry& e : items) {
    const Site key_site{e.key_mark, e.site.key, dir};
    if (name == "parameters") {
      spec.parameters.push_back(read_parameter(e.name, e.value, e.site, key_site));
    } else if (name == "objective") {
      spec.objective.push_back(read_term(read_metric_name(e.name, key_site), e.value, e.site));
    } else if (e.name == "outcome") {
      spec.required_outcome = read_outcome(e.value, e.site);
    } else {
      spec.limits.push_back(read_limit(read_metric_name(e.name, key_site), e.value, e.site));
    }
  }
}

// what needs more than one key: the sections needed, no parameter fixed by
// set:, bobyqa's two parameters
void check_tune(const TuneSpec& spec, const std::map<std::string, Site>& given, const Site& top) {
  for (const char* needed : {"scenarios", "parameters", "objective"}) {
    if (!given.count(needed))
      fail(top.mark, needed, std::string("expected '") + needed + ":' (see scenarios/tune/)");
  }
  for (const TuneParameter& p : spec.parameters) {
    for (const TuneSpec::Fixed& f : spec.set) {
      if (f.key == p.key)
        fail(p.mark, "parameters." + p.key, "expected a key not fixed by set: too");
    }
  }
  if (spec.algorithm == Algorithm::bobyqa && spec.parameters.size() < 2) {
    fail(given.count("algorithm") ? given.at("algorithm").mark : top.mark, "algorithm",
         "bobyqa needs at least 2 parameters; choose sbplx, neldermead or cobyla");
  }
}

// each scenario with set: and each parameter at its bounds: errors name this file
void dry_run(const TuneSpec& spec, const std::string& file) {
  for (const std::string& scenario : spec.scenarios) {
    const Scenario base = with_set(spec, scenario);
    validate_scenario(base, scenario + " with " + file + "'s set:");
    for (const TuneParameter& p : spec.parameters) {
      for (const double v : {p.min, p.max}) {
        Scenario s = base;
        try {
          apply_override(s, p.key, format_number(v), origin_of(p.mark));
          validate_scenario(s, origin_of(p.mark));
        } catch (const ScenarioError& e) {
          throw ScenarioError(p.mark, "parameters." + p.key,
                              "at " + format_number(v) + " on " + scenario + ": " + e.detail());
        }
      }
    }
  }
}

}  // namespace

TuneSpec load_tune(const std::string& file) {
  const YAML::Node root = read_yaml_file(file, "a tune file");
  TuneSpec spec;
  spec.file = fs::absolute(file).lexically_normal().string();
  spec.file_as_given = file;
  spec.name = fs::path(file).stem().string();
  const std::string dir = fs::path(spec.file).parent_path().string();
  const Site top{SourceMark{file, 1, 1}, "", dir};
  if (!root.IsMap()) {
    fail(top.mark, "",
         "expected a map with scenarios, parameters, objective, limits, ..., found " +
             describe(root));
  }
  const std::vector<MapEntry> entries =
      map_entries(root, top,
                  {"name", "scenarios", "seeds", "set", "parameters", "objective", "limits",
                   "aggregate", "algorithm", "max_evaluations", "initial_step", "seed"});
  std::map<std::string, Site> given;
  for (const MapEntry& e : entries) {
    given.emplace(e.name, Site{e.key_mark, e.name, dir});
    if (e.name == "set") {
      read_set(spec, e, dir);
    } else if (e.name == "parameters" || e.name == "objective" || e.name == "limits") {
      read_terms(spec, e, dir);
    } else {
      read_top(spec, e.name, e.value, e.site);
    }
  }
  check_tune(spec, given, top);
  dry_run(spec, file);
  return spec;
}

Bounds tune_bounds(const TuneSpec& spec) {
  const Scenario base = with_set(spec, spec.scenarios.at(0));
  Bounds out;
  for (const TuneParameter& p : spec.parameters) {
    ParameterBound b;
    b.min = p.min;
    b.max = p.max;
    b.log = p.log;
    b.start =
        p.start ? *p.start : std::clamp(std::stod(find_key(p.key)->write(base)), p.min, p.max);
    out.push_back(b);
  }
  return out;
}

Scenario tune_scenario(const TuneSpec& spec, const std::string& scenario_file, std::uint64_t seed,
                       const std::vector<double>& values) {
  Scenario s = with_set(spec, scenario_file);
  s.seed = seed;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    apply_override(s, spec.parameters[i].key, format_number(values.at(i)),
                   origin_of(spec.parameters[i].mark));
  }
  for (const std::string& overlay : spec.command_line_overlays) apply_overlay(s, overlay);
  for (const std::string& a : spec.command_line_sets) apply_override_string(s, a, "--set");
  validate_scenario(s, spec.file);
  return s;
}

std::vector<MetricId> recorded_metric_ids(const TuneSpec& spec) {
  std::vector<MetricId> out;
  for (const ObjectiveTerm& t : spec.objective) out.push_back(t.metric);
  for (const MetricLimit& l : spec.limits) {
    if (std::find(out.begin(), out.end(), l.metric) == out.end()) out.push_back(l.metric);
  }
  return out;
}

std::vector<std::string> recorded_metrics(const TuneSpec& spec) {
  std::vector<std::string> out;
  for (const MetricId id : recorded_metric_ids(spec)) out.push_back(metric(id).name);
  out.push_back("runs_not_completed");
  return out;
}

std::string overlay_yaml(const TuneSpec& spec, const std::vector<double>& values) {
  const Scenario s = tune_scenario(spec, spec.scenarios.at(0), spec.seeds.at(0), values);
  std::vector<std::string> keys;
  for (const TuneSpec::Fixed& f : spec.set) keys.push_back(f.key);
  for (const TuneParameter& p : spec.parameters) keys.push_back(p.key);
  // top-level keys first, then each section with its keys in the order given
  std::string out;
  std::vector<std::string> sections;
  std::map<std::string, std::string> body;
  for (const std::string& k : keys) {
    const std::size_t dot = k.find('.');
    const std::string value = find_key(k)->write(s);
    if (dot == std::string::npos) {
      out += k + ": " + value + "\n";
      continue;
    }
    const std::string section = k.substr(0, dot);
    if (!body.count(section)) sections.push_back(section);
    body[section] += "  " + k.substr(dot + 1) + ": " + value + "\n";
  }
  for (const std::string& section : sections) out += section + ":\n" + body[section];
  return out;
}

}  // namespace ppfc::app
