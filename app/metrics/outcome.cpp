#include "metrics/outcome.hpp"

namespace ppfc::app {

const char* outcome_text(Outcome outcome) {
  switch (outcome) {
#define PPFC_OUTCOME_CASE(value, what) \
  case Outcome::value:                 \
    return #value;
    PPFC_OUTCOMES(PPFC_OUTCOME_CASE)
#undef PPFC_OUTCOME_CASE
  }
  return "?";
}

const char* outcome_meaning(Outcome outcome) {
  switch (outcome) {
#define PPFC_OUTCOME_CASE(value, what) \
  case Outcome::value:                 \
    return what;
    PPFC_OUTCOMES(PPFC_OUTCOME_CASE)
#undef PPFC_OUTCOME_CASE
  }
  return "?";
}

std::optional<Outcome> parse_outcome(const std::string& text) {
#define PPFC_OUTCOME_PARSE(value, what) \
  if (text == #value) return Outcome::value;
  PPFC_OUTCOMES(PPFC_OUTCOME_PARSE)
#undef PPFC_OUTCOME_PARSE
  return std::nullopt;
}

std::string outcome_names() {
  std::string out;
#define PPFC_OUTCOME_NAME(value, what) out += (out.empty() ? "" : ", ") + std::string(#value);
  PPFC_OUTCOMES(PPFC_OUTCOME_NAME)
#undef PPFC_OUTCOME_NAME
  return out;
}

}  // namespace ppfc::app
