#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "metrics/polyline_distance.hpp"

namespace ppfc::app {

struct Registration {
  // dT_r of Section V: the rigid transform applied to the desired path P_d
  // that registers it onto the printed path P
  Eigen::Isometry3d desired_to_printed = Eigen::Isometry3d::Identity();
  std::vector<double> distances;  // each printed point to the registered polyline, m
  // each printed point in the desired path's frame (dT_r's inverse applied):
  // where its distance is measured from
  Eigen::Matrix3Xd registered;
  int iterations = 0;
  bool converged = false;
};

struct IcpOptions {
  int max_iterations = 500;
  // stop when the mean squared distance changes by less than this fraction
  double relative_tolerance = 1e-10;
};

// Point-to-polyline ICP: printed points against the desired polyline's
// segments, each step a closed-form rigid fit (Umeyama, no scaling).
Registration register_printed_path(const Eigen::Matrix3Xd& printed, const PolylineDistance& desired,
                                   const IcpOptions& options = {});

}  // namespace ppfc::app
