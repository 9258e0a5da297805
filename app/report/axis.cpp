#include "report/axis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ppfc::app {

namespace {

// how far a value may sit past a tick and still count as on it, in steps
constexpr double kSlack = 1e-9;
// a relative difference below which two values are one
constexpr double kRounding = 1e-9;

// the decimals a step of mantissa m (1, 2, 2.5, 5) times 10^exponent needs
int decimals_of(double mantissa, int exponent) {
  return std::max(0, -exponent + (mantissa == 2.5 ? 1 : 0));
}

}  // namespace

Axis nice_axis(double lo, double hi, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double half = lo == 0 ? 0.5 : 0.05 * std::abs(lo);
    lo -= half;
    hi += half;
  }
  max_ticks = std::max(2, max_ticks);
  const double span = hi - lo;
  int exponent = static_cast<int>(std::floor(std::log10(span / (max_ticks - 1)))) - 1;
  for (;; ++exponent) {
    for (double mantissa : {1.0, 2.0, 2.5, 5.0}) {
      const double step = mantissa * std::pow(10.0, exponent);
      const double first = std::floor(lo / step + kSlack), last = std::ceil(hi / step - kSlack);
      const int ticks = static_cast<int>(std::lround(last - first)) + 1;
      if (ticks > max_ticks) continue;
      return {first * step, last * step, step, ticks, decimals_of(mantissa, exponent)};
    }
  }
}

std::string tick_label(const Axis& a, int i) {
  double v = a.lo + i * a.step;
  if (std::abs(v) < 0.5 * a.step) v = 0;  // no "-0.00"
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", a.decimals, v);
  return text;
}

std::vector<std::string> tick_labels(const Axis& a) {
  std::vector<std::string> out;
  for (int i = 0; i < a.ticks; ++i) out.push_back(tick_label(a, i));
  return out;
}

std::string tick_format(const Axis& a) { return "%." + std::to_string(a.decimals) + "f"; }

std::array<double, 2> value_range(MetricScale scale, const std::vector<double>& values,
                                  double part) {
  std::vector<double> v;
  for (double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  if (v.empty()) return {0, 1};
  const auto [lo_it, hi_it] = std::minmax_element(v.begin(), v.end());
  const double first = *lo_it, last = *hi_it;
  // a fraction a rounding off [0, 1] (a coverage of 1 + 3e-14) is still one
  const bool part_of_one =
      scale == MetricScale::fraction && first >= -kRounding && last <= 1 + kRounding;
  if (part_of_one && last - first >= 0.25) return {0, 1};
  // one value (to rounding): a width round it
  const bool one = last - first <= kRounding * std::max(1.0, std::abs(last));
  const double margin = !one          ? part * (last - first)
                        : part_of_one ? 0.05
                                      : std::max(0.05 * std::abs(last), last == 0 ? 0.5 : 0.0);
  double lo = first - margin, hi = last + margin;
  if (scale != MetricScale::any && first >= 0) {
    lo = std::max(lo, 0.0);
    if (first <= last / 3) lo = 0;
  }
  if (part_of_one) {
    lo = std::max(lo, 0.0);
    hi = std::min(hi, 1.0);
  }
  return {lo, hi};
}

}  // namespace ppfc::app
