#include "scenario/scenario_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/paths.hpp"
#include "scenario/checks.hpp"
#include "scenario/overlay.hpp"
#include "scenario/schema.hpp"
#include "yaml/text_scan.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using namespace detail;

// a scenario being read, and where each key was set
struct Reader {
  Scenario scenario;
  Origins origins;
  int order = 0;

  void set(const Key& key, const YAML::Node& value, const Site& site) {
    key.read(value, site, scenario);
    origins[key.path] = {site.mark, ++order};
  }
};

std::string leaf(const std::string& path) { return path.substr(path.find('.') + 1); }

// the keys a map at prefix may hold ("" is the top level)
std::vector<std::string> keys_under(const std::string& prefix) {
  std::vector<std::string> out;
  if (prefix.empty()) {
    for (const Key& k : schema()) {
      if (k.path.find('.') == std::string::npos) out.push_back(k.path);
    }
    for (const std::string& s : section_names()) out.push_back(s);
    return out;
  }
  for (const Key& k : schema()) {
    if (k.path.rfind(prefix + ".", 0) == 0) out.push_back(leaf(k.path));
  }
  return out;
}

// names the key, and suggests the closest known one
[[noreturn]] void unknown_key(const SourceMark& mark, const std::string& prefix,
                              const std::string& name) {
  const std::string full = prefix.empty() ? name : prefix + "." + name;
  const std::vector<std::string> known = keys_under(prefix);
  std::string hint = closest(name, known);
  // the right key in the wrong section
  for (const Key& k : schema()) {
    if (hint.empty() && k.path.find('.') != std::string::npos && leaf(k.path) == name)
      hint = k.path;
  }
  if (!hint.empty()) fail(mark, full, "unknown key, did you mean '" + hint + "'?");
  fail(mark, full, "unknown key, expected one of " + join(known, ", "));
}

// the entries of one map: each key a plain name, given once, and known
void read_map(Reader& r, const YAML::Node& map, const std::string& prefix, const Site& site) {
  std::map<std::string, SourceMark> seen;
  for (const auto& entry : map) {
    const YAML::Node key_node = entry.first;
    const YAML::Node value = entry.second;
    const SourceMark key_mark = mark_of(key_node, site.mark);
    const Site key_site{key_mark, prefix, site.base_dir};
    check_untagged(key_node, key_site);
    if (!key_node.IsScalar()) {
      fail(key_mark, prefix, "expected a key name, found " + describe(key_node));
    }
    const std::string& name = key_node.Scalar();
    const std::string full = prefix.empty() ? name : prefix + "." + name;
    if (const auto first = seen.find(name); first != seen.end()) {
      fail(key_mark, full,
           "expected each key once, found it again (first at line " +
               std::to_string(first->second.line) + ", column " +
               std::to_string(first->second.column) + ")");
    }
    seen[name] = key_mark;

    const Site value_site{mark_of(value, key_mark), full, site.base_dir};
    if (prefix.empty() && is_section(name)) {
      if (value.IsNull()) continue;  // a section with every key commented out
      check_untagged(value, value_site);
      if (!value.IsMap()) {
        fail(value_site.mark, full,
             "expected a map of " + name + " settings, found " + describe(value));
      }
      read_map(r, value, name, value_site);
    } else if (const Key* key = find_key(full)) {
      r.set(*key, value, value_site);
    } else {
      unknown_key(key_mark, prefix, name);
    }
  }
}

// an output-safe name from a file's stem
std::string default_name(const std::string& source_file) {
  std::string name = fs::path(source_file).stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  }
  while (!name.empty() && (name[0] == '.' || name[0] == '-')) name.erase(0, 1);
  if (name.size() > 64) name.resize(64);
  return name.empty() ? "unnamed" : name;
}

