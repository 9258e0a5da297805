#include "scenario/sweep_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "common/hash.hpp"
#include "common/random.hpp"
#include "scenario/metric_limits.hpp"
#include "scenario/overlay.hpp"
#include "yaml/document.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using namespace detail;

constexpr int kMaxTrials = 1000000;
constexpr int kDryRunTrials = 8;

// the fields of one parameter's distribution, read with their sites
class DistributionFields {
 public:
  DistributionFields(const YAML::Node& node, const Site& site) : site_(site) {
    for (const MapEntry& e :
         map_entries(node, site, {"distribution", "min", "max", "mean", "std", "values"}))
      f_.emplace(e.name, e.value);
    if (!f_.count("distribution")) {
      fail(site.mark, site.key,
           "expected a 'distribution' (uniform, normal, integer, choice, ball)");
    }
    kind_ = read_choice(f_["distribution"], at("distribution"),
                        {"uniform", "normal", "integer", "choice", "ball"});
  }
  const std::string& kind() const { return kind_; }
  bool has(const std::string& name) const { return f_.count(name) != 0; }
  Site at(const std::string& name) {
    return Site{mark_of(f_[name], site_.mark), site_.key + "." + name, site_.base_dir};
  }
  // only these fields besides the distribution's name
  void allow(const std::vector<std::string>& names) {
    for (const auto& [name, value] : f_) {
      if (name == "distribution") continue;
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        fail(mark_of(value, site_.mark), site_.key + "." + name,
             "not a field of a " + kind_ + " distribution (" + join(names, ", ") + ")");
      }
    }
  }
  double number(const std::string& name, const Bound& bound) {
    if (!has(name))
      fail(site_.mark, site_.key, "a " + kind_ + " distribution needs '" + name + "'");
    return read_number(f_[name], at(name), bound);
  }
  const YAML::Node& node(const std::string& name) { return f_[name]; }
  const Site& site() const { return site_; }

 private:
  Site site_;
  std::map<std::string, YAML::Node> f_;
  std::string kind_;
};

// max at least min, naming max
void require_ordered(DistributionFields& f, const SweepParameter& p) {
  if (p.max < p.min) fail(f.at("max").mark, f.site().key + ".max", "expected at least min");
}

void read_values(DistributionFields& f, SweepParameter& p) {
  if (!f.has("values")) fail(f.site().mark, f.site().key, "a choice distribution needs 'values'");
  const Site values_site = f.at("values");
  const YAML::Node& values = f.node("values");
  check_untagged(values, values_site);
  if (!values.IsSequence() || values.size() == 0) {
    fail(values_site.mark, values_site.key,
         "expected a non-empty list of values, found " + describe(values));
  }
  for (const YAML::Node& v : values) {
    check_named_file(p.key, v,
                     {mark_of(v, values_site.mark), values_site.key, values_site.base_dir});
    p.values.push_back(flow_text(v));
  }
}

SweepParameter read_parameter(const std::string& key, const YAML::Node& node, const Site& site) {
  SweepParameter p;
  p.key = key;
  p.mark = site.mark;
  DistributionFields f(node, site);
  const std::string& kind = f.kind();
  if (kind == "uniform" || kind == "integer") {
    f.allow({"min", "max"});
    p.kind = kind == "uniform" ? SweepParameter::Kind::uniform : SweepParameter::Kind::integer;
    p.min = f.number("min", any_number());
    p.max = f.number("max", any_number());
    require_ordered(f, p);
    if (p.kind == SweepParameter::Kind::integer &&
        (p.min != std::floor(p.min) || p.max != std::floor(p.max))) {
      fail(site.mark, site.key, "an integer distribution needs whole min and max");
    }
  } else if (kind == "normal") {
    f.allow({"mean", "std"});
    p.kind = SweepParameter::Kind::normal;
    p.mean = f.number("mean", any_number());
    p.std = f.number("std", non_negative());
  } else if (kind == "ball") {
    f.allow({"min", "max"});
    p.kind = SweepParameter::Kind::ball;
    p.max = f.number("max", non_negative());
    p.min = f.has("min") ? f.number("min", non_negative()) : 0.0;
    require_ordered(f, p);
  } else {
    f.allow({"values"});
    p.kind = SweepParameter::Kind::choice;
    read_values(f, p);
  }
  return p;
}

// limits: each a numeric metric's {max: X} and/or {min: X}
std::vector<MetricLimit> read_limits(const YAML::Node& node, const Site& site) {
  std::vector<MetricLimit> out;
  if (node.IsNull()) return out;
  for (const MapEntry& l : map_entries(node, site, {})) {
    const MetricId metric = read_metric_name(l.name, {l.key_mark, l.site.key, site.base_dir});
    out.push_back(read_limit(metric, l.value, l.site));
  }
  return out;
}

