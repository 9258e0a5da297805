#include "deposit/stroke_tips.hpp"

#include <algorithm>

namespace ppfc::app {

StrokeTips::StrokeTips(int capacity) : ring_(static_cast<std::size_t>(std::max(capacity, 4))) {}

void StrokeTips::clear() {
  first_ = end_ = 0;
  next_ = 1;
}

void StrokeTips::push(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double volume) {
  const double arc = empty() ? 0.0 : last().arc + (point - last().point).head<2>().norm();
  if (full()) ++first_;  // the caller lays and forgets before this happens
  ring_[static_cast<std::size_t>(end_) % ring_.size()] = Tip{point, axis, arc, volume};
  ++end_;
  next_ = std::max(next_, first_ + 1);
}

void StrokeTips::laid(long segment) { next_ = std::max(next_, segment + 1); }

void StrokeTips::forget(double behind) {
  if (next_ - 1 >= end_) return;
  const double start = at(next_ - 1).arc;
  while (first_ + 1 < next_ && at(first_ + 1).arc <= start - behind) ++first_;
}

StrokeTips::Tip StrokeTips::at_arc(double s, long hint) const {
  long i = std::clamp(hint, first_, end_ - 1);
  while (i > first_ && at(i).arc > s) --i;
  while (i + 1 < end_ && at(i + 1).arc <= s) ++i;
  const Tip& a = at(i);
  if (i + 1 >= end_ || s <= a.arc) return a;
  const Tip& b = at(i + 1);
  const double span = b.arc - a.arc;
  const double f = span > 0.0 ? (s - a.arc) / span : 1.0;
  return Tip{a.point + f * (b.point - a.point), a.axis + f * (b.axis - a.axis), s, 0.0};
}

double StrokeTips::queued_volume() const {
  double sum = 0.0;
  for (long i = next_; i < end_; ++i) sum += at(i).volume;
  return sum;
}

}  // namespace ppfc::app
