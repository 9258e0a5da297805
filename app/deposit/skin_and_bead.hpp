#pragma once

// The skin and the bead on it as one surface, for the truth (the true gap,
// the nozzle's contacts, a ray): the skin's exact mesh queries
// (surface/surface_query.hpp) combined with the deposited surface's bead
// queries. Where there is no bead the answer is the skin's alone, bit for
// bit. All in rest coordinates (the skin at its rest place), against the top
// `top` (the closed loop's: Top::layer_below, deposit/deposited_surface.hpp).

#include <Eigen/Core>
#include <optional>

#include "deposit/deposited_surface.hpp"
#include "surface/surface_query.hpp"

namespace ppfc::app {

// The gap along the axis from the tip to skin plus bead (m): the distance to
// the first surface the axis meets, negative when the tip is inside (minus
// the distance back along the axis to where it comes out of the top), NaN
// when the axis meets neither. Without bead: run/truth.hpp's signed_gap.
double skin_and_bead_gap(const SurfaceQuery& skin, const DepositedSurface& bead, Top top,
                         const Eigen::Vector3d& tip, const Eigen::Vector3d& axis);

// the first surface origin + t dir meets, 0 <= t <= max_distance: its
// distance, and whether it is bead
struct SurfaceCrossing {
  double distance = 0.0;
  bool on_bead = false;
};
std::optional<SurfaceCrossing> skin_and_bead_ray(const SurfaceQuery& skin,
                                                 const DepositedSurface& bead, Top top,
                                                 const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& dir, double max_distance);

// The nozzle's tip, a ball of `radius`, against skin plus bead: touching
// when it comes within its radius of either or lies inside; otherwise a
// distance it can move and still be clear (the skin's exact distance, the
// bead's lower bound, looked for up to 0.3 mm beyond the radius:
// DepositedSurface::bead_clearance), less the radius.
struct NozzleContact {
  bool touching = false;
  double clearance = 0.0;  // m, 0 when touching
};
NozzleContact nozzle_contact(const SurfaceQuery& skin, const DepositedSurface& bead, Top top,
                             const Eigen::Vector3d& tip, double radius);

}  // namespace ppfc::app