bool is_ball(const SweepParameter& p) { return p.kind == SweepParameter::Kind::ball; }

}  // namespace

std::vector<std::string> parameter_columns(const SweepSpec& spec) {
  std::vector<std::string> out;
  for (const SweepParameter& p : spec.parameters) {
    if (is_ball(p)) {
      for (int i = 0; i < 3; ++i) out.push_back(p.key + "[" + std::to_string(i) + "]");
    } else {
      out.push_back(p.key);
    }
  }
  return out;
}

namespace {

// one parameter's value for a trial, as YAML text, and its trials.csv cells
std::string draw_value(const SweepParameter& p, Random& random, std::vector<std::string>& cells) {
  switch (p.kind) {
    case SweepParameter::Kind::uniform:
      cells.push_back(format_number(random.uniform(p.min, p.max)));
      return cells.back();
    case SweepParameter::Kind::normal:
      cells.push_back(format_number(p.mean + p.std * random.normal()));
      return cells.back();
    case SweepParameter::Kind::integer: {
      const double span = p.max - p.min + 1.0;
      cells.push_back(format_number(std::min(p.max, p.min + std::floor(random.uniform() * span))));
      return cells.back();
    }
    case SweepParameter::Kind::choice: {
      const std::size_t i = std::min(p.values.size() - 1,
                                     static_cast<std::size_t>(random.uniform() * p.values.size()));
      cells.push_back(p.values[i]);
      return cells.back();
    }
    case SweepParameter::Kind::ball:
      break;
  }
  // a uniform direction (normalised Gaussian) and a uniform length
  double v[3];
  double norm = 0.0;
  do {
    norm = 0.0;
    for (double& c : v) {
      c = random.normal();
      norm += c * c;
    }
  } while (norm < 1e-24);
  const double length = random.uniform(p.min, p.max) / std::sqrt(norm);
  std::vector<double> x(3);
  for (int i = 0; i < 3; ++i) {
    x[i] = v[i] * length;
    cells.push_back(format_number(x[i]));
  }
  return format_numbers(x);
}

}  // namespace

TrialDraw draw_trial(const SweepSpec& spec, int trial) {
  TrialDraw d;
  d.trial = trial;
  d.seed = derive_seed(spec.seed, static_cast<std::uint64_t>(trial));
  if (spec.trial_seeds == TrialSeeds::per_trial) d.scenario_seed = derive_seed(d.seed, 0);
  d.assignments = spec.set;
  Random random(d.seed);
  for (const SweepParameter& p : spec.parameters) {
    d.assignments.push_back(p.key + "=" + draw_value(p, random, d.cells));
  }
  d.columns = parameter_columns(spec);
  return d;
}

// the base scenario with the overlays laid over it
Scenario base_scenario(const SweepSpec& spec) {
  Scenario s = load_scenario(spec.base);
  for (const std::string& overlay : spec.overlays) apply_overlay(s, overlay);
  return s;
}

Scenario trial_scenario(const SweepSpec& spec, const TrialDraw& draw) {
  Scenario s = base_scenario(spec);
  if (draw.scenario_seed) s.seed = *draw.scenario_seed;
  const std::string where = spec.file;
  // file values of set: and of the draws resolve against the sweep file's folder
  const std::string dir = fs::path(spec.file).parent_path().string();
  for (std::size_t i = 0; i < draw.assignments.size(); ++i) {
    // name the line of the parameter (or of set) in the sweep file
    std::string origin = where;
    const std::size_t fixed = spec.set.size();
    if (i >= fixed) {
      const SourceMark& m = spec.parameters[i - fixed].mark;
      origin = m.file + ":" + std::to_string(m.line) + ":" + std::to_string(m.column);
    }
    apply_override_string(s, draw.assignments[i],
                          origin + " (trial " + std::to_string(draw.trial) + ")", dir);
  }
  // the command line's, after the file's
  for (const std::string& overlay : spec.command_line_overlays) apply_overlay(s, overlay);
  for (const std::string& a : spec.command_line_sets) apply_override_string(s, a, "--set");
  validate_scenario(s, where + " (trial " + std::to_string(draw.trial) + ")");
  return s;
}

