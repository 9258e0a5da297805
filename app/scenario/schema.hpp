#pragma once

// The scenario schema: one table of keys (path, type, range, unit,
// description, and how to read and write the value in a Scenario). It drives
// parsing, validation, overrides, the YAML dump and the help listing.
// Internal to ppfc_scenario.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "scenario/scenario.hpp"
#include "scenario/scenario_loader.hpp"
#include "yaml/values.hpp"

namespace ppfc::app::detail {

// one key of the schema
struct Key {
  std::string path;   // "path.line_spacing_mm"
  std::string type;   // "number", "integer", "list of 3 numbers", "enum", "file", ...
  std::string range;  // "> 0", "[0, 1]", "raster | spiral", "" for none
  std::string unit;
  std::string doc;
  // parse, check the type and range, store
  std::function<void(const YAML::Node&, const Site&, Scenario&)> read;
  // the value as YAML text (flow style for lists)
  std::function<std::string(const Scenario&)> write;
  std::function<bool(const Scenario&, const Scenario&)> equal;
  // file-name keys: the stored path (resolved against the scenario's folder)
  std::function<std::string*(Scenario&)> file;
};

// the print region's keys of the path section (schema_region.cpp)
std::vector<Key> region_keys();
// the layers section's keys (schema_region.cpp)
std::vector<Key> layer_keys();

// all keys, in dump order (top-level keys first, then by section)
const std::vector<Key>& schema();
const Key* find_key(const std::string& path);
bool is_section(const std::string& name);
const std::vector<std::string>& section_names();

// where a value lives in a Scenario
template <class T>
struct Field {
  std::function<T&(Scenario&)> ref;
  std::function<const T&(const Scenario&)> get;
};

template <class S, class T>
Field<T> field(S Scenario::*section, T S::*member) {
  return {[=](Scenario& s) -> T& { return (s.*section).*member; },
          [=](const Scenario& s) -> const T& { return (s.*section).*member; }};
}

// a member of a section's base (its geometry's parameters, surface/params.hpp)
template <class S, class B, class T>
Field<T> field(S Scenario::*section, T B::*member) {
  static_assert(std::is_base_of_v<B, S>, "a member of the section or of its base");
  return {[=](Scenario& s) -> T& { return (s.*section).*member; },
          [=](const Scenario& s) -> const T& { return (s.*section).*member; }};
}

template <class T>
Field<T> field(T Scenario::*member) {
  return {[=](Scenario& s) -> T& { return s.*member; },
          [=](const Scenario& s) -> const T& { return s.*member; }};
}

// what a text key may hold
enum class TextRule { name, identifier };

// key makers, one per value type
Key real(std::string path, Field<double> f, Bound bound, std::string unit, std::string doc);
Key integer(std::string path, Field<int> f, IntBound bound, std::string doc);
Key seed_key(std::string path, Field<std::uint64_t> f, std::string doc);
Key flag(std::string path, Field<bool> f, std::string doc);
Key text(std::string path, Field<std::string> f, TextRule rule, std::string doc);
Key file_name(std::string path, Field<std::string> f, std::string doc);

// a list of numbers of any length (one per joint: robot.initial_q)
Key number_list(std::string path, Field<std::vector<double>> f, Bound bound, std::string unit,
                std::string doc);

template <std::size_t N>
Key reals(std::string path, Field<std::array<double, N>> f, Bound bound, std::string unit,
          std::string doc) {
  Key k;
  k.path = std::move(path);
  k.type = "list of " + std::to_string(N) + " numbers";
  k.range = bound.range;
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  k.read = [f, bound](const YAML::Node& node, const Site& site, Scenario& s) {
    const std::vector<YAML::Node> items = read_list(node, site, N);
    std::array<double, N> v{};
    for (std::size_t i = 0; i < N; ++i)
      v[i] = read_number(items[i], item_site(site, items[i], i), bound);
    f.ref(s) = v;
  };
  k.write = [f](const Scenario& s) {
    std::vector<double> v(f.get(s).begin(), f.get(s).end());
    return format_numbers(v);
  };
  k.equal = [f](const Scenario& a, const Scenario& b) { return f.get(a) == f.get(b); };
  return k;
}

// a list of numbers, possibly empty (robot_error.joint_offset_rad)
Key numbers_or_none(std::string path, Field<std::vector<double>> f, Bound bound, std::string unit,
                    std::string doc);
// one number for every joint, or a list of them (elasticity.stiffness_nm_rad)
Key per_joint(std::string path, Field<std::vector<double>> f, Bound bound, std::string unit,
              std::string doc);
// a list of lists of 3 numbers, possibly empty (robot_error.link_offset_mm)
Key vectors(std::string path, Field<std::vector<std::array<double, 3>>> f, Bound bound,
            std::string unit, std::string doc);

// three numbers, one per axis, or one number for all three (patient.tremor_rms_mm)
Key axes(std::string path, Field<std::array<double, 3>> f, Bound bound, std::string unit,
         std::string doc);

template <class E>
Key choice(std::string path, Field<E> f, std::vector<std::pair<std::string, E>> options,
           std::string doc) {
  std::vector<std::string> names;
  for (const auto& option : options) names.push_back(option.first);
  Key k;
  k.path = std::move(path);
  k.type = "enum";
  k.range = join(names, " | ");
  k.doc = std::move(doc);
  k.read = [f, options, names](const YAML::Node& node, const Site& site, Scenario& s) {
    const std::string name = read_choice(node, site, names);
    for (const auto& option : options) {
      if (option.first == name) f.ref(s) = option.second;
    }
  };
  k.write = [f, options](const Scenario& s) {
    for (const auto& option : options) {
      if (option.second == f.get(s)) return option.first;
    }
    return std::string("~");
  };
  k.equal = [f](const Scenario& a, const Scenario& b) { return f.get(a) == f.get(b); };
  return k;
}

}  // namespace ppfc::app::detail
