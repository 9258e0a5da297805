#include "surface/skin.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "ppfc/error.hpp"
#include "surface/mesh_io.hpp"

namespace ppfc::app {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;
constexpr long long kMaxVertices = 5'000'000;

void require_positive(double value, const char* key) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream s;
    s << "skin: " << key << " must be positive and finite, got " << value;
    throw Error(s.str());
  }
}

void require_non_negative(double value, const char* key) {
  if (!std::isfinite(value) || value < 0.0) {
    std::ostringstream s;
    s << "skin: " << key << " must be non-negative and finite, got " << value;
    throw Error(s.str());
  }
}

void validate_skin(const SkinParams& skin) {
  require_positive(skin.length_mm, "length_mm");
  require_positive(skin.semi_axis_y_mm, "semi_axis_y_mm");
  require_positive(skin.semi_axis_z_mm, "semi_axis_z_mm");
  require_positive(skin.resolution_mm, "resolution_mm");
  require_non_negative(skin.wound_depth_mm, "wound_depth_mm");
  if (skin.bumps < 0) throw Error("skin: bumps must be >= 0, got " + std::to_string(skin.bumps));
  if (skin.bumps > 0) {
    require_positive(skin.bump_width_mm, "bump_width_mm");
    if (!std::isfinite(skin.bump_height_mm)) throw Error("skin: bump_height_mm is not finite");
  }
  if (skin.wound_depth_mm > 0.0) require_positive(skin.wound_radius_mm, "wound_radius_mm");
  if (skin.wound_depth_mm >= skin.semi_axis_z_mm) {
    throw Error("skin: wound_depth_mm must be smaller than semi_axis_z_mm");
  }
}

int grid_count(double extent, double resolution) {
  return std::max(2, static_cast<int>(std::ceil(extent / resolution - 1e-9)) + 1);
}

}  // namespace

double unit_interval(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

SkinShape::SkinShape(const SkinParams& skin, std::uint64_t seed) : skin_(skin) {
  validate_skin(skin_);
  // bump centres on the upper part, a width away from the ends
  std::mt19937_64 engine(seed);
  const double x_half = std::max(0.0, 0.5 * skin_.length_mm - skin_.bump_width_mm);
  const double y_half = 0.6 * skin_.semi_axis_y_mm;
  for (int i = 0; i < skin_.bumps; ++i) {
    const double x = -x_half + 2.0 * x_half * unit_interval(engine);
    const double y = -y_half + 2.0 * y_half * unit_interval(engine);
    bumps_.emplace_back(x, y);
  }
}

double SkinShape::displacement(double x, double y) const {
  double h = 0.0;
  const double inv_var = skin_.bumps > 0 ? 1.0 / (skin_.bump_width_mm * skin_.bump_width_mm) : 0.0;
  for (const Eigen::Vector2d& c : bumps_) {
    const double r2 = (x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y());
    h += skin_.bump_height_mm * std::exp(-0.5 * r2 * inv_var);
  }
  if (skin_.wound_depth_mm > 0.0) {
    const double q = (x * x + y * y) / (skin_.wound_radius_mm * skin_.wound_radius_mm);
    if (q < 1.0) h -= skin_.wound_depth_mm * (1.0 - q) * (1.0 - q) * (1.0 - q);
  }
  return h;
}

Eigen::Vector2d SkinShape::displacement_gradient(double x, double y) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  const double inv_var = skin_.bumps > 0 ? 1.0 / (skin_.bump_width_mm * skin_.bump_width_mm) : 0.0;
  for (const Eigen::Vector2d& c : bumps_) {
    const double dx = x - c.x(), dy = y - c.y();
    const double e = skin_.bump_height_mm * std::exp(-0.5 * (dx * dx + dy * dy) * inv_var);
    g -= e * inv_var * Eigen::Vector2d(dx, dy);
  }
  if (skin_.wound_depth_mm > 0.0) {
    const double inv_r2 = 1.0 / (skin_.wound_radius_mm * skin_.wound_radius_mm);
    const double q = (x * x + y * y) * inv_r2;
    // d/dx of -D (1 - q)^3 = 6 D (1 - q)^2 x / R^2
    if (q < 1.0)
      g += 6.0 * skin_.wound_depth_mm * (1.0 - q) * (1.0 - q) * inv_r2 * Eigen::Vector2d(x, y);
  }
  return g;
}

