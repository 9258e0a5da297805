#include "surface/patterns.hpp"

#include <cmath>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

void require_positive(double value, const char* key) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream s;
    s << "path: " << key << " must be positive and finite, got " << value;
    throw Error(s.str());
  }
}

// arc length of r = c phi from 0 to phi
double spiral_length(double c, double phi) {
  return 0.5 * c * (phi * std::sqrt(1.0 + phi * phi) + std::asinh(phi));
}

}  // namespace

std::string pattern_name(Pattern pattern) {
  for (const auto& [name, value] : pattern_names()) {
    if (value == pattern) return name;
  }
  return "unknown";
}

PlanarPattern::PlanarPattern(const PathPatternParams& path)
    : pattern_(path.pattern),
      centre_(path.centre_mm[0], path.centre_mm[1]),
      spacing_(path.line_spacing_mm) {
  require_positive(path.area_mm2, "area_mm2");
  require_positive(path.line_spacing_mm, "line_spacing_mm");
  require_positive(path.point_spacing_mm, "point_spacing_mm");
  if (!centre_.allFinite()) throw Error("path: centre_mm is not finite");
  const double area = path.area_mm2, w = spacing_;
  switch (pattern_) {
    case Pattern::raster: {
      // n lines of length l and n - 1 semicircles of radius w / 2; the strip
      // of width w along the curve then covers exactly the area
      lines_ = std::max(1, static_cast<int>(std::lround(std::sqrt(area) / w)));
      line_length_ = (area - (lines_ - 1) * M_PI * w * w / 2.0) / (lines_ * w);
      if (!(line_length_ > 0.0)) {
        std::ostringstream s;
        s << "path: area_mm2 " << area << " is too small for line_spacing_mm " << w;
        throw Error(s.str());
      }
      t_end_ = lines_ * line_length_ + (lines_ - 1) * M_PI * turn_radius();
      max_speed_ = 1.0;
      break;
    }
    case Pattern::spiral: {
      // r = c phi from r = w / 2 (phi = pi) outwards, long enough that a
      // strip of width w along it covers the area
      spiral_rate_ = w / (2.0 * M_PI);
      const double target = area / w + spiral_length(spiral_rate_, M_PI);
      double lo = M_PI, hi = 2.0 * M_PI;
      while (spiral_length(spiral_rate_, hi) < target) hi *= 2.0;
      for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (spiral_length(spiral_rate_, mid) < target ? lo : hi) = mid;
      }
      t_end_ = hi - M_PI;
      max_speed_ = spiral_rate_ * std::sqrt(1.0 + hi * hi);
      break;
    }
    case Pattern::figure_eight: {
      // the bounding box is 2a by a
      size_ = std::sqrt(area / 2.0);
      t_end_ = 2.0 * M_PI;
      max_speed_ = size_ * std::sqrt(2.0);
      break;
    }
  }
}

Eigen::Vector2d PlanarPattern::raster_at(double t) const {
  const double r = turn_radius();
  const double period = line_length_ + M_PI * r;
  int m = static_cast<int>(std::floor(t / period));
  m = std::max(0, std::min(m, lines_ - 1));
  const double s = t - m * period;
  const double y = (m - 0.5 * (lines_ - 1)) * spacing_;
  const double dir = m % 2 == 0 ? 1.0 : -1.0;  // even lines run along +x
  if (s <= line_length_ || m == lines_ - 1) {
    return {dir * (s - 0.5 * line_length_), y};
  }
  // the semicircle from the end of line m to the start of line m + 1
  const double phi = (s - line_length_) / r;
  return {dir * (0.5 * line_length_ + r * std::sin(phi)), y + r - r * std::cos(phi)};
}

Eigen::Vector2d PlanarPattern::at(double t) const {
  t = std::max(0.0, std::min(t, t_end_));
  switch (pattern_) {
    case Pattern::raster:
      return centre_ + raster_at(t);
    case Pattern::spiral: {
      const double phi = M_PI + t;
      return centre_ + spiral_rate_ * phi * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    }
    case Pattern::figure_eight:
      return centre_ + size_ * Eigen::Vector2d(std::cos(t), std::sin(t) * std::cos(t));
  }
  return centre_;
}

double PlanarPattern::planar_length() const {
  switch (pattern_) {
    case Pattern::raster:
      return t_end_;
    case Pattern::spiral:
      return spiral_length(spiral_rate_, M_PI + t_end_) - spiral_length(spiral_rate_, M_PI);
    case Pattern::figure_eight: {
      // no closed form: a fine polyline
      const int n = 100000;
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += (at(t_end_ * (i + 1) / n) - at(t_end_ * i / n)).norm();
      return sum;
    }
  }
  return 0.0;
}

}  // namespace ppfc::app
