#include "surface/scan.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/random.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;
constexpr long long kMaxNodes = 4'000'000;
// a camera ray's first hit this much before the node's own point is another
// part of the skin (m): far above rounding, far below any real occluder
constexpr double kOcclusionTolerance = 1e-6;
constexpr double kEdgeInset = 1e-6;  // spacings

[[noreturn]] void fail(const char* key, const std::string& expected, double value) {
  std::ostringstream s;
  s << "scan: " << key << " must be " << expected << ", got " << value;
  throw Error(s.str());
}

void validate_scan(const ScanParams& scan) {
  for (double c : scan.camera_mm) {
    if (!std::isfinite(c)) fail("camera_mm", "finite", c);
  }
  if (!std::isfinite(scan.spacing_mm) || scan.spacing_mm <= 0.0) {
    fail("spacing_mm", "positive and finite", scan.spacing_mm);
  }
  if (!std::isfinite(scan.noise_std_mm) || scan.noise_std_mm < 0.0) {
    fail("noise_std_mm", "non-negative and finite", scan.noise_std_mm);
  }
  if (!(scan.max_incidence_deg >= 0.0 && scan.max_incidence_deg <= 90.0)) {
    fail("max_incidence_deg", "in [0, 90]", scan.max_incidence_deg);
  }
  if (!std::isfinite(scan.normal_radius_mm) || scan.normal_radius_mm < scan.spacing_mm) {
    fail("normal_radius_mm",
         "finite and at least spacing_mm " + std::to_string(scan.spacing_mm) +
             " (a plane fit needs a node's four grid neighbours)",
         scan.normal_radius_mm);
  }
  if (scan.fit == ScanFit::quadric && scan.normal_radius_mm < 1.5 * scan.spacing_mm) {
    fail("normal_radius_mm",
         "at least 1.5 spacing_mm " + std::to_string(1.5 * scan.spacing_mm) +
             " with fit: quadric (six coefficients need a node's eight grid neighbours)",
         scan.normal_radius_mm);
  }
}

// the sample grid in the skin frame's xy plane, node (i, j) at index j nx + i,
// and the rays down the frame's -z from above the whole skin
struct ScanGrid {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0, spacing = 0.0;       // mm
  Eigen::Vector2d lo, hi;                         // the nodes' range, mm
  double start_height = 0.0, max_distance = 0.0;  // m

  int count() const { return nx * ny; }
  int index(int i, int j) const { return j * nx + i; }
  Eigen::Vector2d xy(int i, int j) const {
    return Eigen::Vector2d(x0 + spacing * i, y0 + spacing * j).cwiseMax(lo).cwiseMin(hi);
  }
};