Eigen::Vector3d SkinShape::point(double x, double theta) const {
  const double y = skin_.semi_axis_y_mm * std::cos(theta);
  return {x, y, skin_.semi_axis_z_mm * std::sin(theta) + displacement(x, y)};
}

Eigen::Vector3d SkinShape::normal(double x, double theta) const {
  const double a = skin_.semi_axis_y_mm, b = skin_.semi_axis_z_mm;
  const double c = std::cos(theta), s = std::sin(theta);
  const Eigen::Vector2d g = displacement_gradient(x, a * c);
  // dS/dtheta = (0, -a s, b c - a s h_y), dS/dx = (1, 0, h_x)
  const Eigen::Vector3d n(-a * s * g.x(), b * c - a * s * g.y(), a * s);
  return n.normalized();
}

namespace {

// vertices, normals and faces as they are added
struct MeshBuilder {
  std::vector<Eigen::Vector3d> vertices, normals;
  std::vector<Eigen::Vector3i> faces;

  int add_vertex(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
    vertices.push_back(v);
    normals.push_back(n);
    return static_cast<int>(vertices.size()) - 1;
  }
  void add_face(int a, int b, int c) { faces.emplace_back(a, b, c); }

  TriangleMesh mesh() const {
    TriangleMesh m;
    m.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
    m.normals.resize(3, m.vertices.cols());
    m.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      m.vertices.col(v) = vertices[v];
      m.normals.col(v) = normals[v];
    }
    for (std::size_t f = 0; f < faces.size(); ++f) m.faces.col(f) = faces[f];
    return m;
  }
};

// the grid of the skin: nx values of x, nt of theta (shell), ny of y (bottom)
struct SkinGrid {
  int nx, nt, ny;
  double length;

  double x(int i) const { return -0.5 * length + length * i / (nx - 1); }
  double theta(int j) const { return M_PI * j / (nt - 1); }
  int shell(int i, int j) const { return i * nt + j; }
};

// vertex (i, j) at x_i, theta_j with the analytic normal; (dS/dtheta) x
// (dS/dx) points out, so (i, j), (i, j + 1), (i + 1, j) winds outwards
void add_shell(MeshBuilder& b, const SkinShape& shape, const SkinGrid& g) {
  for (int i = 0; i < g.nx; ++i) {
    for (int j = 0; j < g.nt; ++j) {
      b.add_vertex(kMm * shape.point(g.x(i), g.theta(j)), shape.normal(g.x(i), g.theta(j)));
    }
  }
  for (int i = 0; i + 1 < g.nx; ++i) {
    for (int j = 0; j + 1 < g.nt; ++j) {
      b.add_face(g.shell(i, j), g.shell(i, j + 1), g.shell(i + 1, j));
      b.add_face(g.shell(i + 1, j), g.shell(i, j + 1), g.shell(i + 1, j + 1));
    }
  }
}

// the bottom at mid-height: rows of ny points from the shell's theta = 0
// vertex (y = a) to its theta = pi vertex (y = -a), facing -z; returns the
// index of bottom point (i, k)
std::vector<int> add_bottom(MeshBuilder& b, const SkinGrid& g) {
  std::vector<int> index(static_cast<std::size_t>(g.nx) * g.ny);
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  for (int i = 0; i < g.nx; ++i) {
    const Eigen::Vector3d first = b.vertices[g.shell(i, 0)],
                          last = b.vertices[g.shell(i, g.nt - 1)];
    for (int k = 0; k < g.ny; ++k) {
      // the ends are the shell's own positions, exactly
      const double s = static_cast<double>(k) / (g.ny - 1);
      const Eigen::Vector3d p = k == 0          ? first
                                : k == g.ny - 1 ? last
                                                : Eigen::Vector3d(first + s * (last - first));
      index[i * g.ny + k] = b.add_vertex(p, down);
    }
  }
  for (int i = 0; i + 1 < g.nx; ++i) {
    for (int k = 0; k + 1 < g.ny; ++k) {
      const int p = index[i * g.ny + k], q = index[(i + 1) * g.ny + k];
      b.add_face(p, q, p + 1);
      b.add_face(q, q + 1, p + 1);
    }
  }
  return index;
}