namespace {

// one top-level entry of a sweep file into spec
void read_entry(SweepSpec& spec, const MapEntry& e, const std::string& dir) {
  const YAML::Node& value = e.value;
  const Site& site = e.site;
  if (e.name == "name") {
    spec.name = read_string(value, site);
  } else if (e.name == "base") {
    spec.base = read_existing_file(value, site, "scenario file");
  } else if (e.name == "overlays") {
    spec.overlays = read_existing_files(value, site, "overlay file");
  } else if (e.name == "seed") {
    spec.seed = read_unsigned64(value, site);
  } else if (e.name == "trials") {
    spec.trials = static_cast<int>(read_integer(value, site, {1, kMaxTrials}));
  } else if (e.name == "set" && !value.IsNull()) {
    for (const MapEntry& v : map_entries(value, site, {})) {
      check_untagged(v.value, {v.site.mark, v.name, dir});
      check_named_file(v.name, v.value, {v.site.mark, "set." + v.name, dir});
      spec.set.push_back(v.name + "=" + flow_text(v.value));
    }
  } else if (e.name == "parameters" && !value.IsNull()) {
    for (const MapEntry& p : map_entries(value, site, {}))
      spec.parameters.push_back(read_parameter(p.name, p.value, p.site));
  } else if (e.name == "limits") {
    spec.limits = read_limits(value, site);
  }
}

// the base itself, a dry run of the first draws and every value of a choice
// (which those draws may have missed): errors name the sweep file
void dry_run(const SweepSpec& spec, const std::string& dir) {
  const Scenario base = base_scenario(spec);
  for (int t = 0; t < std::min(spec.trials, kDryRunTrials); ++t)
    trial_scenario(spec, draw_trial(spec, t));
  for (const SweepParameter& p : spec.parameters) {
    if (p.kind != SweepParameter::Kind::choice) continue;
    const std::string origin =
        p.mark.file + ":" + std::to_string(p.mark.line) + ":" + std::to_string(p.mark.column);
    for (const std::string& v : p.values) {
      Scenario s = base;
      apply_override_string(s, p.key + "=" + v, origin, dir);
    }
  }
}

}  // namespace

namespace {

// trial_seeds: read, or implied (per_trial, unless set: gives a seed), and
// checked against a seed in set: or among the parameters
void read_trial_seeds(SweepSpec& spec, const MapEntry* given) {
  const auto set_seed = std::find_if(spec.set.begin(), spec.set.end(),
                                     [](const std::string& a) { return a.rfind("seed=", 0) == 0; });
  const bool drawn = std::any_of(spec.parameters.begin(), spec.parameters.end(),
                                 [](const SweepParameter& p) { return p.key == "seed"; });
  if (!given) {
    spec.trial_seeds = set_seed != spec.set.end() ? TrialSeeds::common : TrialSeeds::per_trial;
    return;
  }
  spec.trial_seeds = read_choice(given->value, given->site, {"per_trial", "common"}) == "common"
                         ? TrialSeeds::common
                         : TrialSeeds::per_trial;
  if (spec.trial_seeds == TrialSeeds::common && drawn) {
    fail(given->key_mark, "trial_seeds",
         "common keeps the base scenario's seed for every trial, but 'seed' is drawn per trial "
         "(parameters); say trial_seeds: per_trial");
  }
  if (spec.trial_seeds == TrialSeeds::per_trial && set_seed != spec.set.end()) {
    fail(given->key_mark, "trial_seeds",
         "per_trial gives each trial a seed of its own, but set: gives every trial seed " +
             set_seed->substr(5) + "; say trial_seeds: common");
  }
}

}  // namespace

SweepSpec load_sweep(const std::string& file) {
  const std::string text = read_yaml_text(file, "a sweep file");
  const YAML::Node root = parse_yaml_document(text, file);
  SweepSpec spec;
  spec.file = fs::absolute(file).lexically_normal().string();
  spec.spec_hash = fnv1a_hex(text);
  spec.name = fs::path(file).stem().string();
  const std::string dir = fs::path(spec.file).parent_path().string();
  Site top;
  top.mark = SourceMark{file, 1, 1};
  top.base_dir = dir;
  if (!root.IsMap())
    fail(top.mark, "",
         "expected a map with base, seed, trials, set, parameters, found " + describe(root));
  const std::vector<MapEntry> entries = map_entries(
      root, top,
      {"name", "base", "overlays", "seed", "trials", "set", "parameters", "limits", "trial_seeds"});
  const MapEntry* trial_seeds = nullptr;
  for (const MapEntry& e : entries) {
    if (e.name == "trial_seeds") trial_seeds = &e;
    read_entry(spec, e, dir);
  }
  read_trial_seeds(spec, trial_seeds);
  if (spec.base.empty())
    fail(top.mark, "base", "expected the base scenario file ('base: ../nominal.yaml')");
  dry_run(spec, dir);
  return spec;
}

}  // namespace ppfc::app
