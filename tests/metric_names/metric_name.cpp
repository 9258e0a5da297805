// A metric's name written in code is a member or a MetricId, so the compiler
// checks it. tests/CMakeLists.txt builds this file three ways: as it is (it
// must compile), with PPFC_MEMBER_TYPO and with PPFC_ID_TYPO (each must fail,
// naming the misspelt name): a typo never reads as a silent 0.

#include "metrics/metrics.hpp"

namespace ppfc::app {

double tracking(const RunMetrics& m) {
#if defined(PPFC_MEMBER_TYPO)
  return m.tracking_rms;
#elif defined(PPFC_ID_TYPO)
  return metric_value(m, MetricId::tracking_rms);
#else
  return m.tracking_rms_mm + metric_value(m, MetricId::tracking_rms_mm);
#endif
}

}  // namespace ppfc::app