// an end cap: the end's shell row and bottom row again, fanned around a
// point inside the section
void add_cap(MeshBuilder& b, const SkinGrid& g, const std::vector<int>& bottom, int end,
             double centre_z) {
  const int i = end == 0 ? 0 : g.nx - 1;
  const Eigen::Vector3d outward(end == 0 ? -1.0 : 1.0, 0.0, 0.0);
  // the loop: over the top from y = a to y = -a, back along the bottom
  std::vector<int> loop;
  for (int j = 0; j < g.nt; ++j) loop.push_back(b.add_vertex(b.vertices[g.shell(i, j)], outward));
  for (int k = g.ny - 2; k >= 1; --k) {
    loop.push_back(b.add_vertex(b.vertices[bottom[i * g.ny + k]], outward));
  }
  const int centre = b.add_vertex(Eigen::Vector3d(kMm * g.x(i), 0.0, centre_z), outward);
  for (std::size_t m = 0; m < loop.size(); ++m) {
    const int p = loop[m], q = loop[(m + 1) % loop.size()];
    if (end == 1) {
      b.add_face(centre, p, q);
    } else {
      b.add_face(centre, q, p);
    }
  }
}

}  // namespace

TriangleMesh generate_skin(const SkinParams& skin, std::uint64_t seed) {
  const SkinShape shape(skin, seed);
  const SkinGrid grid{
      grid_count(skin.length_mm, skin.resolution_mm),
      grid_count(M_PI * std::max(skin.semi_axis_y_mm, skin.semi_axis_z_mm), skin.resolution_mm),
      grid_count(2.0 * skin.semi_axis_y_mm, skin.resolution_mm), skin.length_mm};
  const long long count = static_cast<long long>(grid.nx) * (grid.nt + grid.ny);
  if (count > kMaxVertices) {
    std::ostringstream s;
    s << "skin: resolution_mm " << skin.resolution_mm << " gives about " << count
      << " vertices, more than " << kMaxVertices;
    throw Error(s.str());
  }
  MeshBuilder builder;
  add_shell(builder, shape, grid);
  const std::vector<int> bottom = add_bottom(builder, grid);
  add_cap(builder, grid, bottom, 0, kMm * skin.semi_axis_z_mm / 3.0);
  add_cap(builder, grid, bottom, 1, kMm * skin.semi_axis_z_mm / 3.0);
  TriangleMesh mesh = builder.mesh();
  validate_mesh(mesh, "generated skin");
  return mesh;
}

TriangleMesh skin_mesh(const SkinParams& skin, std::uint64_t seed) {
  if (skin.source == SkinSource::mesh) return load_mesh(skin.mesh, skin.mesh_scale);
  return generate_skin(skin, seed);
}

Eigen::Matrix3d rotation_zyx_deg(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy[2] * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1] * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0] * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d skin_pose(const SkinParams& skin) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation_zyx_deg(skin.orientation_deg);
  t.translation() =
      kMm * Eigen::Vector3d(skin.position_mm[0], skin.position_mm[1], skin.position_mm[2]);
  return t;
}

Eigen::Isometry3d calibration_error(const CalibrationErrorParams& calibration,
                                    const Eigen::Vector3d& pivot) {
  const Eigen::Matrix3d r = rotation_zyx_deg(calibration.rotation_deg);
  const Eigen::Vector3d t(calibration.translation_mm[0], calibration.translation_mm[1],
                          calibration.translation_mm[2]);
  // x -> r (x - pivot) + pivot + t
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r;
  out.translation() = pivot - r * pivot + kMm * t;
  return out;
}

}  // namespace ppfc::app
