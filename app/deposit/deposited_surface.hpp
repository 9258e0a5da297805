#pragma once

// The bead as part of the world: a height field over the skin, in the skin's
// own frame (deposit/height_grid.hpp), so that it moves with the patient.
// Each node holds the skin's height under it and the bead's thickness on it;
// the top surface (skin plus bead) is bilinear between the nodes.
//
// The bead's cross-section: the nozzle flattens what it lays to the plane
// through its tip square to its axis. A step's bead is a band of half-width
// x about the segment the tip swept (seen down the grid's z), filled from
// the surface as it was when the layer began (begin_layer) up to that
// plane, and never above it. A node stands for its cell: the band covers
// the part of the cell across the path that lies within x of it, and along
// the path the node takes from each step the part of a tent two spacings
// either side of it that the step swept, so that a line's steps fill each
// cell once, lines side by side share their edge cells, and lines at any
// angle to the grid tile a flat layer. x is the one half-width that places
// the step's volume (a piecewise-linear equation solved exactly). Each
// node is filled to the plane of the tip that passed over it: a step's
// segment is laid once the nozzle has gone the tent's half-width (0.2 mm)
// past it (deposit/stroke_tips.hpp), so the current top lags the nozzle by
// that much, and a nozzle that climbs or drops with the floor lays each
// node at its own height. On a flat skin under a nozzle square to it at gap
// g this is the project's bead model (metrics/bead.hpp, run/runner.cpp's
// bead_samples): a rectangle g high and A / g wide, A = Q / v the volume
// per length. Slic3r's rounded rectangle, A = (w - h) h + pi h^2 / 4, has
// the same height and area with rounded free sides; we keep the rectangle
// because beads side by side at a spacing of A / g then tile a flat layer
// exactly g thick, as the layered fill assumes, where rounded sides laid
// beside each other would leave a groove or pile up, and because the
// squeezed bead fills any hollow under it. Where the shares find too little
// room (the nozzle lays over its own bead) the band is filled to the plane
// nearest the path first, and a nozzle that stands still lays a disc round
// its tip. Volume is conserved by construction: what a step delivers goes
// into the field, or waits (pending) while there is no room within the
// widest bead, and what still waits when the extruder stops is spilled
// (counted, never silently lost).
//
// Queries see skin plus bead, through one of two tops. `current` is
// everything laid so far: the fill, the pictures, a rescan between layers.
// `layer_below` is the top as it was when the current layer began, the
// surface the layer is laid on: the rangefinder, the true gap and the
// nozzle's contacts see it, because the bead lands under and behind the
// nozzle, after a co-axial beam has seen the spot, the true gap of layer 2
// is measured to layer 1's top, and the nozzle rides on the plane of the
// bead it is laying. (A beam offset sideways onto a line of the same layer
// does not see that line.) In the first layer it is the bare skin, so a
// single-layer print's queries are the skin's.
//
// The bead's own queries (bead_ray, below_bead_top, bead_clearance) answer
// for the bead only, and a caller combines them with its own query of the
// skin (deposit/skin_and_bead.hpp with a SurfaceQuery, the plant's rays with
// MuJoCo's), so that where there is no bead the skin's exact answer is the
// answer, bit for bit.
//
// Cost: a step's deposit visits the nodes its band reaches (a little beyond
// the last bead's edge); a ray visits the cells it passes over between the
// field's highest and lowest top; a clearance the cells within its limit,
// unless the blocks there all lie far enough below. None allocates or
// throws (ppfc-bench-deposit times them: about 2 us a deposit and under
// 1.5 us a query on the nominal forearm at 0.1 mm).

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "deposit/height_grid.hpp"
#include "deposit/stroke_tips.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app {

struct DepositConfig {
  double cell = 0.1e-3;  // m: the grid's spacing (an eighth of the nominal 0.8 mm bead)
  // m: the widest bead a step lays (bead_samples' cap: three nominal widths);
  // volume that finds no room within half of it of the nozzle's path waits
  double widest_bead = 2.4e-3;
  // the nozzle's axis must point down the grid's z at least this much
  // (its cosine) for the tip's plane to flatten a bead
  double min_axis_down = 0.2;
};

// what one deposit call did
struct DepositStep {
  double placed = 0.0;      // m^3 laid into the field (segments the nozzle has gone past)
  double half_width = 0.0;  // m: the last band's half-width
};

// which top a query sees (above)
enum class Top { current, layer_below };

// a crossing of the top surface over bead
struct BeadHit {
  double distance = 0.0;                              // along the ray, m
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // rest coordinates
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, out of the material, rest
};

class DepositedSurface {
 public:
  // skin_heights: the skin's local z under each node (NaN: no skin there;
  // nothing is laid there). Throws ppfc::Error for a size that does not
  // match the grid or a config out of range.
  DepositedSurface(const GridGeometry& grid, std::vector<double> skin_heights,
                   const DepositConfig& config = {});

  // a new layer: its beads fill from the surface as it is now, which
  // becomes the layer_below top
  void begin_layer() noexcept;
  // the extruder starts a line: the last one is laid, and the next deposit
  // has no segment behind it
  void begin_stroke() noexcept;
  // One control step of extrusion: `volume` m^3 delivered over the step that
  // ends with the nozzle's tip at `tip` with unit `axis` (from the nozzle
  // into the skin), both in rest coordinates. The footprint is the segment
  // from the previous tip of the stroke to this one, seen down the grid's z.
  DepositStep deposit(const Eigen::Vector3d& tip, const Eigen::Vector3d& axis,
                      double volume) noexcept;
  // the extruder stops: the rest of the line is laid, what still waits is spilled
  void end_stroke() noexcept;

