#pragma once

// A memory budget for yaml-cpp. yaml-cpp 0.7 (Debian's) never returns on some
// malformed inputs: it allocates until the process runs out of memory
// (scripts/fuzz.sh finds such inputs within seconds). The text scan refuses
// the known ones; this budget catches the rest: while a ParseBudget lives,
// the thread's operator new counts the bytes it hands out and throws
// std::bad_alloc past the limit, which unwinds yaml-cpp and becomes a
// ScenarioError. Internal to ppfc_scenario.

#include <cstddef>

namespace ppfc::app::detail {

// cumulative bytes one parse may allocate; a 1 MiB scenario needs far less
inline constexpr std::size_t kParseBudgetBytes = std::size_t(512) << 20;

class ParseBudget {
 public:
  explicit ParseBudget(std::size_t bytes = kParseBudgetBytes);
  ~ParseBudget();
  ParseBudget(const ParseBudget&) = delete;
  ParseBudget& operator=(const ParseBudget&) = delete;
};

}  // namespace ppfc::app::detail
