#include "yaml/values.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "yaml/parse_budget.hpp"
#include "yaml/text_scan.hpp"

namespace ppfc::app::detail {

namespace {

bool is_plain(const YAML::Node& node) { return node.Tag() != "!"; }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// at most 40 bytes of a scalar, cut at a character boundary, controls escaped
std::string shown(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (i < text.size()) {
    // do not split a UTF-8 sequence
    while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xc0) == 0x80) out.pop_back();
    if (!out.empty() && static_cast<unsigned char>(out.back()) >= 0xc0) out.pop_back();
    out += "...";
  }
  return out;
}

// .nan, .inf, -.Inf and the spellings strtod would take
bool is_non_finite_text(const std::string& text) {
  std::string t = lower(text);
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  return t == ".nan" || t == "nan" || t == ".inf" || t == "inf" || t == "infinity";
}

std::string number_text(double v) { return format_number(v); }

[[noreturn]] void fail_expected(const Site& site, const std::string& expected,
                                const std::string& found) {
  fail(site.mark, site.key, "expected " + expected + ", found " + found);
}

// a plain (unquoted) scalar, or an error naming what was expected
const std::string& plain_scalar(const YAML::Node& node, const Site& site,
                                const std::string& expected) {
  check_untagged(node, site);
  if (!node.IsScalar() || !is_plain(node)) fail_expected(site, expected, describe(node));
  return node.Scalar();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

void fail(const SourceMark& mark, const std::string& key, const std::string& detail) {
  throw ScenarioError(mark, key, detail);
}

SourceMark mark_of(const YAML::Node& node, const SourceMark& fallback) {
  // a null value's mark points past it (to the next line): use the key's
  const YAML::Mark m = node.Mark();
  if (m.is_null() || node.IsNull() || m.line < 0) return fallback;
  return {fallback.file, m.line + 1, m.column + 1};
}

Site item_site(const Site& list, const YAML::Node& item, std::size_t i) {
  return {mark_of(item, list.mark), list.key + "[" + std::to_string(i) + "]", list.base_dir};
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "nothing";
    case YAML::NodeType::Sequence:
      return node.size() == 1 ? "a list of 1 item"
                              : "a list of " + std::to_string(node.size()) + " items";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      break;
  }
  const std::string s = "'" + shown(node.Scalar()) + "'";
  return is_plain(node) ? s : "the string " + s;
}

void check_untagged(const YAML::Node& node, const Site& site) {
  const std::string& tag = node.Tag();
  if (tag.empty() || tag == "?" || tag == "!") return;
  // as written: yaml-cpp expands !! to the standard prefix
  const std::string standard = "tag:yaml.org,2002:";
  const std::string written =
      tag.rfind(standard, 0) == 0 ? "!!" + tag.substr(standard.size()) : tag;
  fail(site.mark, site.key,
       "expected a value without a tag, found the tag '" + shown(written) +
           "' (scenario files include and run nothing)");
}

Bound any_number() { return {}; }

Bound positive() {
  Bound b;
  b.lo = 0.0;
  b.lo_open = true;
  b.expected = "a positive number";
  b.range = "> 0";
  return b;
}

Bound non_negative() {
  Bound b;
  b.lo = 0.0;
  b.expected = "a number >= 0";
  b.range = ">= 0";
  return b;
}

Bound probability() {
  Bound b = within(0.0, 1.0);
  b.expected = "a probability in [0, 1]";
  return b;
}

Bound within(double lo, double hi) {
  Bound b;
  b.lo = lo;
  b.hi = hi;
  b.range = "[" + number_text(lo) + ", " + number_text(hi) + "]";
  b.expected = "a number in " + b.range;
  return b;
}

double read_number(const YAML::Node& node, const Site& site, const Bound& bound) {
  const std::string expected = bound.expected.empty() ? "a number" : bound.expected;
  const std::string& text = plain_scalar(node, site, expected);
  if (is_non_finite_text(text)) fail_expected(site, "a finite number", text);

  // YAML allows a leading '+', from_chars does not
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') ++begin;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) fail_expected(site, "a finite number", shown(text));
  if (ec != std::errc() || ptr != end) fail_expected(site, expected, describe(node));
  if (!std::isfinite(v)) fail_expected(site, "a finite number", shown(text));
  const bool below = v < bound.lo || (bound.lo_open && v == bound.lo);
  const bool above = v > bound.hi || (bound.hi_open && v == bound.hi);
  if (below || above) fail_expected(site, expected, shown(text));
  return v;
}

