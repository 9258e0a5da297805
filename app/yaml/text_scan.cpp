#include "yaml/text_scan.hpp"

#include <cstdio>

#include "yaml/values.hpp"

namespace ppfc::app::detail {

namespace {

// the code point starting at text[i] and its length, or length 0 if the
// bytes are not UTF-8
struct CodePoint {
  char32_t value = 0;
  std::size_t length = 0;
};

CodePoint decode(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return {lead, 1};
  std::size_t n = 0;
  char32_t v = 0;
  char32_t min = 0;
  if ((lead & 0xe0) == 0xc0) {
    n = 2, v = lead & 0x1f, min = 0x80;
  } else if ((lead & 0xf0) == 0xe0) {
    n = 3, v = lead & 0x0f, min = 0x800;
  } else if ((lead & 0xf8) == 0xf0) {
    n = 4, v = lead & 0x07, min = 0x10000;
  } else {
    return {};
  }
  if (i + n > text.size()) return {};
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xc0) != 0x80) return {};
    v = (v << 6) | (byte(i + k) & 0x3f);
  }
  // overlong forms, surrogates and beyond U+10FFFF are not UTF-8
  if (v < min || (v >= 0xd800 && v <= 0xdfff) || v > 0x10ffff) return {};
  return {v, n};
}

std::string hex_byte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return buf;
}

enum class State { plain, single_quoted, double_quoted, comment };

// walks the text once, keeping line and column (1-based, in characters)
class Scanner {
 public:
  Scanner(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  void run() {
    std::size_t i = 0;
    // a byte order mark may open the file
    if (text_.compare(0, 3, "\xef\xbb\xbf") == 0) i = 3;
    while (i < text_.size()) {
      const CodePoint cp = decode(text_, i);
      if (cp.length == 0) {
        fail_here("expected UTF-8 text, found the byte " +
                  hex_byte(static_cast<unsigned char>(text_[i])) + " (a binary file?)");
      }
      const char32_t c = cp.value;
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f || c == 0xfeff) {
        fail_here("expected text, found the control character " +
                  (c == 0xfeff ? std::string("U+FEFF") : hex_byte(static_cast<unsigned char>(c))) +
                  " (a binary file?)");
      }
      step(c, i);
      i += cp.length;
      if (c == '\n') {
        ++line_;
        column_ = 1;
        at_line_start_ = true;
        indent_ = 0;
        tab_column_ = 0;
        if (state_ == State::comment) state_ = State::plain;
      } else {
        ++column_;
      }
      previous_ = c;
    }
  }

 private:
  [[noreturn]] void fail_here(const std::string& detail) const {
    fail({file_, line_, column_}, "", detail);
  }

  void step(char32_t c, std::size_t i) {
    if (at_line_start_ && state_ == State::plain && indentation(c, i)) return;
    switch (state_) {
      case State::comment:
        return;
      case State::single_quoted:
        single_quoted(c, i);
        return;
      case State::double_quoted:
        double_quoted(c);
        return;
      case State::plain:
        plain(c);
        return;
    }
  }

  // at the start of a line: true while c is still indentation
  bool indentation(char32_t c, std::size_t i) {
    if (c == ' ') {
      if (++indent_ > kMaxIndent) {
        fail_here("expected at most " + std::to_string(kMaxIndent) +
                  " columns of indentation, found more (nesting too deep)");
      }
      return true;
    }
    if (c == '\t') {
      if (tab_column_ == 0) tab_column_ = column_;
      return true;
    }
    if (c == '\n' || c == '\r') return true;  // a blank line
    at_line_start_ = false;
    // tabs may separate, never indent (a comment line and a line inside
    // [ ] or { } do not indent)
    if (tab_column_ != 0 && c != '#' && flow_depth_ == 0) {
      fail({file_, line_, tab_column_}, "",
           "tab used for indentation: expected spaces, found a tab");
    }
    check_compact_nesting(i);
    return false;
  }

  void single_quoted(char32_t c, std::size_t i) {
    if (c != '\'') return;
    // '' is a quote inside the string
    if (skip_quote_) {
      skip_quote_ = false;
    } else if (i + 1 < text_.size() && text_[i + 1] == '\'') {
      skip_quote_ = true;
    } else {
      state_ = State::plain;
    }
  }

  void double_quoted(char32_t c) {
    if (escaped_) {
      escaped_ = false;
    } else if (c == '\\') {
      escaped_ = true;
    } else if (c == '"') {
      state_ = State::plain;
    }
  }

  void plain(char32_t c) {
    const bool after_space = column_ == 1 || previous_ == ' ' || previous_ == '\t';
    if (c == '#' && after_space) {
      state_ = State::comment;
    } else if ((c == '\'' || c == '"') &&
               (after_space || previous_ == '[' || previous_ == '{' || previous_ == ',')) {
      state_ = c == '\'' ? State::single_quoted : State::double_quoted;
    } else if (c == '[' || c == '{') {
      if (++flow_depth_ > kMaxFlowDepth) {
        fail_here("expected at most " + std::to_string(kMaxFlowDepth) +
                  " nested lists or maps, found more (nesting too deep)");
      }
    } else if ((c == ']' || c == '}') && flow_depth_ > 0) {
      --flow_depth_;
    } else if (c == ',' && flow_depth_ == 0) {
      // Outside [ ] or { } yaml-cpp 0.7 may take a ',' for a flow entry and
      // never return (it allocates until memory runs out: scripts/fuzz.sh
      // found it after a tag, an anchor, a quoted scalar, at the start of a
      // line...). No scenario value needs an unquoted ',' there, so every
      // one is refused; inside quotes, comments and [ ] or { } it is text.
      fail_here(
          "expected a value, found ',' outside a [ ] list or { } map (quote the text if "
          "the ',' belongs to it)");
    }
  }

  // "- - - x" nests lists on one line; count the indicators
  void check_compact_nesting(std::size_t i) const {
    int depth = 0;
    while (i + 1 < text_.size() && (text_[i] == '-' || text_[i] == '?') &&
           (text_[i + 1] == ' ' || text_[i + 1] == '\t')) {
      ++depth;
      i += 2;
      while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t')) ++i;
    }
    if (depth > kMaxCompactDepth) {
      fail_here("expected at most " + std::to_string(kMaxCompactDepth) +
                " nested list items on one line, found more (nesting too deep)");
    }
  }

  const std::string& text_;
  const std::string& file_;
  int line_ = 1;
  int column_ = 1;
  bool at_line_start_ = true;
  int indent_ = 0;
  int tab_column_ = 0;
  int flow_depth_ = 0;
  State state_ = State::plain;
  bool escaped_ = false;
  bool skip_quote_ = false;
  char32_t previous_ = '\n';
};

}  // namespace

void scan_text(const std::string& text, const std::string& file) {
  if (text.size() > kMaxScenarioBytes) {
    fail({file, 0, 0}, "",
         "expected a scenario of at most 1 MiB, found " + std::to_string(text.size()) + " bytes");
  }
  Scanner(text, file).run();
}

}  // namespace ppfc::app::detail