// sets key_path (a key or a whole section) from a YAML value; errors name
// the origin, without positions inside the value
void apply_value(Reader& r, const std::string& key_path, const std::string& yaml_value,
                 const SourceMark& origin, const std::string& base_dir) {
  try {
    YAML::Node value;
    try {
      value = parse_yaml_document(yaml_value, origin.file);
    } catch (const ScenarioError& e) {
      fail(origin, key_path,
           "expected a YAML value, found " + quote(yaml_value) + " (" + e.detail() + ")");
    }
    const Site site{origin, key_path, base_dir};
    if (is_section(key_path)) {
      check_untagged(value, site);
      if (!value.IsMap()) {
        fail(origin, key_path,
             "expected a map of " + key_path + " settings, found " + describe(value));
      }
      read_map(r, value, key_path, site);
    } else if (const Key* key = find_key(key_path)) {
      r.set(*key, value, site);
    } else {
      std::vector<std::string> known = section_names();
      for (const Key& k : schema()) known.push_back(k.path);
      const std::string hint = closest(key_path, known);
      if (!hint.empty()) fail(origin, key_path, "unknown key, did you mean '" + hint + "'?");
      unknown_key(origin, "", key_path);
    }
  } catch (const ScenarioError& e) {
    throw ScenarioError(origin, e.key().empty() ? key_path : e.key(), e.detail());
  }
}

void apply_assignment(Reader& r, const std::string& assignment, const SourceMark& origin,
                      const std::string& base_dir) {
  const std::size_t eq = assignment.find('=');
  std::string key = assignment.substr(0, eq);
  while (!key.empty() && key.back() == ' ') key.pop_back();
  while (!key.empty() && key.front() == ' ') key.erase(0, 1);
  if (eq == std::string::npos || key.empty()) {
    fail(origin, "", "expected key.path=value, found " + quote(assignment));
  }
  apply_value(r, key, assignment.substr(eq + 1), origin, base_dir);
}

// the file's keys into r, then the defaults that depend on the file: the
// name from its stem, relative paths from its folder
void read_text(Reader& r, const std::string& text, const std::string& display,
               const std::string& source_file, const std::string& base_dir) {
  const YAML::Node root = parse_yaml_document(text, display);
  const SourceMark top{display, 1, 1};
  if (root.IsNull()) {
    fail(top, "", "expected a map of scenario sections, found an empty document");
  }
  check_untagged(root, Site{top, "", base_dir});
  if (!root.IsMap()) {
    fail(mark_of(root, top), "",
         "expected a map of scenario sections at the top level, found " + describe(root));
  }
  read_map(r, root, "", Site{top, "", base_dir});

  if (!r.origins.count("name")) r.scenario.name = default_name(source_file);
  for (const Key& k : schema()) {
    if (!k.file || r.origins.count(k.path)) continue;
    std::string& path = *k.file(r.scenario);
    if (!path.empty() && fs::path(path).is_relative()) {
      path = (fs::path(base_dir) / path).lexically_normal().string();
    }
  }
  r.scenario.source_file = source_file;
}

// the whole load: file, default name and paths, overrides, checks
Scenario load_text(const std::string& text, const std::string& display,
                   const std::string& source_file, const std::string& base_dir,
                   const std::vector<std::string>& overrides) {
  Reader r;
  read_text(r, text, display, source_file, base_dir);
  const std::string cwd = fs::current_path().string();
  for (const std::string& o : overrides) apply_assignment(r, o, {"--set", 0, 0}, cwd);
  check_scenario(r.scenario, r.origins, {display, 0, 0});
  return r.scenario;
}

// a scenario file's text, refused when it is missing, no regular file,
// unreadable or over 1 MiB
std::string scenario_text(const std::string& file) {
  const SourceMark where{file, 0, 0};
  std::error_code ec;
  if (!fs::exists(file, ec)) fail(where, "", "expected a scenario file, found no such file");
  if (!fs::is_regular_file(file, ec)) {
    fail(where, "",
         std::string("expected a scenario file, found ") +
             (fs::is_directory(file, ec) ? "a directory" : "no regular file"));
  }
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size > kMaxScenarioBytes) {
    fail(where, "",
         "expected a scenario of at most 1 MiB, found " + std::to_string(size) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf())) {
    // rdbuf of an empty file sets failbit: that is an empty document, not an error
    if (!in.is_open()) fail(where, "", "expected a readable scenario file, found no permission");
  }
  return text.str();
}

}  // namespace

