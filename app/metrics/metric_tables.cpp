#include "metrics/metric_tables.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <vector>

namespace ppfc::app {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::vector<std::string> words(const std::string& name) {
  std::vector<std::string> out;
  std::stringstream s(name);
  for (std::string w; std::getline(s, w, '_');) out.push_back(w);
  return out;
}

std::string joined(const std::vector<std::string>& w, std::size_t from, std::size_t to,
                   const char* separator) {
  std::string out;
  for (std::size_t i = from; i < to; ++i) out += (i > from ? separator : "") + w[i];
  return out;
}

// every name's k-th word (counted from the end when from_end) is the same
bool same_word(const std::vector<std::vector<std::string>>& w, std::size_t k, bool from_end) {
  const auto word = [&](const std::vector<std::string>& x) {
    return from_end ? x[x.size() - 1 - k] : x[k];
  };
  for (const auto& x : w) {
    if (word(x) != word(w[0])) return false;
  }
  return true;
}

// a family's names as one: `position_{rms,std,max}_mm`, the words they share
// before and after the part that differs; names that share no word, in turn
std::string family_name(const std::vector<const MetricFacts*>& family) {
  std::vector<std::vector<std::string>> w;
  std::size_t shortest = SIZE_MAX;
  for (const MetricFacts* m : family) {
    w.push_back(words(m->name));
    shortest = std::min(shortest, w.back().size());
  }
  std::size_t head = 0, tail = 0;
  while (head + 1 < shortest && same_word(w, head, false)) ++head;
  while (head + tail + 1 < shortest && same_word(w, tail, true)) ++tail;
  std::string parts;
  for (const auto& x : w) {
    parts += (parts.empty() ? "" : ",") + joined(x, head, x.size() - tail, "_");
  }
  if (family.size() > 1 && head + tail > 0) {
    const std::string before = joined(w[0], 0, head, "_") + (head ? "_" : "");
    const std::string after =
        (tail ? "_" : "") + joined(w[0], w[0].size() - tail, w[0].size(), "_");
    return "`" + before + "{" + parts + "}" + after + "`";
  }
  std::string names;
  for (const MetricFacts* m : family) names += (names.empty() ? "`" : ", `") + m->name + "`";
  return names;
}

// one row of README.md's table: a family measures one thing in one unit, and
// the counts that follow one another share a row
bool same_row(const MetricFacts& a, const MetricFacts& b) {
  return a.unit == b.unit && (a.description == b.description || a.unit == "count");
}

}  // namespace

std::string gate_text(const MetricFacts& m) {
  if (m.machine_dependent) return "not compared (machine)";
  const GateTolerance& g = m.gate;
  if (g.relative == 0 && g.floor == 0) return "exact";
  if (g.relative == 0) return number(g.floor);
  const std::string relative = number(100 * g.relative) + " %";
  return g.floor == 0 ? relative : relative + ", at least " + number(g.floor);
}

nlohmann::json metrics_json() {
  nlohmann::json list = nlohmann::json::array();
  for (const MetricFacts& m : metric_facts()) {
    list.push_back({{"name", m.name},
                    {"unit", m.unit},
                    {"better", better_text(m.better)},
                    {"machine_dependent", m.machine_dependent},
                    {"gate", {{"relative", m.gate.relative}, {"floor", m.gate.floor}}},
                    {"label", m.label},
                    {"description", m.description}});
  }
  return {{"metrics", list}};
}

std::string metrics_text() {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-32s %-6s %-8s %-24s %s\n", "metric", "unit", "better",
                "gate tolerance", "label");
  out << line;
  for (const MetricFacts& m : metric_facts()) {
    std::snprintf(line, sizeof line, "%-32s %-6s %-8s %-24s %s\n", m.name.c_str(), m.unit.c_str(),
                  better_text(m.better), gate_text(m).c_str(), m.label.c_str());
    out << line;
  }
  return out.str();
}

std::string metrics_readme_markdown() {
  std::ostringstream md;
  md << "| metric | unit | what it measures |\n|---|---|---|\n";
  const std::vector<MetricFacts>& all = metric_facts();
  for (std::size_t i = 0; i < all.size();) {
    std::vector<const MetricFacts*> family{&all[i]};
    std::string what = all[i].description;
    while (++i < all.size() && same_row(all[i - 1], all[i])) {
      family.push_back(&all[i]);
      if (all[i].description != all[i - 1].description) what += "; " + all[i].description;
    }
    md << "| " << family_name(family) << " | " << family[0]->unit << " | " << what << " |\n";
  }
  return md.str();
}

std::string metrics_full_markdown() {
  std::ostringstream md;
  md << "| metric | label | unit | better | gate tolerance | what it measures |\n"
     << "|---|---|---|---|---|---|\n";
  for (const MetricFacts& m : metric_facts()) {
    md << "| `" << m.name << "` | " << m.label << " | " << m.unit << " | " << better_text(m.better)
       << " | " << gate_text(m) << " | " << m.description << " |\n";
  }
  return md.str();
}

}  // namespace ppfc::app
