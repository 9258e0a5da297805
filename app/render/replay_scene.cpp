#include "render/replay_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ppfc/error.hpp"
#include "render/image.hpp"
#include "render/view_fit.hpp"
#include "sim/scene.hpp"

namespace ppfc::app {

namespace {

constexpr int kMaxBeads = 20000;
constexpr int kMaxPathLines = 6000;
constexpr int kMaxEdgeLines = 1000;  // the print region's edge
// the print head's geoms that hide the print (scenes/panda_printhead.xml)
// and how opaque every view draws them
constexpr const char* kHeadGeoms[] = {"barrel", "cone", "sensor_housing"};
constexpr float kHeadOpacity = 0.3f;
// faces of the skin's one mesh (MuJoCo 2.2 loads STL files of up to 200000)
constexpr int kRenderSkinFaces = 150000;
// m: how far from the drawn path line a point of the intended path may lie
// (a twentieth of a pixel of the closest camera)
constexpr double kPathTolerance = 5e-6;
// m: the largest pixel (at the print) of a view that draws the path's line
constexpr double kPathLinePixel = 0.5e-3;

// the polyline's points whose distance from the chord between the points
// kept around them is above tolerance (Douglas and Peucker)
Eigen::Matrix3Xd simplified(const Eigen::Matrix3Xd& p, double tolerance) {
  const Eigen::Index n = p.cols();
  if (n < 3) return p;
  std::vector<bool> keep(static_cast<std::size_t>(n), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> spans = {{0, n - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    double worst = 0.0;
    Eigen::Index at = -1;
    for (Eigen::Index k = a + 1; k < b; ++k) {
      const Eigen::Vector3d ab = p.col(b) - p.col(a), ak = p.col(k) - p.col(a);
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0 ? std::clamp(ab.dot(ak) / len2, 0.0, 1.0) : 0.0;
      const double d = (ak - t * ab).norm();
      if (d > worst) worst = d, at = k;
    }
    if (at < 0 || worst <= tolerance) continue;
    keep[static_cast<std::size_t>(at)] = true;
    spans.push_back({a, at});
    spans.push_back({at, b});
  }
  Eigen::Matrix3Xd out(3, std::count(keep.begin(), keep.end(), true));
  for (Eigen::Index k = 0, j = 0; k < n; ++k) {
    if (keep[static_cast<std::size_t>(k)]) out.col(j++) = p.col(k);
  }
  return out;
}

double degrees(double radians) { return radians * 180.0 / M_PI; }

// a free camera looking at p
mjvCamera camera_at(const Eigen::Vector3d& p, double distance, double azimuth, double elevation) {
  mjvCamera c;
  mjv_defaultCamera(&c);
  c.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) c.lookat[i] = p(i);
  c.distance = distance;
  c.azimuth = azimuth;
  c.elevation = elevation;
  return c;
}

// the azimuth looking from the side of the print area away from where the
// print head ends, which then stands behind the bead instead of in front of it
double azimuth_away_from_head(const Eigen::Vector3d& centre, const Eigen::Vector3d& head) {
  Eigen::Vector2d away = (head - centre).head<2>();
  if (away.norm() < 1e-6) away = Eigen::Vector2d(-1.0, 0.0);
  return degrees(std::atan2(away.y(), away.x()));
}

std::string fixed(const char* format, double value) {
  if (!std::isfinite(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

const std::vector<std::string>& view_names() {
  static const std::vector<std::string> names = {"closeup", "wide", "follow"};
  return names;
}

View make_view(const std::string& name, const Replay& replay, const ReplayState& state) {
  const Eigen::Matrix3Xd& path = replay.setup().path_points;
  const Eigen::Vector3d lo = path.rowwise().minCoeff(), hi = path.rowwise().maxCoeff();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const double extent = std::max((hi - lo).norm(), 0.01);
  const Eigen::Vector3d head = replay.trace().back().p;
  // every view sees through the print head, whose 40 mm barrel and 16 mm
  // sensor housing would hide a print smaller than them
  if (name == "closeup") {
    return {
        camera_at(centre, std::max(0.1, 1.7 * extent), azimuth_away_from_head(centre, head), -55),
        true, true};
  }
  if (name == "wide") {
    return {camera_at(Eigen::Vector3d(0.5 * centre.x(), 0.5 * centre.y(), 0.3), 1.45, 140, -22),
            false, true};
  }
  if (name == "follow") {
    // at the nozzle from the close-up's side, low enough (30 deg) to see the
    // bead beside and before the nozzle under the barrel (its bottom 14 mm
    // above the nozzle)
    return {camera_at(state.tool, std::max(0.15, 2.0 * extent),
                      azimuth_away_from_head(centre, head), -30),
            false, true};
  }
  throw Error("render: unknown camera '" + name + "', expected closeup, wide or follow");
}

ReplayScene::ReplayScene(const Replay& replay, int width, int height, Quality quality)
    : replay_(replay), width_(width), height_(height), quality_(quality) {
  // the run's scene: its MJCF and the skin's mesh, the rangefinder where the
  // run put it; the skin in one mesh (tiles keep rays cheap, not pictures)
  const RunSetup& setup = replay.setup();
  SceneLayout layout;
  layout.movable_skin = setup.scene.movable_skin;
  layout.rangefinder_offset = setup.scene.rangefinder_offset;
  layout.rangefinder_direction = setup.scene.rangefinder_direction;
  layout.skin_tile_faces = kRenderSkinFaces;
  model_ = load_scene(setup.scene.mjcf, setup.skin_stl, layout);
  // the intended path's line, its points within a sub-pixel distance of
  // the line through its others left out (a line is a geom to draw)
  const IntendedPath& intended = setup.intended;
  const Eigen::Matrix3Xd above = intended.points + 0.5e-3 * intended.normals;
  // a print in pieces: a line per piece, none over the links between them
  if (setup.pieces.empty()) path_lines_.push_back(simplified(above, kPathTolerance));
  for (const PieceSpan& piece : setup.pieces) {
    path_lines_.push_back(simplified(above.middleCols(piece.first, piece.count), kPathTolerance));
  }
  // the region's edge just above the skin, lifted along the path's mean normal
  const Eigen::Vector3d lift = 0.5e-3 * intended.normals.rowwise().mean().normalized();
  for (const Eigen::Matrix3Xd& loop : setup.region_edge) {
    region_edge_.push_back(loop.colwise() + lift);
  }
  const Eigen::Matrix3Xd& path = setup.path_points;
  print_centre_ = 0.5 * (path.rowwise().minCoeff() + path.rowwise().maxCoeff());
  skin_body_ = mj_name2id(model_.get(), mjOBJ_BODY, kSkinName);
  skin_mocap_ = skin_body_ >= 0 ? model_->body_mocapid[skin_body_] : -1;
  for (const char* name : kHeadGeoms) {
    const int id = mj_name2id(model_.get(), mjOBJ_GEOM, name);
    if (id >= 0) head_geoms_.push_back(id);
  }
  model_->vis.global.offwidth = width;
  model_->vis.global.offheight = height;
  model_->vis.quality.offsamples = quality == Quality::draft ? 0 : 8;  // anti-aliasing
  model_->vis.quality.shadowsize = 4096;
  if (quality != Quality::still) {
    // coarser spheres and cylinders (the arm's)
    model_->vis.quality.numslices = 12;
    model_->vis.quality.numstacks = 6;
  }
  data_ = make_data(model_.get());
  shadow_fit_.emplace(model_.get());
  scene_ = make_default_scene();
  mjv_makeScene(model_.get(), scene_.get(),
                model_->ngeom + kMaxBeads + kMaxPathLines + kMaxEdgeLines + 200);
  mjv_defaultOption(&option_);
  option_.flags[mjVIS_RANGEFINDER] = 0;
  // no sites: the rangefinder's (a 4 mm green ball, at the nozzle unless the
  // scenario moves it) hid the bead's end and looked like bead
  for (mjtByte& group : option_.sitegroup) group = 0;
}

ReplayScene::~ReplayScene() = default;

void ReplayScene::update(const ReplayState& state, const mjvCamera& camera, bool closeup,
                         bool see_through_head) {
  for (Eigen::Index j = 0; j < state.q.size() && j < model_->nq; ++j) data_->qpos[j] = state.q(j);
  // the skin where the patient's motion had it then; the bead moves with it
  if (skin_mocap_ >= 0) {
    for (int a = 0; a < 3; ++a) {
      data_->mocap_pos[3 * skin_mocap_ + a] =
          model_->body_pos[3 * skin_body_ + a] + state.skin_offset(a);
    }
  }
  mj_forward(model_.get(), data_.get());
  mjvCamera c = camera;
  // the close-up shows the skin, the print head and the bead, not the arm
  option_.geomgroup[1] = closeup ? 0 : 1;
  mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &c, mjCAT_ALL, scene_.get());
  const bool draft = quality_ == Quality::draft;
  scene_->flags[mjRND_SHADOW] = closeup || draft ? 0 : 1;
  scene_->flags[mjRND_REFLECTION] = draft ? 0 : 1;
  if (see_through_head) see_through(*scene_, head_geoms_, kHeadOpacity);
  shadow_scale_ = shadow_fit_->fit(data_.get(), *scene_, static_cast<double>(width_) / height_);
  // the path's line only where it is finer than the print (its 3 pixels
  // would cover the bead of a view whose pixels are larger than 0.5 mm)
  const double pixel = pixel_size(*scene_, print_centre_ + state.skin_offset, height_);
  if (pixel < kPathLinePixel) add_path(state.skin_offset);
  add_region_edge(state.skin_offset);
  add_beads(state.beads, state.skin_offset, closeup, pixel);
}

mjvGeom* ReplayScene::next_geom() {
  if (scene_->ngeom >= scene_->maxgeom) return nullptr;
  return &scene_->geoms[scene_->ngeom++];
}

// the intended path as a thin dark line on the true skin (where the plan
// meant to print, World::intended), just above the bead
void ReplayScene::add_path(const Eigen::Vector3d& skin_offset) {
  Eigen::Index n = 0;
  for (const Eigen::Matrix3Xd& line : path_lines_) n += line.cols();
  const int stride = std::max(1, static_cast<int>(n / kMaxPathLines));
  const float rgba[4] = {0.1f, 0.1f, 0.12f, 1.0f};
  for (const Eigen::Matrix3Xd& line : path_lines_) {
    const Eigen::Matrix3Xd p = line.colwise() + skin_offset;
    for (Eigen::Index k = 0; k < p.cols() - 1; k += stride) {
      mjvGeom* g = next_geom();
      if (!g) return;
      mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
      const Eigen::Vector3d a = p.col(k), b = p.col(std::min(k + stride, p.cols() - 1));
      mjv_makeConnector(g, mjGEOM_LINE, 2.0, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
      g->category = mjCAT_DECOR;
    }
  }
}

// the print region's edge as a green line on the true skin, just above it
void ReplayScene::add_region_edge(const Eigen::Vector3d& skin_offset) {
  const float rgba[4] = {0.1f, 0.75f, 0.2f, 1.0f};
  int budget = kMaxEdgeLines;
  for (const Eigen::Matrix3Xd& loop : region_edge_) {
    const Eigen::Index n = loop.cols();
    const Eigen::Index stride = std::max<Eigen::Index>(1, n / std::max(1, budget / 2));
    for (Eigen::Index k = 0; k < n; k += stride) {
      mjvGeom* g = next_geom();
      if (!g || budget-- <= 0) return;
      mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
      const Eigen::Vector3d a = loop.col(k) + skin_offset;
      const Eigen::Vector3d b = loop.col(std::min(k + stride, n) % n) + skin_offset;
      mjv_makeConnector(g, mjGEOM_LINE, 3.0, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
      g->category = mjCAT_DECOR;
    }
  }
}

// the bead's segments now, drawn by draw_bead()
void ReplayScene::add_beads(std::size_t count, const Eigen::Vector3d& skin_offset, bool closeup,
                            double pixel) {
  segments_ = bead_segments(replay_.deposit(), count, replay_.target_mm(), replay_.scale_mm());
  bead_offset_ = skin_offset;
  // at least a pixel each side of its line where the camera is far (in
  // steps of a quarter octave, so that a zoom does not remake it each frame)
  const double radius = closeup ? 0.35e-3 : 0.6e-3;
  bead_radius_ =
      radius * std::pow(2.0, std::ceil(4.0 * std::log2(std::max(1.0, pixel / radius))) / 4.0);
  bead_.set(segments_, bead_radius_);
}

// in meshes, or as capsules where the context's display lists cannot be meshes'
void ReplayScene::draw_bead(mjrContext& context) {
  context.shadowScale = shadow_scale_;
  if (!bead_.draw(context, *scene_, bead_offset_)) add_capsules(segments_, 0);
}

// segments from `from` on as capsules, each its colour
void ReplayScene::add_capsules(const std::vector<BeadSegment>& segments, std::size_t from) {
  const Eigen::Vector3d& skin_offset = bead_offset_;
  const double radius = bead_radius_;
  for (std::size_t i = from; i < segments.size(); ++i) {
    const auto c = colour(segments[i].colour);
    const float rgba[4] = {c[0], c[1], c[2], 1.0f};
    mjvGeom* g = next_geom();
    if (!g) return;
    mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
    const Eigen::Vector3d pa = segments[i].a + skin_offset, pb = segments[i].b + skin_offset;
    mjv_makeConnector(g, mjGEOM_CAPSULE, radius, pa.x(), pa.y(), pa.z(), pb.x(), pb.y(), pb.z());
    g->category = mjCAT_DECOR;
    g->emission = 0.25f;
  }
}

void ReplayScene::draw_legend(const mjrRect& viewport, const mjrContext& context) const {
  // a vertical colour bar on the right, with its ticks
  const int w = viewport.width, h = viewport.height;
  const int bar_w = w / 40, bar_h = h / 2;
  const int left = viewport.left + w - bar_w - w / 9, bottom = viewport.bottom + h / 4;
  const int steps = 64;
  mjr_rectangle({left - 4, bottom - 4, bar_w + 8, bar_h + 8}, 0.1f, 0.1f, 0.1f, 0.85f);
  for (int i = 0; i < steps; ++i) {
    const auto c = colour((i + 0.5) / steps);
    mjr_rectangle({left, bottom + i * bar_h / steps, bar_w, bar_h / steps + 1}, c[0], c[1], c[2],
                  1.0f);
  }
  const double scale = replay_.scale_mm();
  const int label_h = h / 24;
  for (int tick = 0; tick <= 4; ++tick) {
    const std::string value = fixed("%+.3f", -scale + tick * scale / 2.0);
    const int y = bottom + tick * bar_h / 4 - label_h / 2;
    mjr_overlay(mjFONT_SHADOW, mjGRID_BOTTOMLEFT, {left + bar_w + 6, y, w / 8, label_h},
                value.c_str(), nullptr, &context);
  }
  mjr_overlay(mjFONT_SHADOW, mjGRID_BOTTOMLEFT, {left - w / 20, bottom + bar_h + 8, w / 4, label_h},
              "gap - h_d, mm", nullptr, &context);
}

void ReplayScene::draw_overlay(const mjrRect& viewport, const ReplayState& state,
                               const mjrContext& context, const TextRows& extra) const {
  TextRows rows = {
      {"scenario", replay_.setup().scenario},
      {"seed", std::to_string(replay_.setup().seed)},
      {"time", fixed("%.2f s", state.t) + " of " + fixed("%.2f s", replay_.duration())},
      {"progress", fixed("%.1f %% of the path", 100.0 * state.progress)},
      {"tracking", state.extruding ? fixed("%.3f mm", state.tracking_mm) : "- (not printing)"},
      {"layer", fixed("%+.3f mm", state.layer_error_mm) + " true, " +
                    fixed("%+.3f mm", state.measured_error_mm) + " measured"},
      {"bead", std::to_string(state.beads) + " deposit points"},
      {"path", "dark line: the intended path"},
  };
  draw_text(viewport, mjGRID_TOPLEFT, rows, context);
  if (!extra.empty()) draw_text(viewport, mjGRID_BOTTOMLEFT, extra, context);
}

void draw_text(const mjrRect& viewport, int corner, const TextRows& rows,
               const mjrContext& context) {
  std::string titles, values;
  for (const auto& [title, value] : rows) {
    titles += (titles.empty() ? "" : "\n") + title;
    values += (values.empty() ? "" : "\n") + value;
  }
  mjr_overlay(mjFONT_SHADOW, corner, viewport, titles.c_str(), values.c_str(), &context);
}

}  // namespace ppfc::app
