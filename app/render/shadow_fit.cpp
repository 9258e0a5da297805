#include "render/shadow_fit.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfc::app {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kInfinite = std::numeric_limits<double>::infinity();
// the frustum's steps: a quarter octave of shadowScale, at most 16x narrower than the model's
constexpr double kStep = 0.8408964152537145;  // 2^(-1/4)
constexpr int kMaxSteps = 16;
// the rays from the camera: a grid over the picture
constexpr int kColumns = 48, kRows = 27;
// m: where a ray to the light starts off the surface it leaves
constexpr double kLeave = 1e-4;
// the points of each edge of the table's bottom outline whose shadow on the floor is looked for
constexpr int kOutlinePoints = 8;

Vector3d vec(const float* v) { return Vector3d(v[0], v[1], v[2]); }

Matrix3d rotation_of(const float* mat) {
  Matrix3d r;
  for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = mat[i];
  return r;
}

// the light's view as MuJoCo's renderer sets it (mjr_orthoVec, mjr_lookAt):
// its axes s (right), u (up) and f (forward)
struct LightFrame {
  Vector3d pos, s, u, f;
  explicit LightFrame(const mjvLight& light) : pos(vec(light.pos)) {
    f = vec(light.dir).normalized();
    Vector3d up = f.cross(Vector3d(-1, 0, 0));
    if (up.squaredNorm() <= 0.01) up = f.cross(Vector3d(0, 1, 0));
    s = f.cross(up.normalized()).normalized();
    u = s.cross(f).normalized();
  }
  // the depth of p along the axis, and the larger |tan| of its angle off the axis along s or u
  double depth(const Vector3d& p) const { return (p - pos).dot(f); }
  double extent(const Vector3d& p) const {
    const Vector3d d = p - pos;
    const double z = d.dot(f);
    return z > 0 ? std::max(std::abs(d.dot(s)), std::abs(d.dot(u))) / z : kInfinite;
  }
};

// where the ray from origin along direction enters the box (centre, rotation,
// half sizes), 0 from inside it, -1 if it misses (the slab test)
double ray_box(const Vector3d& origin, const Vector3d& direction, const Vector3d& centre,
               const Matrix3d& rotation, const Vector3d& half) {
  const Vector3d p = rotation.transpose() * (origin - centre);
  const Vector3d d = rotation.transpose() * direction;
  double t0 = 0.0, t1 = kInfinite;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d(k)) < 1e-12) {
      if (std::abs(p(k)) > half(k)) return -1.0;
      continue;
    }
    const double ta = (-half(k) - p(k)) / d(k), tb = (half(k) - p(k)) / d(k);
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
    if (t0 > t1) return -1.0;
  }
  return t0;
}

mjvGeom* scene_geom(mjvScene& scene, int geom) {
  for (int i = 0; i < scene.ngeom; ++i) {
    if (scene.geoms[i].objtype == mjOBJ_GEOM && scene.geoms[i].objid == geom) {
      return &scene.geoms[i];
    }
  }
  return nullptr;
}

}  // namespace

// the camera's view as mjr_render sets it (the eyes' average, the viewport's
// aspect), without its far plane
struct ShadowFit::Frustum {
  Vector3d pos, right, up, forward;
  double near, left, right_edge, bottom, top;
  Frustum(const mjvScene& scene, double aspect) {
    const mjvGLCamera c = mjv_averageCamera(&scene.camera[0], &scene.camera[1]);
    pos = vec(c.pos);
    forward = vec(c.forward).normalized();
    up = vec(c.up).normalized();
    right = forward.cross(up).normalized();
    near = c.frustum_near;
    const double half_width = 0.5 * aspect * (c.frustum_top - c.frustum_bottom);
    left = c.frustum_center - half_width;
    right_edge = c.frustum_center + half_width;
    bottom = c.frustum_bottom;
    top = c.frustum_top;
  }
  bool holds(const Vector3d& p) const {
    const Vector3d d = p - pos;
    const double z = d.dot(forward);
    if (z <= 0) return false;
    const double x = d.dot(right) * near / z, y = d.dot(up) * near / z;
    return x >= left && x <= right_edge && y >= bottom && y <= top;
  }
  // the ray through the centre of grid cell (i, j), unit length
  Vector3d ray(int i, int j) const {
    const double x = left + (i + 0.5) / kColumns * (right_edge - left);
    const double y = bottom + (j + 0.5) / kRows * (top - bottom);
    return (x * right + y * up + near * forward).normalized();
  }
  // a grid cell's size at distance 1
  double cell() const {
    return std::max((right_edge - left) / kColumns, (top - bottom) / kRows) / near;
  }
};

