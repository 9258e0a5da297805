#pragma once

// Checks on the raw text before yaml-cpp sees it: binary bytes and broken
// UTF-8, tabs used for indentation, and nesting deep enough to exhaust the
// parser's stack. Part of the YAML readers'
// hardening (app/yaml).

#include <cstddef>
#include <string>

namespace ppfc::app::detail {

constexpr std::size_t kMaxScenarioBytes = 1 << 20;  // 1 MiB
constexpr int kMaxFlowDepth = 32;                   // nested [ and {
constexpr int kMaxIndent = 128;                     // columns of block indentation
constexpr int kMaxCompactDepth = 32;                // "- - - x"

// throws ScenarioError naming file, line and column of the first problem
void scan_text(const std::string& text, const std::string& file);

}  // namespace ppfc::app::detail