Scenario load_scenario(const std::string& file, const std::vector<std::string>& overrides) {
  const fs::path absolute = fs::absolute(file).lexically_normal();
  return load_text(scenario_text(file), file, absolute.string(), absolute.parent_path().string(),
                   overrides);
}

Scenario compose_layers(const std::string& file, const std::vector<ScenarioLayer>& layers) {
  Reader r;
  const fs::path absolute = fs::absolute(file).lexically_normal();
  read_text(r, scenario_text(file), file, absolute.string(), absolute.parent_path().string());
  check_scenario(r.scenario, r.origins, {file, 0, 0});
  const std::string cwd = fs::current_path().string();
  for (const ScenarioLayer& layer : layers) {
    if (layer.file.empty()) {
      for (const std::string& a : layer.sets) apply_assignment(r, a, {layer.origin, 0, 0}, cwd);
      check_scenario(r.scenario, r.origins, {layer.origin, 0, 0});
      continue;
    }
    // the chosen sections onto the scenario, the rest onto a copy: every key meets the checks
    const OverlayFile overlay = read_overlay(layer.file);
    const std::vector<bool> chosen = chosen_sections(overlay, layer.file, layer.sections);
    Scenario scratch = r.scenario;
    for (const OverlayKey& k : overlay.keys) {
      if (chosen[k.entry]) {
        apply_value(r, k.path, k.value, k.mark, overlay.base_dir);
      } else {
        apply_override(
            scratch, k.path, k.value,
            k.mark.file + ":" + std::to_string(k.mark.line) + ":" + std::to_string(k.mark.column),
            overlay.base_dir);
      }
    }
    check_scenario(r.scenario, r.origins, {layer.file, 0, 0});
  }
  return r.scenario;
}

Scenario compose_scenario(const std::string& file, const std::vector<std::string>& overlays,
                          const std::vector<std::string>& sets) {
  std::vector<ScenarioLayer> layers;
  for (const std::string& o : overlays) layers.push_back({o, {}, {}, o});
  layers.push_back({"", {}, sets, "--set"});
  return compose_layers(file, layers);
}

Scenario load_scenario_string(const std::string& yaml, const std::string& source_name,
                              const std::vector<std::string>& overrides) {
  const std::string display = source_name.empty() ? "<string>" : source_name;
  const fs::path absolute = fs::absolute(display).lexically_normal();
  return load_text(yaml, display, absolute.string(), absolute.parent_path().string(), overrides);
}

void apply_override(Scenario& scenario, const std::string& key_path, const std::string& yaml_value,
                    const std::string& origin, const std::string& base_dir) {
  Reader r{scenario, {}, 0};
  apply_value(r, key_path, yaml_value, {origin, 0, 0},
              base_dir.empty() ? fs::current_path().string() : base_dir);
  scenario = std::move(r.scenario);
}

void apply_override_string(Scenario& scenario, const std::string& assignment,
                           const std::string& origin, const std::string& base_dir) {
  Reader r{scenario, {}, 0};
  apply_assignment(r, assignment, {origin, 0, 0},
                   base_dir.empty() ? fs::current_path().string() : base_dir);
  scenario = std::move(r.scenario);
}

void check_named_file(const std::string& key, const YAML::Node& value, const Site& site) {
  const Key* k = find_key(key);
  if (!k || !k->file || !value.IsScalar() || value.Scalar().empty()) return;
  const fs::path file = resolve_path(value.Scalar(), site.base_dir);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    fail(site.mark, site.key, "expected an existing file, found " + quote(file.string()));
  }
}

void validate_scenario(const Scenario& scenario, const std::string& origin) {
  check_scenario(scenario, {}, {origin, 0, 0});
}

}  // namespace ppfc::app
