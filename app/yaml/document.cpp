#include "yaml/document.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/paths.hpp"
#include "yaml/text_scan.hpp"

namespace ppfc::app::detail {

namespace fs = std::filesystem;

std::string read_yaml_text(const std::string& file, const std::string& what) {
  const SourceMark where{file, 0, 0};
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(where, "", "expected " + what + ", found none");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size > kMaxScenarioBytes) {
    fail(where, "",
         "expected " + what + " of at most 1 MiB, found " + std::to_string(size) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(where, "", "expected " + what + ", found one that cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node read_yaml_file(const std::string& file, const std::string& what) {
  return parse_yaml_document(read_yaml_text(file, what), file);
}

std::vector<MapEntry> map_entries(const YAML::Node& map, const Site& site,
                                  const std::vector<std::string>& allowed) {
  check_untagged(map, site);
  if (!map.IsMap()) fail(site.mark, site.key, "expected a map, found " + describe(map));
  std::vector<MapEntry> out;
  std::map<std::string, int> seen;  // name -> line
  for (const auto& entry : map) {
    const SourceMark at = mark_of(entry.first, site.mark);
    check_untagged(entry.first, Site{at, site.key, site.base_dir});
    if (!entry.first.IsScalar())
      fail(at, site.key, "expected a key name, found " + describe(entry.first));
    const std::string name = entry.first.Scalar();
    const std::string full = site.key.empty() ? name : site.key + "." + name;
    if (const auto first = seen.find(name); first != seen.end()) {
      fail(at, full,
           "expected each key once, found it again (first at line " +
               std::to_string(first->second) + ")");
    }
    seen[name] = at.line;
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      const std::string hint = closest(name, allowed);
      fail(at, full,
           hint.empty() ? "unknown key, expected one of " + join(allowed, ", ")
                        : "unknown key, did you mean '" + hint + "'?");
    }
    out.push_back({name, at, entry.second, Site{mark_of(entry.second, at), full, site.base_dir}});
  }
  return out;
}

std::string read_existing_file(const YAML::Node& node, const Site& site, const std::string& what) {
  const fs::path resolved = resolve_path(read_string(node, site), site.base_dir);
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    fail(site.mark, site.key,
         "expected an existing " + what + ", found " + quote(resolved.string()));
  }
  return resolved.string();
}

std::vector<std::string> read_existing_files(const YAML::Node& node, const Site& site,
                                             const std::string& what) {
  check_untagged(node, site);
  if (!node.IsSequence()) {
    fail(site.mark, site.key, "expected a list of " + what + "s, found " + describe(node));
  }
  std::vector<std::string> out;
  for (const YAML::Node& item : node) {
    out.push_back(
        read_existing_file(item, {mark_of(item, site.mark), site.key, site.base_dir}, what));
  }
  return out;
}

std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

}  // namespace ppfc::app::detail
