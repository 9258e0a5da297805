#pragma once

// The toy objective of the tune tests (test_tune_optimizer, test_tune): a
// quadratic in log10 of three parameters with a known minimum and an
// infeasible region, and its bounds; a file's bytes.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tune/optimizer.hpp"

namespace ppfc::test {

inline std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// the toy: a quadratic in log10 with its minimum at kMinimum, and the region
// p0 < 0.5 infeasible (the optimiser's first steps from p0 = 1 reach into it)
inline constexpr double kMinimum[3] = {10.0, 100.0, 0.3};

inline app::Evaluation toy(const std::vector<double>& p) {
  app::Evaluation e;
  if (p[0] < 0.5) {
    e.feasible = false;
    e.violation = std::log10(0.5) - std::log10(p[0]);
    e.objective = app::infeasible_objective(e.violation);
    return e;
  }
  for (int i = 0; i < 3; ++i) {
    const double d = std::log10(p[i]) - std::log10(kMinimum[i]);
    e.objective += d * d;
  }
  e.recorded = {e.objective};
  return e;
}

inline app::Bounds toy_bounds() {
  app::Bounds b(3);
  for (app::ParameterBound& p : b) {
    p.min = 1e-2;
    p.max = 1e4;
    p.log = true;
    p.start = 1.0;
  }
  return b;
}

}  // namespace ppfc::test
