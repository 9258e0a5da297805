#include "scenario/overlay.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "scenario/scenario_loader.hpp"
#include "scenario/schema.hpp"
#include "yaml/text_scan.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using namespace detail;

std::string origin_of(const SourceMark& m) {
  return m.file + ":" + std::to_string(m.line) + ":" + std::to_string(m.column);
}

std::string yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

}  // namespace

void apply_overlay(Scenario& scenario, const std::string& file) {
  const SourceMark where{file, 0, 0};
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(where, "", "expected an overlay file, found none");
  if (fs::file_size(file, ec) > kMaxScenarioBytes) {
    fail(where, "", "expected an overlay of at most 1 MiB, found a larger file");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const YAML::Node root = parse_yaml_document(text.str(), file);
  const SourceMark top{file, 1, 1};
  if (root.IsNull()) return;  // only comments: nothing to change
  check_untagged(root, Site{top, "", ""});
  if (!root.IsMap()) {
    fail(mark_of(root, top), "",
         "expected a map of scenario sections at the top level, found " + describe(root));
  }
  const std::string base_dir = fs::absolute(file).lexically_normal().parent_path().string();
  // one key at a time, so that a message names the line of the key at fault
  std::map<std::string, SourceMark> seen;
  const auto apply = [&](const std::string& key, const YAML::Node& key_node,
                         const YAML::Node& value) {
    const SourceMark mark = mark_of(key_node, top);
    if (const auto first = seen.find(key); first != seen.end()) {
      fail(mark, key,
           "expected each key once, found it again (first at line " +
               std::to_string(first->second.line) + ")");
    }
    seen[key] = mark;
    apply_override(scenario, key, yaml_text(value), origin_of(mark_of(key_node, top)), base_dir);
  };
  for (const auto& entry : root) {
    const SourceMark key_mark = mark_of(entry.first, top);
    check_untagged(entry.first, Site{key_mark, "", base_dir});
    if (!entry.first.IsScalar()) {
      fail(key_mark, "", "expected a key name, found " + describe(entry.first));
    }
    const std::string& name = entry.first.Scalar();
    if (is_section(name) && entry.second.IsMap()) {
      for (const auto& item : entry.second) {
        if (!item.first.IsScalar()) {
          fail(mark_of(item.first, key_mark), name,
               "expected a key name, found " + describe(item.first));
        }
        apply(name + "." + item.first.Scalar(), item.first, item.second);
      }
    } else if (!(is_section(name) && entry.second.IsNull())) {
      apply(name, entry.first, entry.second);
    }
  }
  validate_scenario(scenario, file);
}

}  // namespace ppfc::app