long long read_integer(const YAML::Node& node, const Site& site, const IntBound& bound) {
  const std::string expected =
      bound.hi == std::numeric_limits<long long>::max()
          ? "an integer >= " + std::to_string(bound.lo)
          : "an integer in [" + std::to_string(bound.lo) + ", " + std::to_string(bound.hi) + "]";
  const std::string& text = plain_scalar(node, site, expected);
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') ++begin;
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec == std::errc::result_out_of_range) fail_expected(site, expected, shown(text));
  if (ec != std::errc() || ptr != end) fail_expected(site, expected, describe(node));
  if (v < bound.lo || v > bound.hi) fail_expected(site, expected, shown(text));
  return v;
}

std::uint64_t read_unsigned64(const YAML::Node& node, const Site& site) {
  const std::string expected = "an integer in [0, 2^64 - 1]";
  const std::string& text = plain_scalar(node, site, expected);
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc::result_out_of_range) fail_expected(site, expected, shown(text));
  if (ec != std::errc() || ptr != end) fail_expected(site, expected, describe(node));
  return v;
}

bool read_bool(const YAML::Node& node, const Site& site) {
  const std::string& text = plain_scalar(node, site, "true or false");
  const std::string t = lower(text);
  if (t == "true" && (text == "true" || text == "True" || text == "TRUE")) return true;
  if (t == "false" && (text == "false" || text == "False" || text == "FALSE")) return false;
  fail_expected(site, "true or false", describe(node));
}

std::string read_string(const YAML::Node& node, const Site& site) {
  check_untagged(node, site);
  if (!node.IsScalar()) fail_expected(site, "a string", describe(node));
  return node.Scalar();
}

std::vector<YAML::Node> read_list(const YAML::Node& node, const Site& site, std::size_t n) {
  check_untagged(node, site);
  const std::string expected = "a list of " + std::to_string(n) + " numbers";
  if (!node.IsSequence() || node.size() != n) fail_expected(site, expected, describe(node));
  std::vector<YAML::Node> items;
  for (const YAML::Node& item : node) items.push_back(item);
  return items;
}

std::vector<YAML::Node> read_nonempty_list(const YAML::Node& node, const Site& site) {
  check_untagged(node, site);
  if (!node.IsSequence() || node.size() == 0) {
    fail_expected(site, "a list of numbers", describe(node));
  }
  std::vector<YAML::Node> items;
  for (const YAML::Node& item : node) items.push_back(item);
  return items;
}

std::string read_choice(const YAML::Node& node, const Site& site,
                        const std::vector<std::string>& names) {
  check_untagged(node, site);
  const std::string expected = "one of " + join(names, ", ");
  if (!node.IsScalar()) fail_expected(site, expected, describe(node));
  const std::string& text = node.Scalar();
  if (std::find(names.begin(), names.end(), text) != names.end()) return text;
  const std::string hint = closest(text, names);
  fail_expected(site, expected,
                describe(node) + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
}

std::string format_number(double v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

std::string format_numbers(const std::vector<double>& v) {
  std::vector<std::string> parts;
  for (double x : v) parts.push_back(format_number(x));
  return "[" + join(parts, ", ") + "]";
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? separator : "") + parts[i];
  return out;
}

std::string closest(const std::string& name, const std::vector<std::string>& candidates) {
  if (name.size() > 64) return "";
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t d = edit_distance(lower(name), lower(candidate));
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

YAML::Node parse_yaml_document(const std::string& text, const std::string& file) {
  scan_text(text, file);
  std::vector<YAML::Node> docs;
  try {
    const ParseBudget budget(parse_budget_bytes(text.size()));
    docs = YAML::LoadAll(text);
  } catch (const std::bad_alloc&) {
    fail({file, 0, 0}, "",
         "invalid YAML: the parser (yaml-cpp 0.7) ran away on this text; check its structure "
         "(quotes, '?' and ',' outside [ ] or { })");
  } catch (const YAML::ParserException& e) {
    const SourceMark at = e.mark.is_null() ? SourceMark{file, 0, 0}
                                           : SourceMark{file, e.mark.line + 1, e.mark.column + 1};
    fail(at, "", "invalid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    fail({file, 0, 0}, "", std::string("invalid YAML: ") + e.what());
  }
  if (docs.size() > 1) {
    fail(mark_of(docs[1], {file, 0, 0}), "",
         "expected one YAML document, found " + std::to_string(docs.size()));
  }
  return docs.empty() ? YAML::Node() : docs[0];
}

}  // namespace ppfc::app::detail
