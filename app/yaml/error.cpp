#include "yaml/error.hpp"

namespace ppfc::app {

namespace {

std::string location(const SourceMark& m) {
  if (m.line <= 0) return m.file;
  return m.file + ":" + std::to_string(m.line) + ":" + std::to_string(m.column);
}

}  // namespace

ScenarioError::ScenarioError(SourceMark where, std::string key, std::string detail)
    : ppfc::Error(location(where) + ": " + (key.empty() ? "" : "key '" + key + "': ") + detail),
      where_(std::move(where)),
      key_(std::move(key)),
      detail_(std::move(detail)) {}

}  // namespace ppfc::app
