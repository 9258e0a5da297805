#pragma once

// The OCP instances ppfc-bench replays, and their file: `ppfc-bench --dump
// FILE` writes them, `ppfc-bench --load FILE` reads them back, so that the
// benchmark runs on a saved set without re-running the closed loop.
//
// The file holds one JSON object per line. Version 2 (this one):
//   line 1: the header, everything the instances share
//     {"format": "ppfc-bench instances", "version": 2, "source": ...,
//      "robot": {"urdf", "base_link", "tool_link", "q_min", "q_max", "qd_max",
//                "flange_to_tool"},
//      "ocp": {"horizon", "dt", "gains": {...}, "alignment", "terminal_weight"},
//      "path": {"points": [[x, y, z], ...], "normals": [...]}, "path_offset",
//      "instances": N}
//     (robot.urdf as recorded, and also relative to the source tree when it
//     lies in it, "urdf_in_source", which read_dump falls back to)
//   lines 2..N+1: one instance each, in the order the controller solved them
//     {"index", "recorded_index", "path_k0", "q0", "qd0", "u0", "warm_start", "n_ref", "mu",
//      "cost", and the self-contained fields of version 1: "hp", "dt", "k0"
//      (0), "path" (the points k0 .. max k_hat + 2), "gains", "q_min",
//      "q_max", "qd_max", "flange_to_tool", "k_hat" (relative to k0)}
// Version 1 (no header; lines of the self-contained fields only) has no warm
// start, no reference normals and only a slice of the path, so an instance
// cannot be solved as the controller solved it: read_dump refuses it.
//
// read_dump rebuilds the robot from the URDF named in the header with the
// recorded limits, and refuses a file whose flange-to-tool transform or any
// instance's recorded cost it does not reproduce exactly.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "ppfc/ocp.hpp"

namespace ppfc::bench {

// one solve of the closed loop, as the controller saw it
struct Instance {
  OcpInput input;
  Eigen::VectorXd warm_start;  // the shifted previous solution
  Eigen::VectorXd mu;          // what the controller applied
  Eigen::VectorXi k_hat;       // the final segment sequence
};

// where the robot model came from (RobotModel does not keep it)
struct RobotSource {
  std::string urdf, base_link, tool_link;
  std::string in_source;  // urdf relative to the source tree, when known
};

struct InstanceSet {
  std::unique_ptr<Ocp> ocp;
  RobotSource robot;
  std::string source;   // the scenario file, or "kinematic"
  int path_offset = 0;  // the recorded path's index of this path's point 0 (trimmed)
  std::vector<Instance> instances;
  // each instance's number in the recorded run, when a subset (else empty)
  std::vector<size_t> recorded_index;
};

// the same instances on the part of the path they use (from the first k0 to
// `margin` points past the last k_hat), indices shifted to it: costs (3) and
// their derivatives are bit for bit those on the whole path, so a handful of
// instances makes a small file (the tests' data)
InstanceSet trimmed(const InstanceSet& set, int margin = 10);

constexpr int kDumpVersion = 2;

void write_dump(const std::string& file, const InstanceSet& set);

// throws std::runtime_error naming the file and line on anything it cannot use
InstanceSet read_dump(const std::string& file);

}  // namespace ppfc::bench
