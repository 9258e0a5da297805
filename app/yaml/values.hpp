#pragma once

// Reading single YAML values with one clear error each: numbers, integers,
// booleans, text, lists and enums, for the scenario, sweep and baselines
// readers.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "yaml/error.hpp"

namespace ppfc::app::detail {

// where a value is being read: for messages and relative file names
struct Site {
  SourceMark mark;       // of the value (or of its key)
  std::string key;       // full key path
  std::string base_dir;  // relative file names resolve against it ("" = working directory)
};

[[noreturn]] void fail(const SourceMark& mark, const std::string& key, const std::string& detail);

// One YAML document from text after scan_text, parsed under a ParseBudget;
// an empty text is a null node. Syntax errors, a runaway parser and a second
// document throw ScenarioError naming file (with line and column if known).
YAML::Node parse_yaml_document(const std::string& text, const std::string& file);

// the node's 1-based position in `file`, or `fallback` when it has none
SourceMark mark_of(const YAML::Node& node, const SourceMark& fallback);

// the site of a list item: key[i] at the item's position
Site item_site(const Site& list, const YAML::Node& item, std::size_t i);

// "'hexagon'", "the string '1.5'", "a list", "a map", "nothing"
std::string describe(const YAML::Node& node);

// refuses explicit tags (!include, !!python/...): a scenario never executes anything
void check_untagged(const YAML::Node& node, const Site& site);

// an interval of accepted numbers, and how it reads in a message
struct Bound {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  std::string expected;  // "a positive number"
  std::string range;     // "> 0"
};
Bound any_number();
Bound positive();
Bound non_negative();
Bound probability();
Bound within(double lo, double hi);

struct IntBound {
  long long lo;
  long long hi;
};

double read_number(const YAML::Node& node, const Site& site, const Bound& bound);
long long read_integer(const YAML::Node& node, const Site& site, const IntBound& bound);
std::uint64_t read_unsigned64(const YAML::Node& node, const Site& site);
bool read_bool(const YAML::Node& node, const Site& site);
std::string read_string(const YAML::Node& node, const Site& site);
// a list of exactly n items
std::vector<YAML::Node> read_list(const YAML::Node& node, const Site& site, std::size_t n);
// a list of at least one item
std::vector<YAML::Node> read_nonempty_list(const YAML::Node& node, const Site& site);
// one of names
std::string read_choice(const YAML::Node& node, const Site& site,
                        const std::vector<std::string>& names);

// shortest text that reads back to the same double
std::string format_number(double v);
std::string format_numbers(const std::vector<double>& v);  // "[1, 2, 3]"
// a double-quoted YAML string
std::string quote(const std::string& s);
std::string join(const std::vector<std::string>& parts, const std::string& separator);
// the candidate closest to name, or "" when none is close
std::string closest(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace ppfc::app::detail