// nodes spacing_mm apart, centred on the truth's extent in the skin frame
ScanGrid scan_grid(const SurfaceQuery& truth, const Eigen::Isometry3d& frame, double spacing_mm) {
  const Eigen::AlignedBox3d box = truth.bounds();
  Eigen::AlignedBox3d local;
  for (int corner = 0; corner < 8; ++corner) {
    local.extend(frame.inverse() *
                 box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  }
  const Eigen::Vector3d lo = local.min() / kMm, hi = local.max() / kMm;
  ScanGrid g;
  g.spacing = spacing_mm;
  const double nx = std::floor((hi.x() - lo.x()) / spacing_mm + 1e-9) + 1.0;
  const double ny = std::floor((hi.y() - lo.y()) / spacing_mm + 1e-9) + 1.0;
  if (nx * ny > static_cast<double>(kMaxNodes)) {
    std::ostringstream s;
    s << "scan: spacing_mm " << spacing_mm << " gives " << nx * ny << " grid nodes, more than "
      << kMaxNodes;
    throw Error(s.str());
  }
  g.nx = static_cast<int>(nx);
  g.ny = static_cast<int>(ny);
  g.x0 = 0.5 * (lo.x() + hi.x()) - 0.5 * spacing_mm * (g.nx - 1);
  g.y0 = 0.5 * (lo.y() + hi.y()) - 0.5 * spacing_mm * (g.ny - 1);
  // nodes on the extent's edge move inside it by kEdgeInset spacings: a ray
  // from above along a vertical side or a sharp rim would meet two faces at
  // once and take either one's normal
  g.lo = lo.head<2>().array() + kEdgeInset * spacing_mm;
  g.hi = hi.head<2>().array() - kEdgeInset * spacing_mm;
  // as the path planner's projection: a margin above the top
  const double height = local.max().z() - local.min().z();
  const double margin = 0.01 + 0.01 * height;
  g.start_height = local.max().z() + margin;
  g.max_distance = height + 2.0 * margin;
  return g;
}

enum class View { sample, grazing, occluded, missed };

struct NodeView {
  View view = View::missed;
  bool facing_away = false;  // grazing with the camera behind the skin's tangent plane
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the true skin, m
  Eigen::Vector3d ray = Eigen::Vector3d::UnitZ();   // unit, from the camera to the point
};

// what the camera sees of the true skin point under node (i, j)
NodeView view_node(const SurfaceQuery& truth, const Eigen::Isometry3d& frame, const ScanGrid& g,
                   const Eigen::Vector3d& camera, double max_incidence, int i, int j) {
  NodeView out;
  // the skin point seen from above
  const Eigen::Vector2d xy = kMm * g.xy(i, j);
  const Eigen::Vector3d origin = frame * Eigen::Vector3d(xy.x(), xy.y(), g.start_height);
  const std::optional<SurfaceHit> top = truth.ray(origin, -frame.linear().col(2), g.max_distance);
  if (!top) return out;
  out.point = top->point;
  // the camera ray's first hit must be that point
  const Eigen::Vector3d to_point = top->point - camera;
  const double distance = to_point.norm();
  out.view = View::occluded;
  if (distance <= kOcclusionTolerance) return out;  // the camera touches the skin
  out.ray = to_point / distance;
  const std::optional<SurfaceHit> first =
      truth.ray(camera, out.ray, distance + kOcclusionTolerance);
  if (first && first->distance < distance - kOcclusionTolerance) return out;
  // the angle between the reversed ray and the outward normal
  const Eigen::Vector3d back = -out.ray;
  const double incidence = std::atan2(back.cross(top->normal).norm(), back.dot(top->normal));
  out.facing_away = back.dot(top->normal) < 0.0;
  out.view = incidence <= max_incidence ? View::sample : View::grazing;
  return out;
}

struct GridSamples {
  Eigen::Matrix3Xd points;  // noisy samples, m, where seen
  std::vector<char> seen;
  int samples = 0, grazing = 0, facing_away = 0, occluded = 0, missed = 0;
};

// every node viewed and given its noise draw in grid order
GridSamples sample_grid(const ScanParams& scan, const SurfaceQuery& truth,
                        const Eigen::Isometry3d& frame, const ScanGrid& g,
                        const Eigen::Vector3d& camera, std::uint64_t seed) {
  GridSamples s;
  s.points = Eigen::Matrix3Xd::Zero(3, g.count());
  s.seen.assign(g.count(), 0);
  Random random(seed);
  const double sigma = kMm * scan.noise_std_mm;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const NodeView v = view_node(truth, frame, g, camera, kDeg * scan.max_incidence_deg, i, j);
      const double noise = sigma * random.normal();
      switch (v.view) {
        case View::sample:
          ++s.samples;
          s.seen[g.index(i, j)] = 1;
          s.points.col(g.index(i, j)) = v.point + noise * v.ray;
          break;
        case View::grazing:
          ++s.grazing;
          s.facing_away += v.facing_away ? 1 : 0;
          break;
        case View::occluded:
          ++s.occluded;
          break;
        case View::missed:
          ++s.missed;
          break;
      }
    }
  }
  return s;
}

// the grid offsets within radius_mm of a node in the grid's plane
std::vector<Eigen::Vector2i> disk_offsets(double radius_mm, double spacing_mm) {
  const double reach2 = (radius_mm / spacing_mm) * (radius_mm / spacing_mm) * (1.0 + 1e-9);
  const int w = static_cast<int>(std::floor(std::sqrt(reach2)));
  std::vector<Eigen::Vector2i> disk;
  for (int dj = -w; dj <= w; ++dj) {
    for (int di = -w; di <= w; ++di) {
      if (di * di + dj * dj <= reach2) disk.emplace_back(di, dj);
    }
  }
  return disk;
}

