#pragma once

// The print patterns as planar curves c(t), t in [0, t_end], in the skin
// frame's xy plane, millimetres, around PathPatternParams::centre_mm.

#include <Eigen/Core>
#include <string>

#include "surface/params.hpp"

namespace ppfc::app {

std::string pattern_name(Pattern pattern);

class PlanarPattern {
 public:
  // throws ppfc::Error on non-finite or non-positive sizes, or an area too
  // small for the line spacing
  explicit PlanarPattern(const PathPatternParams& path);

  Eigen::Vector2d at(double t) const;
  double t_end() const { return t_end_; }
  // a bound on |dc/dt|, mm per unit of t
  double max_speed() const { return max_speed_; }
  // the planar length of the whole curve, mm (closed form or a fine sum)
  double planar_length() const;

  Pattern pattern() const { return pattern_; }
  // raster: the turn radius (half the line spacing); spiral: its start radius
  double turn_radius() const { return 0.5 * spacing_; }

 private:
  Eigen::Vector2d raster_at(double t) const;

  Pattern pattern_;
  Eigen::Vector2d centre_;
  double spacing_ = 0.0;
  double t_end_ = 0.0;
  double max_speed_ = 1.0;
  int lines_ = 0;             // raster
  double line_length_ = 0.0;  // raster
  double spiral_rate_ = 0.0;  // spiral: r = rate * phi
  double size_ = 0.0;         // figure-eight
};

}  // namespace ppfc::app
