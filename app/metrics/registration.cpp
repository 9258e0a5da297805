#include "metrics/registration.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "ppfc/error.hpp"

namespace ppfc::app {

Registration register_printed_path(const Eigen::Matrix3Xd& printed, const PolylineDistance& desired,
                                   const IcpOptions& options) {
  if (printed.cols() < 3) throw Error("registration: needs at least 3 printed points");
  Registration out;
  const Eigen::Index n = printed.cols();
  // x maps printed points into the desired path's frame; dT_r is its inverse
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  Eigen::Matrix3Xd moved(3, n), targets(3, n);
  out.distances.resize(n);
  // each point's last closest segment: the moved point's distance to it
  // bounds the search for the next
  std::vector<int> segment(static_cast<std::size_t>(n), -1);
  const Eigen::Matrix3Xd& v = desired.vertices();
  double previous = INFINITY;
  for (out.iterations = 0; out.iterations < options.max_iterations; ++out.iterations) {
    // correspondences: closest points on the segments
    double mean_sq = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      moved.col(i) = x * printed.col(i);
      int& k = segment[static_cast<std::size_t>(i)];
      const PolylinePoint c =
          k < 0 ? desired.closest(moved.col(i))
                : desired.closest(
                      moved.col(i),
                      (closest_on_segment(v.col(k), v.col(k + 1), moved.col(i)) - moved.col(i))
                          .norm());
      k = c.segment;
      targets.col(i) = c.point;
      out.distances[i] = c.distance;
      mean_sq += c.distance * c.distance;
    }
    mean_sq /= n;
    if (std::abs(previous - mean_sq) <= options.relative_tolerance * mean_sq || mean_sq < 1e-24) {
      out.converged = true;
      break;
    }
    previous = mean_sq;
    // the rigid motion that best takes them onto their correspondences
    const Eigen::Matrix4d step = Eigen::umeyama(moved, targets, false);
    x = Eigen::Isometry3d(step) * x;
  }

  out.desired_to_printed = x.inverse();
  // converged: the last correspondences are those of the final x already
  if (!out.converged) {
    for (Eigen::Index i = 0; i < n; ++i) {
      moved.col(i) = x * printed.col(i);
      out.distances[i] = desired.closest(moved.col(i)).distance;
    }
  }
  out.registered = std::move(moved);
  return out;
}

}  // namespace ppfc::app