struct NodePlanes {
  Eigen::Matrix3Xd points;   // samples moved onto their planes, m
  Eigen::Matrix3Xd normals;  // unit, towards the camera
  std::vector<char> fitted;
  std::vector<Eigen::Vector3d> scratch;  // a node's samples, reused
};

// the height over the plane (centre, e1, e2, normal) at the centre of the
// least-squares quadric w = a + b u + c v + d u^2 + e u v + f v^2 through
// the samples: a; none when the samples do not determine it
std::optional<double> quadric_height(const std::vector<Eigen::Vector3d>& local) {
  if (local.size() < 6) return std::nullopt;
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  for (const Eigen::Vector3d& p : local) {
    Eigen::Matrix<double, 6, 1> row;
    row << 1.0, p.x(), p.y(), p.x() * p.x(), p.x() * p.y(), p.y() * p.y();
    normal.noalias() += row * row.transpose();
    rhs += row * p.z();
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(normal);
  const double scale = normal.diagonal().maxCoeff();
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().cwiseAbs().minCoeff() > 1e-12 * scale)) {
    return std::nullopt;
  }
  return ldlt.solve(rhs)(0);
}

// the least-squares plane through the samples in the disk around node k (PCA
// of their scatter, in coordinates relative to the node): its normal, turned
// towards the camera, and the node moved onto it (fit: quadric, onto the
// quadric over it, the plane where that is not determined); false when the
// samples are fewer than three or on a line
bool fit_plane(const GridSamples& s, const ScanGrid& g, const std::vector<Eigen::Vector2i>& disk,
               int i, int j, const Eigen::Vector3d& camera, ScanFit fit, NodePlanes& planes) {
  const int k = g.index(i, j);
  const Eigen::Vector3d centre = s.points.col(k);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  std::vector<Eigen::Vector3d>& around = planes.scratch;
  around.clear();
  for (const Eigen::Vector2i& d : disk) {
    const int ii = i + d.x(), jj = j + d.y();
    if (ii < 0 || jj < 0 || ii >= g.nx || jj >= g.ny || !s.seen[g.index(ii, jj)]) continue;
    const Eigen::Vector3d p = s.points.col(g.index(ii, jj)) - centre;
    sum += p;
    outer.noalias() += p * p.transpose();
    around.push_back(p);
  }
  const int n = static_cast<int>(around.size());
  if (n < 3) return false;
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d scatter = outer / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  if (!(eigen.eigenvalues()(1) > 1e-9 * eigen.eigenvalues()(2))) return false;
  Eigen::Vector3d normal = eigen.eigenvectors().col(0).normalized();
  if (normal.dot(camera - centre) < 0.0) normal = -normal;
  planes.normals.col(k) = normal;
  planes.points.col(k) = centre + mean.dot(normal) * normal;
  if (fit == ScanFit::quadric) {
    // the samples in the plane's frame: u, v along it from the node, w out of it
    const Eigen::Vector3d e1 = eigen.eigenvectors().col(2), e2 = normal.cross(e1);
    for (Eigen::Vector3d& p : around) p = Eigen::Vector3d(p.dot(e1), p.dot(e2), p.dot(normal));
    if (const std::optional<double> w = quadric_height(around)) {
      planes.points.col(k) = centre + *w * normal;
    }
  }
  return true;
}

NodePlanes fit_planes(const GridSamples& s, const ScanGrid& g, double radius_mm,
                      const Eigen::Vector3d& camera, ScanFit fit) {
  const std::vector<Eigen::Vector2i> disk = disk_offsets(radius_mm, g.spacing);
  NodePlanes planes;
  planes.points = Eigen::Matrix3Xd::Zero(3, g.count());
  planes.normals = Eigen::Matrix3Xd::Zero(3, g.count());
  planes.fitted.assign(g.count(), 0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (s.seen[g.index(i, j)])
        planes.fitted[g.index(i, j)] = fit_plane(s, g, disk, i, j, camera, fit, planes);
    }
  }
  return planes;
}