ShadowFit::ShadowFit(const mjModel* model)
    : model_(model),
      table_(mj_name2id(model, mjOBJ_GEOM, "table")),
      floor_z_(kInfinite),
      default_scale_(model->vis.map.shadowscale) {
  if (table_ >= 0 && model->geom_type[table_] != mjGEOM_BOX) table_ = -1;
  for (int i = 0; i < model->ngeom; ++i) {
    if (model->geom_type[i] == mjGEOM_PLANE) {
      floor_z_ = std::min(floor_z_, static_cast<double>(model->geom_pos[3 * i + 2]));
    }
    if (model->geom_type[i] != mjGEOM_MESH) continue;
    // a mesh (the skin's) by the box of its vertices, in its frame
    const int mesh = model->geom_dataid[i];
    const float* v = model->mesh_vert + 3 * model->mesh_vertadr[mesh];
    Vector3d lo = Vector3d::Constant(kInfinite), hi = -lo;
    for (int k = 0; k < model->mesh_vertnum[mesh]; ++k) {
      lo = lo.cwiseMin(vec(v + 3 * k));
      hi = hi.cwiseMax(vec(v + 3 * k));
    }
    skin_boxes_.push_back({i, 0.5 * (lo + hi), 0.5 * (hi - lo)});
  }
  if (!std::isfinite(floor_z_)) floor_z_ = -1e3;
}

// the first geom the ray meets (drawn groups 0-2, meshes by their box), not of exclude_body
ShadowFit::Hit ShadowFit::first_hit(const mjData* data, const Vector3d& from,
                                    const Vector3d& direction, int exclude_body) const {
  Hit hit;
  const auto take = [&](double t, int body) {
    if (t >= 0 && (hit.distance < 0 || t < hit.distance)) hit = {t, body};
  };
  for (int i = 0; i < model_->ngeom; ++i) {
    const int body = model_->geom_bodyid[i];
    const int type = model_->geom_type[i];
    if (body == exclude_body || model_->geom_group[i] > 2 || model_->geom_rgba[4 * i + 3] == 0 ||
        type == mjGEOM_MESH || type == mjGEOM_HFIELD) {
      continue;
    }
    take(mju_rayGeom(data->geom_xpos + 3 * i, data->geom_xmat + 9 * i, model_->geom_size + 3 * i,
                     from.data(), direction.data(), type),
         body);
  }
  for (const SkinBox& box : skin_boxes_) {
    const int body = model_->geom_bodyid[box.geom];
    if (body == exclude_body) continue;
    Matrix3d rotation;
    for (int k = 0; k < 9; ++k) rotation(k / 3, k % 3) = data->geom_xmat[9 * box.geom + k];
    const Vector3d centre =
        Eigen::Map<const Vector3d>(data->geom_xpos + 3 * box.geom) + rotation * box.centre;
    take(ray_box(from, direction, centre, rotation, box.half), body);
  }
  return hit;
}

