#include "scenario/overlay.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "scenario/scenario_loader.hpp"
#include "scenario/schema.hpp"
#include "yaml/document.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;
using namespace detail;

namespace detail {

OverlayFile read_overlay(const std::string& file) {
  const YAML::Node root = read_yaml_file(file, "an overlay file");
  const SourceMark top{file, 1, 1};
  OverlayFile out;
  out.base_dir = fs::absolute(file).lexically_normal().parent_path().string();
  if (root.IsNull()) return out;  // only comments: nothing to change
  check_untagged(root, Site{top, "", ""});
  if (!root.IsMap()) {
    fail(mark_of(root, top), "",
         "expected a map of scenario sections at the top level, found " + describe(root));
  }
  // one key at a time, so that a message names the line of the key at fault
  std::map<std::string, SourceMark> seen;
  const auto add = [&](const std::string& key, const YAML::Node& key_node,
                       const YAML::Node& value) {
    const SourceMark mark = mark_of(key_node, top);
    check_untagged(value, Site{mark_of(value, mark), key, out.base_dir});
    if (const auto first = seen.find(key); first != seen.end()) {
      fail(mark, key,
           "expected each key once, found it again (first at line " +
               std::to_string(first->second.line) + ")");
    }
    seen[key] = mark;
    out.keys.push_back({out.entries.size() - 1, key, flow_text(value), mark});
  };
  for (const auto& entry : root) {
    const SourceMark key_mark = mark_of(entry.first, top);
    check_untagged(entry.first, Site{key_mark, "", out.base_dir});
    if (!entry.first.IsScalar()) {
      fail(key_mark, "", "expected a key name, found " + describe(entry.first));
    }
    const std::string& name = entry.first.Scalar();
    out.entries.push_back({name, key_mark, is_section(name)});
    if (is_section(name) && entry.second.IsMap()) {
      for (const auto& item : entry.second) {
        if (!item.first.IsScalar()) {
          fail(mark_of(item.first, key_mark), name,
               "expected a key name, found " + describe(item.first));
        }
        add(name + "." + item.first.Scalar(), item.first, item.second);
      }
    } else if (!(is_section(name) && entry.second.IsNull())) {
      add(name, entry.first, entry.second);
    }
  }
  return out;
}

}  // namespace detail

namespace {

std::string origin_of(const SourceMark& m) {
  return m.file + ":" + std::to_string(m.line) + ":" + std::to_string(m.column);
}

// the file's keys in order: the chosen ones onto scenario, the others onto a
// copy, so that every key meets the same checks
void apply_keys(Scenario& scenario, const OverlayFile& overlay, const std::vector<bool>& chosen) {
  Scenario scratch = scenario;
  for (const OverlayKey& k : overlay.keys) {
    apply_override(chosen[k.entry] ? scenario : scratch, k.path, k.value, origin_of(k.mark),
                   overlay.base_dir);
  }
}

}  // namespace

void apply_overlay(Scenario& scenario, const std::string& file) {
  const OverlayFile overlay = read_overlay(file);
  apply_keys(scenario, overlay, std::vector<bool>(overlay.entries.size(), true));
  validate_scenario(scenario, file);
}

namespace detail {

std::vector<bool> chosen_sections(const OverlayFile& overlay, const std::string& file,
                                  const std::vector<std::string>& sections) {
  if (sections.empty()) return std::vector<bool>(overlay.entries.size(), true);
  for (const std::string& name : sections) {
    if (is_section(name)) continue;
    SourceMark mark{file, 0, 0};
    for (const OverlayEntry& e : overlay.entries) {
      if (e.name == name) mark = e.mark;
    }
    const std::string hint = closest(name, section_names());
    fail(mark, name,
         "expected a section of the scenario" +
             (hint.empty() ? " (" + join(section_names(), ", ") + ")"
                           : std::string(", did you mean '") + hint + "'?") +
             ", found none of that name");
  }
  std::vector<bool> chosen;
  for (const OverlayEntry& e : overlay.entries) {
    chosen.push_back(e.section &&
                     std::find(sections.begin(), sections.end(), e.name) != sections.end());
  }
  return chosen;
}

}  // namespace detail

void apply_overlay(Scenario& scenario, const std::string& file,
                   const std::vector<std::string>& sections) {
  const OverlayFile overlay = read_overlay(file);
  apply_keys(scenario, overlay, chosen_sections(overlay, file, sections));
  validate_scenario(scenario, file);
}

std::vector<OverlayEntry> overlay_entries(const std::string& file) {
  const OverlayFile overlay = read_overlay(file);
  Scenario scratch;
  apply_keys(scratch, overlay, std::vector<bool>(overlay.entries.size(), true));
  return overlay.entries;
}

}  // namespace ppfc::app
