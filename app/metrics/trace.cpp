#include "metrics/trace.hpp"

#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// the events in the order the status column lists them
struct EventName {
  StepEvent event;
  const char* name;
};
constexpr EventName kEventNames[] = {
    {kIterationLimit, "iteration_limit"},
    {kTimeLimit, "time_limit"},
    {kStalled, "stalled"},
    {kInfeasible, "infeasible"},
    {kFailed, "failed"},
    {kCommandLimited, "command_limited"},
    {kSensorInvalid, "sensor_invalid"},
    {kSensorNan, "sensor_nan"},
    {kQpLimit, "qp_limit"},
};
struct KindName {
  StepKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {
    {StepKind::approach, "approach"},           {StepKind::ok, "ok"},
    {StepKind::fallback, "fallback"},           {StepKind::stopped, "stopped"},
    {StepKind::path_complete, "path_complete"},
};

}  // namespace

StepKind step_kind(StepStatus status) {
  switch (status) {
    case StepStatus::ok:
      return StepKind::ok;
    case StepStatus::fallback:
      return StepKind::fallback;
    case StepStatus::stopped:
      return StepKind::stopped;
    case StepStatus::path_complete:
      return StepKind::path_complete;
  }
  return StepKind::stopped;
}

std::uint32_t solve_event(SolveStatus status) {
  switch (status) {
    case SolveStatus::converged:
      return 0;
    case SolveStatus::iteration_limit:
      return kIterationLimit;
    case SolveStatus::time_limit:
      return kTimeLimit;
    case SolveStatus::stalled:
      return kStalled;
    case SolveStatus::infeasible:
      return kInfeasible;
    case SolveStatus::failed:
      return kFailed;
    case SolveStatus::real_time:
      return 0;
    case SolveStatus::qp_limit:
      return kQpLimit;
  }
  return kFailed;
}

std::string status_text(const TraceStatus& status) {
  std::string text;
  for (const KindName& k : kKindNames) {
    if (k.kind == status.kind) text = k.name;
  }
  for (const EventName& e : kEventNames) {
    if (status.has(e.event)) text += std::string("|") + e.name;
  }
  return text;
}

TraceStatus parse_status(const std::string& text) {
  std::vector<std::string> words;
  std::stringstream s(text);
  for (std::string w; std::getline(s, w, '|');) words.push_back(w);
  TraceStatus out;
  bool known = false;
  for (const KindName& k : kKindNames) {
    if (!words.empty() && words[0] == k.name) out.kind = k.kind, known = true;
  }
  if (!known) throw Error("expected a step kind (approach, ok, ...), found '" + text + "'");
  for (std::size_t i = 1; i < words.size(); ++i) {
    std::uint32_t bit = 0;
    for (const EventName& e : kEventNames) {
      if (words[i] == e.name) bit = e.event;
    }
    if (bit == 0) throw Error("expected an event (iteration_limit, ...), found '" + words[i] + "'");
    out.events |= bit;
  }
  return out;
}

int solve_overruns(const std::vector<TraceRow>& trace, double limit) {
  int n = 0;
  for (const TraceRow& r : trace) n += r.solve_us > limit * 1e6;
  return n;
}

}  // namespace ppfc::app
