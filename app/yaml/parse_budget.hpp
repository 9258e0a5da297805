#pragma once

// A memory budget for yaml-cpp. yaml-cpp 0.7 (Debian's) never returns on some
// malformed inputs: it allocates until the process runs out of memory
// (scripts/fuzz.sh finds such inputs within seconds). The text scan refuses
// the known ones; this budget catches the rest: while a ParseBudget lives,
// the thread's operator new counts the bytes it hands out and throws
// std::bad_alloc past the limit, which unwinds yaml-cpp and becomes a
// ScenarioError. Part of the YAML readers'
// hardening (app/yaml).

#include <cstddef>

namespace ppfc::app::detail {

// Cumulative bytes one parse of `text_bytes` of YAML may allocate. yaml-cpp
// 0.7 allocates up to ~600 bytes per byte of dense valid YAML ("{a,a,...}",
// measured; a block mapping of numbers ~60); a runaway grows without bound
// from a few bytes. A fixed budget had to fit the largest file and let a
// 20-byte runaway allocate 512 MiB first (11 s under the fuzzer's sanitizers).
inline constexpr std::size_t kParseBudgetBaseBytes = std::size_t(16) << 20;
inline constexpr std::size_t kParseBudgetBytesPerByte = 1024;
inline constexpr std::size_t parse_budget_bytes(std::size_t text_bytes) {
  return kParseBudgetBaseBytes + kParseBudgetBytesPerByte * text_bytes;
}

class ParseBudget {
 public:
  explicit ParseBudget(std::size_t bytes);
  ~ParseBudget();
  ParseBudget(const ParseBudget&) = delete;
  ParseBudget& operator=(const ParseBudget&) = delete;
};

}  // namespace ppfc::app::detail