// two triangles per cell whose four corners have planes, counter-clockwise
// about the skin frame's z; vertices are the nodes they use, in grid order
TriangleMesh grid_mesh(const NodePlanes& planes, const ScanGrid& g) {
  const auto corners = [&](int i, int j) {
    return std::array<int, 4>{g.index(i, j), g.index(i + 1, j), g.index(i + 1, j + 1),
                              g.index(i, j + 1)};
  };
  const auto complete = [&](const std::array<int, 4>& c) {
    return std::all_of(c.begin(), c.end(), [&](int k) { return planes.fitted[k] != 0; });
  };
  // the nodes the complete cells use
  std::vector<int> vertex(g.count(), -1);
  for (int j = 0; j + 1 < g.ny; ++j) {
    for (int i = 0; i + 1 < g.nx; ++i) {
      const std::array<int, 4> c = corners(i, j);
      if (complete(c)) {
        for (int k : c) vertex[k] = 0;
      }
    }
  }
  int count = 0;
  for (int& v : vertex) {
    if (v == 0) v = count++;
  }
  TriangleMesh mesh;
  mesh.vertices.resize(3, count);
  mesh.normals.resize(3, count);
  for (int k = 0; k < g.count(); ++k) {
    if (vertex[k] < 0) continue;
    mesh.vertices.col(vertex[k]) = planes.points.col(k);
    mesh.normals.col(vertex[k]) = planes.normals.col(k);
  }
  // the faces
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j + 1 < g.ny; ++j) {
    for (int i = 0; i + 1 < g.nx; ++i) {
      const std::array<int, 4> c = corners(i, j);
      if (!complete(c)) continue;
      faces.emplace_back(vertex[c[0]], vertex[c[1]], vertex[c[2]]);
      faces.emplace_back(vertex[c[0]], vertex[c[2]], vertex[c[3]]);
    }
  }
  mesh.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.faces.col(f) = faces[f];
  return mesh;
}

// why nothing could be rebuilt, from what the nodes saw
std::string no_surface_reason(const GridSamples& s, int nodes) {
  if (s.samples > 0) {
    return "its " + std::to_string(s.samples) +
           " samples form no grid cell with four sampled corners";
  }
  if (s.missed == nodes) return "no skin lies under the grid";
  const int oblique = s.grazing - s.facing_away;
  if (s.facing_away >= s.occluded && s.facing_away >= oblique) {
    return "the skin it reaches faces away from it: the camera is inside or under the skin";
  }
  if (s.occluded >= oblique) {
    return "another part of the skin is in front of the skin's top: the camera is under or "
           "behind the skin";
  }
  return "it views the skin further than max_incidence_deg from its normal everywhere";
}

Error no_surface_error(const ScanParams& scan, const GridSamples& s, int nodes) {
  std::ostringstream m;
  m.precision(6);
  m << "scan: the camera at (" << scan.camera_mm[0] << ", " << scan.camera_mm[1] << ", "
    << scan.camera_mm[2] << ") mm saw no surface to rebuild: " << no_surface_reason(s, nodes)
    << " (of " << nodes << " grid nodes " << s.samples << " gave a sample, " << s.occluded
    << " were occluded, " << s.grazing << " grazing beyond max_incidence_deg "
    << scan.max_incidence_deg << " of which " << s.facing_away << " face away from the camera, "
    << s.missed << " had no skin under them)";
  return Error(m.str());
}

}  // namespace

SkinScan scan_skin(const ScanParams& scan, const SurfaceQuery& truth,
                   const Eigen::Isometry3d& skin_frame, std::uint64_t seed) {
  validate_scan(scan);
  if (!skin_frame.matrix().allFinite()) throw Error("scan: the skin frame is not finite");
  const ScanGrid grid = scan_grid(truth, skin_frame, scan.spacing_mm);
  const Eigen::Vector3d camera =
      kMm * Eigen::Vector3d(scan.camera_mm[0], scan.camera_mm[1], scan.camera_mm[2]);
  // the samples, their planes, the mesh over them
  const GridSamples samples = sample_grid(scan, truth, skin_frame, grid, camera, seed);
  const NodePlanes planes = fit_planes(samples, grid, scan.normal_radius_mm, camera, scan.fit);
  SkinScan out;
  out.surface = grid_mesh(planes, grid);
  if (out.surface.face_count() == 0) throw no_surface_error(scan, samples, grid.count());
  validate_mesh(out.surface, "scanned skin");
  out.grid_nodes = grid.count();
  out.samples = samples.samples;
  out.grazing = samples.grazing;
  out.occluded = samples.occluded;
  out.missed = samples.missed;
  return out;
}

}  // namespace ppfc::app
