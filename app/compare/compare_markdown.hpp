#pragma once

// compare.md from the rows of ppfc-sim compare. Titles and which way is
// better come from the metric registry (metrics/metric_facts.hpp).

#include <string>
#include <vector>

#include "compare/run_groups.hpp"

namespace ppfc::app {

// the metrics compare.md names a best controller on: tracking rms, angle
// rms, layer height rms error, path completion
const std::vector<MetricId>& compare_judged();

// the Markdown table, one row per scenario and controller in the order they
// first appear in rows (the skin-frame columns among them: bead placement, on
// target and true gap); then one line per scenario naming the best
// controller on each judged metric by its direction (none for a metric
// neither way better), and, with clik among the controllers, where CLIK is
// better or worse than each other controller
std::string compare_markdown(const StudyRows& rows,
                             const std::vector<MetricId>& judged = compare_judged());

}  // namespace ppfc::app
