// metrics.json's object, both ways, and a metric's value by its id: all
// generated from the metric list (metrics/metric_fields.hpp).

#include <climits>
#include <limits>
#include <set>

#include "metrics/metric_fields.hpp"
#include "metrics/metrics.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

using nlohmann::json;

json json_value(Outcome o) { return outcome_text(o); }
template <typename T>
json json_value(const T& v) {
  return v;
}

// a value as a message shows it: its JSON, cut short
std::string found(const json& value) {
  const std::string text = value.dump();
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

// one key of metrics.json read into its member, refusing another type
class FieldReader {
 public:
  FieldReader(const json& j, const std::string& where) : j_(j), where_(where) {}

  void operator()(const char* name, double& v) const {
    const json& x = at(name);
    if (x.is_null()) {
      v = std::numeric_limits<double>::quiet_NaN();  // JSON's NaN
    } else {
      v = expect(name, x, x.is_number(), "a number").get<double>();
    }
  }
  void operator()(const char* name, int& v) const {
    v = expect(name, at(name), integer_in(at(name), INT_MIN, INT_MAX), "an integer").get<int>();
  }
  void operator()(const char* name, long& v) const {
    v = expect(name, at(name), at(name).is_number_integer(), "an integer").get<long>();
  }
  void operator()(const char* name, std::uint64_t& v) const {
    v = expect(name, at(name), at(name).is_number_unsigned(), "an unsigned integer")
            .get<std::uint64_t>();
  }
  void operator()(const char* name, std::string& v) const {
    v = expect(name, at(name), at(name).is_string(), "a string").get<std::string>();
  }
  void operator()(const char* name, Outcome& v) const {
    const json& x = expect(name, at(name), at(name).is_string(), "an outcome (a string)");
    const std::optional<Outcome> o = parse_outcome(x.get<std::string>());
    if (!o) fail(name, "one of " + outcome_names(), found(x));
    v = *o;
  }

 private:
  static bool integer_in(const json& x, long long lo, long long hi) {
    return x.is_number_integer() && x.get<long long>() >= lo && x.get<long long>() <= hi;
  }
  const json& at(const char* name) const {
    const auto it = j_.find(name);
    if (it == j_.end())
      fail(name, "a value (every metric of `ppfc-sim metrics` is one)", "no such key");
    return *it;
  }
  const json& expect(const char* name, const json& x, bool ok, const char* expected) const {
    if (!ok) fail(name, expected, found(x));
    return x;
  }
  [[noreturn]] void fail(const char* name, const std::string& expected,
                         const std::string& what) const {
    throw Error(where_ + ": key '" + name + "': expected " + expected + ", found " + what);
  }

  const json& j_;
  const std::string& where_;
};

}  // namespace

json to_json(const RunMetrics& m) {
  json j = json::object();
  visit_fields(m, [&](const char* name, const auto& v) { j[name] = json_value(v); });
  return j;
}

RunMetrics metrics_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) {
    throw Error(where + ": expected a run's metrics (a JSON object), found " + found(j));
  }
  std::set<std::string> known;
  RunMetrics m;
  visit_fields(m, [&](const char* name, const auto&) { known.insert(name); });
  for (const auto& item : j.items()) {
    if (!known.count(item.key())) {
      throw Error(where + ": key '" + item.key() +
                  "': expected a metric of `ppfc-sim metrics` or outcome, seed, scenario, "
                  "scenario_hash, found a key this ppfc-sim does not know");
    }
  }
  visit_fields(m, FieldReader(j, where));
  return m;
}

double metric_value(const RunMetrics& m, MetricId id) {
  switch (id) {
#define PPFC_METRIC_VALUE(owner, member, ...) \
  case MetricId::member:                      \
    return static_cast<double>(m.member);
    PPFC_METRICS(PPFC_METRIC_VALUE)
#undef PPFC_METRIC_VALUE
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace ppfc::app
