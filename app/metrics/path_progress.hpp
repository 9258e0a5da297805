#pragma once

// How the printed tool positions move along the path they should print (the
// achievable tool path, see RunMetrics): speed along it, travel backwards,
// and how much of it has a printed point nearby. These are measured from the
// printed points themselves, not from Algorithm 1's segment index, which
// never goes back and can run ahead of a tool that surges.

#include <Eigen/Core>
#include <vector>

namespace ppfc::app {

struct PathProgressOptions {
  // a point's place along the path is its closest point within this arc
  // length of the previous point's (so that a lobe or a raster line nearby
  // is not mistaken for it)
  double window = 3e-3;             // m
  double coverage_radius = 0.5e-3;  // m: a part of the path is printed with a point this close
  double coverage_step = 0.05e-3;   // m: the path is sampled this finely for coverage
  // gaps[k] != 0: segment k is not part of the path (the link between two
  // pieces of a print: it has no length along the path, no point's place is
  // on it, and no speed is taken across it); empty: none
  std::vector<char> gaps;
};

struct PathProgress {
  std::vector<double> arc;  // m along the path, one per printed point
  // m/s between consecutive printed points: the tool's displacement along the
  // path's direction at its place (the mean of the two places' directions),
  // so that a tool outside a corner, whose closest path point sits on the
  // corner's vertex for a while, still moves at its own speed
  std::vector<double> speed;
  // m that the place along the path went back in all (a tool outside a
  // corner keeps its place on the vertex, so turns alone add nothing; a loop
  // or a zig-zag across a turn does)
  double backtrack = 0.0;
  double coverage = 0.0;  // fraction of the path's length printed
  // fraction of the path's length printed from its start up to the farthest
  // point reached: what was skipped does not count
  double completion = 0.0;
};

// t (s) and printed (3 x N) in time order, path (3 x M, M >= 2)
PathProgress path_progress(const std::vector<double>& t, const Eigen::Matrix3Xd& printed,
                           const Eigen::Matrix3Xd& path, const PathProgressOptions& options = {});

}  // namespace ppfc::app
