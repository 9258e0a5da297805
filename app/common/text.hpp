#pragma once

// Numbers written so that reading them back gives the same double (%.17g):
// the MJCF the scene edits, the tune files' parameters; words quoted for sh.

#include <cstdio>
#include <initializer_list>
#include <string>

namespace ppfc::app {

inline std::string full_precision(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// several, space separated (an MJCF attribute's vector)
inline std::string full_precision(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) {
    if (!out.empty()) out += ' ';
    out += full_precision(v);
  }
  return out;
}

// a word for sh: in single quotes, each ' as '\''
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace ppfc::app
