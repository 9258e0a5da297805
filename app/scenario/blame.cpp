#include "scenario/blame.hpp"

#include <cstdio>

namespace ppfc::app::detail {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void require_order(const Blame& blame, const std::string& a, double va, const std::string& b,
                   double vb, bool strict, const std::string& why) {
  if (strict ? va < vb : va <= vb) return;
  const std::string key = blame.pick({a, b});
  if (key == a) {
    blame.fail(a, (strict ? "less than " : "at most ") + b + " (" + num(vb) + ")" + why);
  }
  blame.fail(b, (strict ? "greater than " : "at least ") + a + " (" + num(va) + ")" + why);
}

}  // namespace ppfc::app::detail