  // heights (local z) at local xy: the top surface, the bead's thickness;
  // NaN outside the grid
  double top_height(const Eigen::Vector2d& xy, Top top = Top::current) const;
  double bead_thickness(const Eigen::Vector2d& xy, Top top = Top::current) const;

  // the first crossing of the top surface by origin + t dir, 0 <= t <= max
  // (dir unit, rest coordinates), if it lies on a cell with bead; none when
  // the ray first meets bare skin, or nothing. A ray that starts below the
  // top finds where it comes out.
  std::optional<BeadHit> bead_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                  double max_distance, Top top) const noexcept;
  // whether p (rest) lies under the top surface on a cell with bead
  bool below_bead_top(const Eigen::Vector3d& p, Top top) const noexcept;
  // a lower bound (exact up to a cell's height range) on the distance from p
  // (rest) to the top surface over cells with bead, at most `limit`
  double bead_clearance(const Eigen::Vector3d& p, double limit, Top top) const noexcept;

  // m^3 placed so far (the running sum), and the field's integral of the
  // bead's thickness, computed afresh
  double volume() const { return volume_; }
  double integrated_volume() const;
  double pending_volume() const { return carry_ + tips_.queued_volume(); }
  double spilled_volume() const { return spilled_; }
  // no bead in that top
  bool empty(Top top) const { return (top == Top::current ? volume_ : below_volume_) == 0.0; }

  const GridGeometry& grid() const { return grid_; }
  const DepositConfig& config() const { return config_; }
  const std::vector<double>& skin() const { return skin_; }
  const std::vector<double>& bead() const { return bead_; }
  const std::vector<double>& top(Top top = Top::current) const {
    return top == Top::current ? top_ : below_;
  }

  // Sets the bead's thickness at every node (m, >= 0; NaN skin: ignored), as
  // a deposit would leave it: for references and tests
  void set_bead(const std::vector<double>& thickness);

 private:
  static constexpr int kBuckets = 128;  // classes of half-width in a step's solve
  static constexpr int kBlock = 8;      // nodes per side of a block
  // a node a step may fill: once the half-width x passes x0 it adds
  // slope (x - x0), up to cap (m of thickness)
  struct Candidate {
    std::size_t node, block;
    double x0, slope, cap;
  };
  static constexpr double kTent = 2.0;  // spacings: a node's share's half-width along the path
  static constexpr int kTips = 256;     // the stroke's tips kept
  bool cell_has_bead(const std::vector<double>& top, int i, int j) const;
  std::size_t block_of(int i, int j) const {
    return static_cast<std::size_t>(j / kBlock) * blocks_x_ + i / kBlock;
  }
  void raise_block(std::size_t block, double top) {
    block_top_[block] = std::max(block_top_[block], top);
    block_bead_[block] = 1;
  }
  // how a step's nodes are taken (deposit_step.cpp)
  enum class Footprint { shares, full_band, disc };
  int gather(long segment, double reach, Footprint footprint) noexcept;
  double half_width_for(double needed, double reach, int candidates) noexcept;
  double apply(double half_width, int candidates) noexcept;
  double lay_segment(long segment) noexcept;
  double lay_stroke() noexcept;
  std::optional<BeadHit> march(const std::vector<double>& top, const Eigen::Vector3d& o,
                               const Eigen::Vector3d& d, double t0, double t1) const noexcept;

  GridGeometry grid_;
  DepositConfig config_;
  std::vector<double> skin_, bead_, top_;
  double min_top_ = 0.0, max_top_ = 0.0;  // over the nodes with skin
  // per block of kBlock x kBlock nodes: the highest top, whether any bead
  int blocks_x_ = 0, blocks_y_ = 0;
  std::vector<double> block_top_;
  std::vector<std::uint8_t> block_bead_;
  // per node: the top when the current layer began (Top::layer_below), and its bead's volume
  std::vector<double> below_;
  double below_volume_ = 0.0;
  // the stroke: its tips, what waits to be laid beyond their segments, the last half-width
  StrokeTips tips_{kTips};
  double carry_ = 0.0;
  double last_half_width_ = 0.0;
  double spilled_ = 0.0, volume_ = 0.0;
  // a step's scratch, sized once
  std::vector<Candidate> candidates_;
  double room_ = 0.0;                                   // m: the candidates' caps summed
  std::vector<std::pair<double, double>> breakpoints_;  // (x, change of slope) in one class
  std::array<double, kBuckets> slope_change_{}, offset_{};
};

// the skin's local z under every node: the first hit of a ray down the
// grid's z from above the skin (NaN where the ray meets nothing)
std::vector<double> skin_heights_below(const SurfaceQuery& skin, const GridGeometry& grid);

// The field of config.cell over local xy [lo, hi] of `frame` (the skin
// frame in rest coordinates), on the skin below its nodes. Throws
// ppfc::Error as grid_over and the constructor do.
DepositedSurface deposited_surface_over(const SurfaceQuery& skin, const Eigen::Isometry3d& frame,
                                        const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                        const DepositConfig& config = {});

}  // namespace ppfc::app
