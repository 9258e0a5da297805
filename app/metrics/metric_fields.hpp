#pragma once

// Every field of metrics.json visited in turn, as Drake's Serialize visits a
// struct's fields: f(name, member) for each metric of metrics/metric_list.hpp
// and each field of PPFC_RUN_RECORD (metrics/metrics.hpp), in the list's
// order. M is RunMetrics or const RunMetrics; f takes each member's type
// (double, int, long, std::uint64_t, std::string, Outcome).

#include "metrics/metrics.hpp"

namespace ppfc::app {

template <typename M, typename F>
void visit_fields(M& m, F&& f) {
#define PPFC_VISIT_METRIC(owner, member, ...) f(#member, m.member);
  PPFC_METRICS(PPFC_VISIT_METRIC)
#undef PPFC_VISIT_METRIC
#define PPFC_VISIT_RECORD(member, type, initial) f(#member, m.member);
  PPFC_RUN_RECORD(PPFC_VISIT_RECORD)
#undef PPFC_VISIT_RECORD
}

}  // namespace ppfc::app
