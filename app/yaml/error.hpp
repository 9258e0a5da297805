#pragma once

// The one error type of everything read from YAML (scenarios, sweeps,
// baselines): where in which file, which key, what was expected and found.

#include <string>

#include "ppfc/error.hpp"

namespace ppfc::app {

// where a value came from: a file (or "--set"), with a 1-based line and
// column when known (0 when not)
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;
};

class ScenarioError : public ppfc::Error {
 public:
  // key may be empty (a syntax error names no key)
  ScenarioError(SourceMark where, std::string key, std::string detail);

  const std::string& file() const { return where_.file; }
  int line() const { return where_.line; }
  int column() const { return where_.column; }
  const std::string& key() const { return key_; }
  const std::string& detail() const { return detail_; }  // the message without the location

 private:
  SourceMark where_;
  std::string key_;
  std::string detail_;
};

}  // namespace ppfc::app
