#include "deposit/deposited_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

void require(bool ok, const char* what, double value) {
  if (ok) return;
  std::ostringstream s;
  s << "deposit: " << what << ", got " << value;
  throw Error(s.str());
}

}  // namespace

DepositedSurface::DepositedSurface(const GridGeometry& grid, std::vector<double> skin_heights,
                                   const DepositConfig& config)
    : grid_(grid), config_(config), skin_(std::move(skin_heights)) {
  require(grid_.nx >= 2 && grid_.ny >= 2, "the grid needs at least 2 x 2 nodes",
          std::min(grid_.nx, grid_.ny));
  require(skin_.size() == grid_.size(), "one skin height per grid node",
          static_cast<double>(skin_.size()));
  require(std::isfinite(config_.widest_bead) && config_.widest_bead > 2.0 * grid_.spacing,
          "widest_bead must be finite and more than two grid spacings (m)", config_.widest_bead);
  require(config_.min_axis_down > 0.0 && config_.min_axis_down <= 1.0,
          "min_axis_down must lie in (0, 1]", config_.min_axis_down);
  bead_.assign(grid_.size(), 0.0);
  top_ = skin_;
  min_top_ = std::numeric_limits<double>::infinity();
  max_top_ = -std::numeric_limits<double>::infinity();
  for (double z : skin_) {
    if (!std::isfinite(z)) continue;
    min_top_ = std::min(min_top_, z);
    max_top_ = std::max(max_top_, z);
  }
  if (!(min_top_ <= max_top_)) min_top_ = max_top_ = 0.0;
  blocks_x_ = (grid_.nx + kBlock - 1) / kBlock;
  blocks_y_ = (grid_.ny + kBlock - 1) / kBlock;
  block_top_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y_, -INFINITY);
  block_bead_.assign(block_top_.size(), 0);
  for (int j = 0; j < grid_.ny; ++j) {
    for (int i = 0; i < grid_.nx; ++i) {
      const double z = skin_[grid_.index(i, j)];
      if (std::isfinite(z)) block_top_[block_of(i, j)] = std::max(block_top_[block_of(i, j)], z);
    }
  }
  below_ = top_;
  // the largest node box a step's segment (at most widest_bead long) can visit
  const int side = static_cast<int>(std::ceil(2.0 * config_.widest_bead / grid_.spacing)) + 9;
  candidates_.resize(static_cast<std::size_t>(side) * side);
  breakpoints_.resize(2 * candidates_.size());
}

void DepositedSurface::begin_layer() noexcept {
  std::copy(top_.begin(), top_.end(), below_.begin());
  below_volume_ = volume_;
}

void DepositedSurface::begin_stroke() noexcept {
  lay_stroke();
  tips_.clear();
  last_half_width_ = 0.0;
}

void DepositedSurface::end_stroke() noexcept {
  lay_stroke();
  tips_.clear();
  spilled_ += carry_;
  carry_ = 0.0;
  last_half_width_ = 0.0;
}

double DepositedSurface::top_height(const Eigen::Vector2d& xy, Top top) const {
  return interpolate(grid_, this->top(top), xy);
}

double DepositedSurface::bead_thickness(const Eigen::Vector2d& xy, Top top) const {
  return top_height(xy, top) - interpolate(grid_, skin_, xy);
}

double DepositedSurface::integrated_volume() const {
  double sum = 0.0;
  for (double b : bead_) sum += b;
  return sum * grid_.node_area();
}

void DepositedSurface::set_bead(const std::vector<double>& thickness) {
  require(thickness.size() == grid_.size(), "one bead thickness per grid node",
          static_cast<double>(thickness.size()));
  volume_ = 0.0;
  for (int j = 0; j < grid_.ny; ++j) {
    for (int i = 0; i < grid_.nx; ++i) {
      const std::size_t k = grid_.index(i, j);
      require(std::isfinite(thickness[k]) && thickness[k] >= 0.0,
              "a bead thickness must be finite and >= 0 (m)", thickness[k]);
      if (!std::isfinite(skin_[k])) continue;
      bead_[k] = thickness[k];
      top_[k] = skin_[k] + bead_[k];
      max_top_ = std::max(max_top_, top_[k]);
      volume_ += bead_[k] * grid_.node_area();
      if (bead_[k] > 0.0) raise_block(block_of(i, j), top_[k]);
    }
  }
  begin_layer();  // what is laid next fills from this surface
}

bool DepositedSurface::cell_has_bead(const std::vector<double>& top, int i, int j) const {
  const std::size_t k = grid_.index(i, j), a = k + 1, b = k + grid_.nx, c = b + 1;
  return top[k] > skin_[k] || top[a] > skin_[a] || top[b] > skin_[b] || top[c] > skin_[c];
}

std::vector<double> skin_heights_below(const SurfaceQuery& skin, const GridGeometry& grid) {
  // the skin's box in local coordinates: its corners' z range
  const Eigen::AlignedBox3d box = skin.bounds();
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  for (int c = 0; c < 8; ++c) {
    const double z = grid.to_local(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c))).z();
    z_lo = std::min(z_lo, z);
    z_hi = std::max(z_hi, z);
  }
  const double start = z_hi + 1e-3, length = z_hi - z_lo + 2e-3;
  const Eigen::Vector3d down = -grid.frame.linear().col(2);
  return sample_nodes(grid, [&](const Eigen::Vector2d& xy) {
    const auto hit = skin.ray(grid.to_rest(Eigen::Vector3d(xy.x(), xy.y(), start)), down, length);
    return hit ? grid.to_local(hit->point).z() : std::numeric_limits<double>::quiet_NaN();
  });
}

DepositedSurface deposited_surface_over(const SurfaceQuery& skin, const Eigen::Isometry3d& frame,
                                        const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                        const DepositConfig& config) {
  const GridGeometry grid = grid_over(frame, lo, hi, config.cell);
  return DepositedSurface(grid, skin_heights_below(skin, grid), config);
}

}  // namespace ppfc::app