// the largest extent (LightFrame::extent) of the shadowed points the camera sees, each widened
// by its grid cell
double ShadowFit::shadowed_extent(const mjData* data, const mjvLight& light,
                                  const Frustum& view) const {
  const LightFrame frame(light);
  double extent = 0.0;
  for (int j = 0; j < kRows; ++j) {
    for (int i = 0; i < kColumns; ++i) {
      const Vector3d ray = view.ray(i, j);
      const Hit seen = first_hit(data, view.pos, ray, -1);
      if (seen.distance < 0) continue;
      const Vector3d p = view.pos + seen.distance * ray;
      const double depth = frame.depth(p);
      if (depth <= 0) return kInfinite;
      // in the shadow of another body: on the way to the light something else stands
      const Vector3d to_light = frame.pos - p;
      const Hit blocker =
          first_hit(data, p + kLeave * to_light.normalized(), to_light.normalized(), seen.body);
      if (blocker.distance < 0 || blocker.distance > to_light.norm()) continue;
      extent = std::max(extent, frame.extent(p) + seen.distance * view.cell() / depth);
    }
  }
  return extent;
}

// whether the camera sees the table's shadow on the floor: the ring between
// its outline and that outline seen from the light on the floor, where the
// table does not hide it
bool ShadowFit::table_shadow_seen(const mjvGeom& table, const mjvLight& light,
                                  const Frustum& view) const {
  const Matrix3d rotation = rotation_of(table.mat);
  const Vector3d centre = vec(table.pos), light_pos = vec(light.pos), half = vec(table.size);
  const Vector3d corners[4] = {centre + rotation * Vector3d(-half.x(), -half.y(), -half.z()),
                               centre + rotation * Vector3d(half.x(), -half.y(), -half.z()),
                               centre + rotation * Vector3d(half.x(), half.y(), -half.z()),
                               centre + rotation * Vector3d(-half.x(), half.y(), -half.z())};
  for (int edge = 0; edge < 4; ++edge) {
    for (int j = 0; j < kOutlinePoints; ++j) {
      const Vector3d b = corners[edge] + (static_cast<double>(j) / kOutlinePoints) *
                                             (corners[(edge + 1) % 4] - corners[edge]);
      if (b.z() >= light_pos.z()) return true;
      const Vector3d shadow =
          light_pos + (floor_z_ - light_pos.z()) / (b.z() - light_pos.z()) * (b - light_pos);
      const Vector3d below(b.x(), b.y(), floor_z_);
      for (const Vector3d& p : {shadow, Vector3d(0.5 * (shadow + below))}) {
        const double t = ray_box(view.pos, p - view.pos, centre, rotation, half);
        if (view.holds(p) && (t < 0 || t > 1)) return true;
      }
    }
  }
  return false;
}

float ShadowFit::fit(const mjData* data, mjvScene& scene, double aspect) const {
  if (!scene.flags[mjRND_SHADOW]) return default_scale_;
  const Frustum view(scene, aspect);
  mjvGeom* table = table_ >= 0 ? scene_geom(scene, table_) : nullptr;
  // seen from above its top and inside its outline, the table shows its top alone
  bool table_hidden = false;
  if (table) {
    const Vector3d p = rotation_of(table->mat).transpose() * (view.pos - vec(table->pos));
    table_hidden = p.z() > table->size[2] && std::abs(p.x()) < table->size[0] &&
                   std::abs(p.y()) < table->size[1];
  }
  double scale = 0.0;
  for (int i = 0; i < scene.nlight; ++i) {
    const mjvLight& light = scene.lights[i];
    if (!light.castshadow) continue;
    if (light.directional || light.cutoff <= 0) return default_scale_;  // not fitted here
    if (table_hidden && table_shadow_seen(*table, light, view)) return default_scale_;
    const double extent = shadowed_extent(data, light, view);
    if (!std::isfinite(extent)) return default_scale_;
    scale = std::max(scale, std::atan(extent) * 180.0 / M_PI / light.cutoff);
  }
  double fitted = default_scale_;
  for (int k = 0; k < kMaxSteps && fitted * kStep >= scale; ++k) fitted *= kStep;
  if (fitted >= default_scale_) return default_scale_;
  if (table_hidden) {
    // the table as its top face: a plane there, of its size and material
    for (int a = 0; a < 3; ++a) table->pos[a] += table->size[2] * table->mat[3 * a + 2];
    table->type = mjGEOM_PLANE;
    table->dataid = -1;
  }
  return static_cast<float>(fitted);
}

}  // namespace ppfc::app
