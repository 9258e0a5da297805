// The key makers of the schema: how each value type is read, written and
// compared.

#include <cctype>
#include <filesystem>

#include "common/paths.hpp"
#include "scenario/schema.hpp"

namespace ppfc::app::detail {

namespace {

namespace fs = std::filesystem;

template <class T>
std::function<bool(const Scenario&, const Scenario&)> equal_by(Field<T> f) {
  return [f](const Scenario& a, const Scenario& b) { return f.get(a) == f.get(b); };
}

Key make_key(std::string path, std::string type, std::string range, std::string unit,
             std::string doc) {
  Key k;
  k.path = std::move(path);
  k.type = std::move(type);
  k.range = std::move(range);
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  return k;
}

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
}

// names end up in output folder names: no separators, no leading dot
bool valid_name(const std::string& s) {
  if (s.empty() || s.size() > 64 || s[0] == '.' || s[0] == '-') return false;
  for (char c : s) {
    if (!is_name_char(c)) return false;
  }
  return true;
}

bool valid_identifier(const std::string& s) {
  if (s.empty() || s.size() > 128) return false;
  for (char c : s) {
    if (static_cast<unsigned char>(c) <= 0x20 || c == 0x7f) return false;
  }
  return true;
}

}  // namespace

Key real(std::string path, Field<double> f, Bound bound, std::string unit, std::string doc) {
  Key k = make_key(std::move(path), "number", bound.range, std::move(unit), std::move(doc));
  k.read = [f, bound](const YAML::Node& node, const Site& site, Scenario& s) {
    f.ref(s) = read_number(node, site, bound);
  };
  k.write = [f](const Scenario& s) { return format_number(f.get(s)); };
  k.equal = equal_by(f);
  return k;
}

Key integer(std::string path, Field<int> f, IntBound bound, std::string doc) {
  const std::string range = "[" + std::to_string(bound.lo) + ", " + std::to_string(bound.hi) + "]";
  Key k = make_key(std::move(path), "integer", range, "", std::move(doc));
  k.read = [f, bound](const YAML::Node& node, const Site& site, Scenario& s) {
    f.ref(s) = static_cast<int>(read_integer(node, site, bound));
  };
  k.write = [f](const Scenario& s) { return std::to_string(f.get(s)); };
  k.equal = equal_by(f);
  return k;
}

Key seed_key(std::string path, Field<std::uint64_t> f, std::string doc) {
  Key k = make_key(std::move(path), "integer", "[0, 2^64 - 1]", "", std::move(doc));
  k.read = [f](const YAML::Node& node, const Site& site, Scenario& s) {
    f.ref(s) = read_unsigned64(node, site);
  };
  k.write = [f](const Scenario& s) { return std::to_string(f.get(s)); };
  k.equal = equal_by(f);
  return k;
}

Key flag(std::string path, Field<bool> f, std::string doc) {
  Key k = make_key(std::move(path), "bool", "true | false", "", std::move(doc));
  k.read = [f](const YAML::Node& node, const Site& site, Scenario& s) {
    f.ref(s) = read_bool(node, site);
  };
  k.write = [f](const Scenario& s) { return std::string(f.get(s) ? "true" : "false"); };
  k.equal = equal_by(f);
  return k;
}

Key text(std::string path, Field<std::string> f, TextRule rule, std::string doc) {
  const bool is_name = rule == TextRule::name;
  Key k = make_key(std::move(path), "string", is_name ? "[A-Za-z0-9_.-]+" : "no spaces", "",
                   std::move(doc));
  k.read = [f, is_name](const YAML::Node& node, const Site& site, Scenario& s) {
    const std::string v = read_string(node, site);
    if (is_name && !valid_name(v)) {
      fail(site.mark, site.key,
           "expected a name of letters, digits, '_', '-' and '.' (at most 64, not starting "
           "with '.' or '-'), found " +
               describe(node));
    }
    if (!is_name && !valid_identifier(v)) {
      fail(site.mark, site.key, "expected a name without spaces, found " + describe(node));
    }
    f.ref(s) = v;
  };
  k.write = [f](const Scenario& s) { return quote(f.get(s)); };
  k.equal = equal_by(f);
  return k;
}

Key file_name(std::string path, Field<std::string> f, std::string doc) {
  Key k =
      make_key(std::move(path), "file", "relative to the scenario's folder", "", std::move(doc));
  k.read = [f](const YAML::Node& node, const Site& site, Scenario& s) {
    const std::string v = read_string(node, site);
    if (v.size() > 4096) fail(site.mark, site.key, "expected a file name, found " + describe(node));
    // stored resolved, so that the scenario means the same from anywhere
    if (v.empty()) {
      f.ref(s).clear();
      return;
    }
    f.ref(s) = resolve_path(v, site.base_dir).string();
  };
  k.write = [f](const Scenario& s) { return quote(f.get(s)); };
  k.equal = equal_by(f);
  k.file = [f](Scenario& s) { return &f.ref(s); };
  return k;
}

