// The plant's rangefinder: the geoms mj_ray tests, their boxes, and the
// range of one ray or a spot of rays, as MuJoCo 2.2's rangefinder measures it
// (the rest of the plant: plant.cpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "ppfc/error.hpp"
#include "sim/plant.hpp"

namespace ppfc::app {

// mj_ray's geoms for the rangefinder (engine_ray.c's ray_eliminate with
// the sensor's arguments: static geoms included, no group mask, the
// site's body excluded, invisible ones left out)
void Plant::find_ray_geoms() {
  const mjModel* m = model_.get();
  for (int g = 0; g < m->ngeom; ++g) {
    const int material = m->geom_matid[g];
    const bool invisible =
        material < 0 ? m->geom_rgba[4 * g + 3] == 0 : m->mat_rgba[4 * material + 3] == 0;
    if (m->geom_bodyid[g] == m->site_bodyid[rangefinder_site_] || invisible) continue;
    RayGeom r;
    r.id = g;
    const int body = m->geom_bodyid[g];
    r.on_skin = body == skin_body_ && skin_mocap_ >= 0;
    if (r.on_skin) {
      r.skin = static_cast<int>(std::find(skin_geoms_.begin(), skin_geoms_.end(), g) -
                                skin_geoms_.begin());
    }
    r.boxed = m->geom_type[g] == mjGEOM_MESH && m->body_weldid[body] == 0 &&
              (m->body_mocapid[body] < 0 || r.on_skin);
    ray_geoms_.push_back(r);
  }
  mesh_rays_ = MeshRays(*m);
  met_boxes_.reserve(ray_geoms_.size());
}

// a static mesh never moves from where mj_forward put it: its box in the
// world, a little larger than the oriented box mj_rayMesh tests first, so
// that rounding never skips a mesh MuJoCo would test; the skin's boxes where
// the last reset put the skin
void Plant::place_ray_boxes() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  constexpr double kMargin = 1e-6;  // m
  std::vector<Eigen::AlignedBox3d> skin, still;
  unboxed_.clear();
  skin_boxed_.clear();
  still_boxed_.clear();
  for (std::size_t i = 0; i < ray_geoms_.size(); ++i) {
    RayGeom& r = ray_geoms_[i];
    if (!r.boxed) {
      unboxed_.push_back(static_cast<int>(i));
      continue;
    }
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d->geom_xmat +
                                                                                  9 * r.id);
    const Eigen::Map<const Eigen::Vector3d> centre(d->geom_xpos + 3 * r.id);
    const Eigen::Map<const Eigen::Vector3d> half(m->geom_size + 3 * r.id);
    const Eigen::Vector3d extent = rotation.cwiseAbs() * half + Eigen::Vector3d::Constant(kMargin);
    r.box = Eigen::AlignedBox3d(centre - extent, centre + extent);
    (r.on_skin ? skin : still).push_back(r.box);
    (r.on_skin ? skin_boxed_ : still_boxed_).push_back(static_cast<int>(i));
  }
  skin_boxes_ = BoxTree(skin);
  still_boxes_ = BoxTree(still);
}

// visit(geom, entry) for the static meshes whose boxes, grown by grow, the
// segment p + t v, 0 <= t <= range limit, meets (the skin's where it is
// now), in the order the segment enters them (entry: that t), until visit
// returns false: no hit in a box lies before the segment enters it
template <class Visit>
void Plant::boxed_geoms(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double grow,
                        Visit&& visit) const {
  double inv[3];
  for (int a = 0; a < 3; ++a) inv[a] = v(a) != 0.0 ? 1.0 / v(a) : 0.0;
  // the skin's boxes moved with it since the last reset
  const Eigen::Vector3d p_skin = p - (skin_offset_ - reset_offset_);
  met_boxes_.clear();
  const auto met = [&](const Eigen::Vector3d& from, int ray_geom) {
    const RayGeom& r = ray_geoms_[static_cast<std::size_t>(ray_geom)];
    met_boxes_.emplace_back(BoxTree::entry(r.box, from.data(), v.data(), inv, range_limit_, grow),
                            ray_geom);
  };
  skin_boxes_.segment(p_skin.data(), v.data(), inv, range_limit_, grow,
                      [&](int i) { met(p_skin, skin_boxed_[static_cast<std::size_t>(i)]); });
  still_boxes_.segment(p.data(), v.data(), inv, range_limit_, grow,
                       [&](int i) { met(p, still_boxed_[static_cast<std::size_t>(i)]); });
  std::sort(met_boxes_.begin(), met_boxes_.end());
  for (const auto& [entry, ray_geom] : met_boxes_) {
    const RayGeom& r = ray_geoms_[static_cast<std::size_t>(ray_geom)];
    if (r.on_skin) place_skin_geom(r.skin);
    if (!visit(r.id, entry)) return;
  }
}

double Plant::range() {
  if (!range_current_) {
    place_geoms();
    const mjData* sites = arm_data();
    const mjtNum* xmat = sites->site_xmat + 9 * rangefinder_site_;
    const mjtNum axis[3] = {xmat[2], xmat[5], xmat[8]};
    data_->sensordata[range_adr_] = cast_range(sites->site_xpos + 3 * rangefinder_site_, axis);
    range_current_ = true;
  }
  return data_->sensordata[range_adr_];
}

