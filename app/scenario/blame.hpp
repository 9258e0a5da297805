#pragma once

// What the scenario's checks between keys share (checks.cpp,
// checks_elastic.cpp): the key a failed rule blames, and the messages of
// ordered pairs. Internal to ppfc_scenario.

#include <initializer_list>
#include <string>

#include "scenario/checks.hpp"
#include "scenario/schema.hpp"
#include "yaml/values.hpp"

namespace ppfc::app::detail {

// a number, short, for messages
std::string num(double v);

// decides which key a failed rule names, and where
class Blame {
 public:
  Blame(const Scenario& s, const Origins& origins, const SourceMark& fallback)
      : s_(s), origins_(origins), fallback_(fallback) {}

  bool was_set(const std::string& key) const { return origins_.count(key) != 0; }

  // the key set last among keys (the first when none was set)
  std::string pick(std::initializer_list<std::string> keys) const {
    std::string best = *keys.begin();
    int best_order = -1;
    for (const std::string& key : keys) {
      const auto it = origins_.find(key);
      if (it != origins_.end() && it->second.order > best_order) {
        best = key;
        best_order = it->second.order;
      }
    }
    return best;
  }

  // where key was set, else where near was set, else the fallback
  SourceMark where(const std::string& key, const std::string& near = "") const {
    auto it = origins_.find(key);
    if (it == origins_.end() && !near.empty()) it = origins_.find(near);
    return it == origins_.end() ? fallback_ : it->second.mark;
  }

  // key 'k': expected <expected>, found <its value>
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
    fail_found(key, expected, find_key(key)->write(s_));
  }

  [[noreturn]] void fail_found(const std::string& key, const std::string& expected,
                               const std::string& found, const std::string& near = "") const {
    detail::fail(where(key, near), key, "expected " + expected + ", found " + found);
  }

 private:
  const Scenario& s_;
  const Origins& origins_;
  SourceMark fallback_;
};

// a < b (strict) or a <= b; the message names the other key and its value
void require_order(const Blame& blame, const std::string& a, double va, const std::string& b,
                   double vb, bool strict, const std::string& why);

// series-elastic joints (checks_elastic.cpp)
void check_elasticity(const Blame& blame, const Scenario& s);

// the print region, its infill and G-code (checks_region.cpp)
void check_region(const Blame& blame, const Scenario& s);

// key names an existing regular file (what: "URDF file")
void require_file(const Blame& blame, const std::string& key, const std::string& path,
                  const std::string& what);

}  // namespace ppfc::app::detail