Key number_list(std::string path, Field<std::vector<double>> f, Bound bound, std::string unit,
                std::string doc) {
  Key k =
      make_key(std::move(path), "list of numbers", bound.range, std::move(unit), std::move(doc));
  k.read = [f, bound](const YAML::Node& node, const Site& site, Scenario& s) {
    const std::vector<YAML::Node> items = read_nonempty_list(node, site);
    std::vector<double> v(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      v[i] = read_number(items[i], item_site(site, items[i], i), bound);
    }
    f.ref(s) = v;
  };
  k.write = [f](const Scenario& s) { return format_numbers(f.get(s)); };
  k.equal = equal_by(f);
  return k;
}

Key axes(std::string path, Field<std::array<double, 3>> f, Bound bound, std::string unit,
         std::string doc) {
  Key k = make_key(std::move(path), "number or list of 3 numbers", bound.range, std::move(unit),
                   std::move(doc));
  k.read = [f, bound](const YAML::Node& node, const Site& site, Scenario& s) {
    if (node.IsScalar()) {
      const double v = read_number(node, site, bound);
      f.ref(s) = {v, v, v};
      return;
    }
    const std::vector<YAML::Node> items = read_list(node, site, 3);
    for (std::size_t i = 0; i < 3; ++i)
      f.ref(s)[i] = read_number(items[i], item_site(site, items[i], i), bound);
  };
  k.write = [f](const Scenario& s) {
    return format_numbers(std::vector<double>(f.get(s).begin(), f.get(s).end()));
  };
  k.equal = equal_by(f);
  return k;
}

namespace {

// the items of a list, none allowed
std::vector<YAML::Node> read_any_list(const YAML::Node& node, const Site& site) {
  if (node.IsSequence() && node.size() == 0) return {};
  return read_nonempty_list(node, site);
}

std::vector<double> read_numbers(const std::vector<YAML::Node>& items, const Site& site,
                                 const Bound& bound) {
  std::vector<double> v(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    v[i] = read_number(items[i], item_site(site, items[i], i), bound);
  }
  return v;
}

}  // namespace

Key numbers_or_none(std::string path, Field<std::vector<double>> f, Bound bound, std::string unit,
                    std::string doc) {
  Key k = make_key(std::move(path), "list of numbers (one per joint, or [] for none)", bound.range,
                   std::move(unit), std::move(doc));
  k.read = [f, bound](const YAML::Node& node, const Site& site, Scenario& s) {
    f.ref(s) = read_numbers(read_any_list(node, site), site, bound);
  };
  k.write = [f](const Scenario& s) { return format_numbers(f.get(s)); };
  k.equal = equal_by(f);
  return k;
}

Key per_joint(std::string path, Field<std::vector<double>> f, Bound bound, std::string unit,
              std::string doc) {
  Key k = make_key(std::move(path), "number or list of numbers (one per joint)", bound.range,
                   std::move(unit), std::move(doc));
  k.read = [f, bound](const YAML::Node& node, const Site& site, Scenario& s) {
    if (node.IsScalar()) {
      f.ref(s) = {read_number(node, site, bound)};
      return;
    }
    f.ref(s) = read_numbers(read_any_list(node, site), site, bound);
  };
  k.write = [f](const Scenario& s) { return format_numbers(f.get(s)); };
  k.equal = equal_by(f);
  return k;
}

Key vectors(std::string path, Field<std::vector<std::array<double, 3>>> f, Bound bound,
            std::string unit, std::string doc) {
  Key k = make_key(std::move(path), "list of lists of 3 numbers (one per joint, or [] for none)",
                   bound.range, std::move(unit), std::move(doc));
  k.read = [f, bound](const YAML::Node& node, const Site& site, Scenario& s) {
    std::vector<std::array<double, 3>> out;
    const std::vector<YAML::Node> rows = read_any_list(node, site);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Site row = item_site(site, rows[i], i);
      const std::vector<YAML::Node> items = read_list(rows[i], row, 3);
      std::array<double, 3> v{};
      for (std::size_t c = 0; c < 3; ++c) {
        v[c] = read_number(items[c], item_site(row, items[c], c), bound);
      }
      out.push_back(v);
    }
    f.ref(s) = out;
  };
  k.write = [f](const Scenario& s) {
    std::string out = "[";
    for (const auto& v : f.get(s)) {
      if (out.size() > 1) out += ", ";
      out += format_numbers(std::vector<double>(v.begin(), v.end()));
    }
    return out + "]";
  };
  k.equal = equal_by(f);
  return k;
}

}  // namespace ppfc::app::detail