Plant::SpotRays Plant::spot_rays(double diameter) {
  SpotRays out;
  if (diameter <= 0) {
    out.ranges[0] = range();
    const Eigen::Isometry3d site = site_pose(rangefinder_site_);
    out.axis = site.linear().col(2);
    out.origins[0] = site.translation();
    out.count = 1;
    return out;
  }
  place_geoms();
  const Eigen::Isometry3d site = site_pose(rangefinder_site_);
  out.axis = site.linear().col(2);
  const double radius = diameter / (2.0 * std::sqrt(2.0));
  for (int i = 0; i < kSpotRays; ++i) {
    const double angle = 2.0 * M_PI * i / kSpotRays;
    out.origins[i] =
        site * Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.0);
  }
  out.count = kSpotRays;
  out.ranges = cast_spot(site.translation(), radius, out.origins, out.axis);
  return out;
}

double Plant::spot_range(double diameter) {
  if (diameter <= 0) return range();
  const SpotRays spot = spot_rays(diameter);
  double sum = 0.0;
  int hits = 0;
  for (double r : spot.ranges) {
    if (r < 0) continue;
    sum += r;
    ++hits;
  }
  return hits > 0 ? sum / hits : -1.0;
}

// geom g's distance along v from p as mj_ray measures it, by the geom's type
// (-1: no hit; a mesh's hits beyond limit may count as none)
double Plant::ray_hit(int g, const mjtNum* p, const mjtNum* v, double limit) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  if (m->geom_type[g] == mjGEOM_MESH) return mesh_rays_.cast(m, d, g, p, v, limit);
  if (m->geom_type[g] == mjGEOM_HFIELD) return mj_rayHfield(m, d, g, p, v);
  return mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, p, v,
                     m->geom_type[g]);
}

namespace {

// the nearest of two hits (-1: none)
void keep_nearest(double hit, double& distance) {
  if (hit >= 0 && (hit < distance || distance < 0)) distance = hit;
}

// how far a ray still needs to look: its hit so far, within the range limit
double still_to_look(double distance, double range_limit) {
  return distance >= 0 ? std::min(distance, range_limit) : range_limit;
}

}  // namespace

// mj_sensorPos's rangefinder: mj_ray from the site along its z axis
// (engine_sensor.c, engine_ray.c of MuJoCo 2.2), the same per-geom calls,
// minus the static meshes whose box the ray misses within the range limit
// (those mj_rayMesh would reject on its own box test, or whose hits would
// lie beyond the limit) or enters beyond the nearest hit found (the meshes
// are tested nearest box first); the nearest hit does not depend on their
// order
double Plant::cast_range(const mjtNum* p, const mjtNum* v) const {
  double distance = -1;
  for (int i : unboxed_) {
    const RayGeom& r = ray_geoms_[static_cast<std::size_t>(i)];
    if (r.skin >= 0) place_skin_geom(r.skin);
    keep_nearest(ray_hit(r.id, p, v, range_limit_), distance);
  }
  boxed_geoms(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Vector3d(v[0], v[1], v[2]), 0.0,
              [&](int geom, double entry) {
                if (distance >= 0 && distance < entry) return false;
                keep_nearest(ray_hit(geom, p, v, still_to_look(distance, range_limit_)), distance);
                return true;
              });
  if (distance > range_limit_) return -1;
  // mj_sensorPos's cutoff of a positive sensor
  return range_cutoff_ > 0 ? std::min(range_cutoff_, distance) : distance;
}

// the spot's rays as cast_range casts each, with the static meshes culled
// once for all: a mesh whose box, grown by the spot's radius, the axis
// misses is missed by every ray of the spot, and no ray hits it before the
// axis enters that grown box
std::array<double, Plant::kSpotRays> Plant::cast_spot(
    const Eigen::Vector3d& centre, double radius,
    const std::array<Eigen::Vector3d, kSpotRays>& origins, const Eigen::Vector3d& v) const {
  std::array<double, kSpotRays> distance;
  distance.fill(-1.0);
  for (int i : unboxed_) {
    const RayGeom& r = ray_geoms_[static_cast<std::size_t>(i)];
    if (r.skin >= 0) place_skin_geom(r.skin);
    for (int k = 0; k < kSpotRays; ++k) {
      keep_nearest(ray_hit(r.id, origins[k].data(), v.data(), range_limit_), distance[k]);
    }
  }
  boxed_geoms(centre, v, radius, [&](int geom, double entry) {
    bool found = true;
    for (double x : distance) found = found && x >= 0 && x < entry;
    if (found) return false;
    for (int k = 0; k < kSpotRays; ++k) {
      keep_nearest(
          ray_hit(geom, origins[k].data(), v.data(), still_to_look(distance[k], range_limit_)),
          distance[k]);
    }
    return true;
  });
  for (double& x : distance) {
    if (x > range_limit_) x = -1;
    if (x >= 0 && range_cutoff_ > 0) x = std::min(range_cutoff_, x);
  }
  return distance;
}

void Plant::set_range_limit(double metres) {
  if (!(metres > 0))
    throw Error("plant: the range limit must be positive, found " + std::to_string(metres));
  range_limit_ = metres;
  range_current_ = false;
}

}  // namespace ppfc::app
