#pragma once

// How a run ended (metrics.json's "outcome", a study CSV's outcome column):
// one enum, one text per value and one parser, so that a value is never
// compared as a string. `completed` is the only outcome of a printed path:
// Algorithm 1 reached its end, the true gap stayed in its band
// (nozzle_in_skin, gap_lost otherwise) and at least sim.min_path_coverage of
// the path was printed (not_printed otherwise; run/print_phase.hpp).

#include <optional>
#include <ostream>
#include <string>

namespace ppfc::app {

// X(value, what it means)
#define PPFC_OUTCOMES(X)                                                                          \
  X(completed, "the path printed to its end")                                                     \
  X(time_limit, "sim.time_limit_s ran out before the path was printed")                           \
  X(diverged, "the plant's state stopped being finite")                                           \
  X(approach_failed, "the approach did not settle over the first point in its time")              \
  X(lost_path, "the tool stayed too far from the path for too many control steps")                \
  X(controller_stopped, "the controller stopped (its step returned stopped)")                     \
  X(nozzle_in_skin, "the true nozzle stayed inside the skin for longer than sim.max_gap_error_s") \
  X(gap_lost,                                                                                     \
    "the true gap stayed beyond h_d +- sim.max_gap_error_mm for longer than "                     \
    "sim.max_gap_error_s")                                                                        \
  X(not_printed,                                                                                  \
    "the path's end was reached with less than sim.min_path_coverage of the path printed")

enum class Outcome {
#define PPFC_OUTCOME_VALUE(value, what) value,
  PPFC_OUTCOMES(PPFC_OUTCOME_VALUE)
#undef PPFC_OUTCOME_VALUE
};

// "completed", "lost_path", ...
const char* outcome_text(Outcome outcome);

// what the value means, as PPFC_OUTCOMES says it
const char* outcome_meaning(Outcome outcome);

// the outcome a text names; none for any other text
std::optional<Outcome> parse_outcome(const std::string& text);

// every value's text, comma separated: "completed, time_limit, ..."
std::string outcome_names();

// for test output
inline std::ostream& operator<<(std::ostream& out, Outcome outcome) {
  return out << outcome_text(outcome);
}

}  // namespace ppfc::app
