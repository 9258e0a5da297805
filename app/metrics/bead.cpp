#include "metrics/bead.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

namespace {

// adds volume spread evenly over [s0, s1] of arc length to the bins it covers
void spread(std::vector<double>& bins, double bin, double s0, double s1, double volume) {
  const auto index = [&](double s) { return static_cast<std::size_t>(std::floor(s / bin)); };
  const std::size_t first = index(s0), last = index(s1);
  if (bins.size() <= last) bins.resize(last + 1, 0.0);
  if (first == last || s1 - s0 <= 0.0) {
    bins[first] += volume;
    return;
  }
  for (std::size_t b = first; b <= last; ++b) {
    const double lo = std::max(s0, b * bin), hi = std::min(s1, (b + 1) * bin);
    if (hi > lo) bins[b] += volume * (hi - lo) / (s1 - s0);
  }
}

}  // namespace

double ExtruderFlow::step(double dt, double ds) {
  const double speed = dt > 0.0 ? ds / dt : 0.0;
  if (e_.mode == FlowMode::constant_flow) {
    flow_ = e_.area * e_.path_speed;
  } else if (!flowing_) {
    flow_ = e_.area * speed;  // the head starts at the flow of the first speed it measures
  } else {
    const double alpha = e_.response > 0.0 ? 1.0 - std::exp(-dt / e_.response) : 1.0;
    flow_ += alpha * (e_.area * speed - flow_);
  }
  flowing_ = true;
  return flow_;
}

BeadVolume bead_volume(const std::vector<TraceRow>& trace, const ExtruderSettings& e) {
  BeadVolume out;
  out.per_row.assign(trace.size(), std::nan(""));
  std::vector<double> volume;  // m^3 per bin
  double s = 0.0;              // m of arc length extruded along
  ExtruderFlow head(e);
  std::size_t previous = 0;
  bool in_segment = false;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const TraceRow& row = trace[i];
    if (!row.extruding) {
      in_segment = false;
      continue;
    }
    if (!in_segment) {
      in_segment = true;
      previous = i;
      continue;
    }
    const double dt = row.t - trace[previous].t;
    const double ds = (row.p - trace[previous].p).norm();
    const double speed = dt > 0.0 ? ds / dt : 0.0;
    const double flow = head.step(dt, ds);
    if (dt > 0.0) spread(volume, e.bin, s, s + ds, flow * dt);
    s += ds;
    out.per_row[i] = flow / std::max(speed, e.min_speed) * 1e6;  // m^2 = 1e6 mm^3/mm
    if (std::isnan(out.per_row[previous])) out.per_row[previous] = out.per_row[i];
    previous = i;
  }

  const std::size_t whole = static_cast<std::size_t>(std::floor(s / e.bin));
  volume.resize(std::max(volume.size(), whole), 0.0);
  for (std::size_t b = 0; b < whole; ++b) out.bins.push_back(volume[b] / e.bin * 1e6);
  if (out.bins.size() >= 2) {
    double mean = 0.0, var = 0.0;
    for (double v : out.bins) mean += v;
    mean /= static_cast<double>(out.bins.size());
    for (double v : out.bins) var += (v - mean) * (v - mean);
    var /= static_cast<double>(out.bins.size());
    out.cv = mean > 0.0 ? std::sqrt(var) / mean : 0.0;
  }
  return out;
}

std::vector<BeadSample> bead_samples(const std::vector<DepositPoint>& deposit,
                                     const std::vector<TraceRow>& trace, double nominal_width) {
  std::vector<BeadSample> out;
  out.reserve(deposit.size());
  for (const DepositPoint& d : deposit) {
    const double volume = d.volume_per_mm * 1e-6;  // mm^3/mm -> m^2
    const double width = d.gap > 0 && std::isfinite(volume)
                             ? std::min(volume / d.gap, kWidestBead * nominal_width)
                             : 0.0;
    const int segment = d.row < trace.size() ? trace[d.row].k_hat : -1;
    out.push_back({d.t, d.point, d.axis, d.gap, width, segment});
  }
  return out;
}

}  // namespace ppfc::app
