#pragma once

// The deposited bead as a few meshes instead of a capsule per 0.3 mm of it.
//
// MuJoCo draws every geom of a scene up to four times a frame (its
// reflection in the floor, the shadow map, the scene, the shadowed light's
// pass), each through its display lists: on llvmpipe a thousand capsules
// (the nominal bead) cost more than the rest of the picture. Here the bead
// is a tube through the same segments with the same colours, in chunks of
// kChunkSegments segments, each an OpenGL display list of the tube's
// triangles with a colour per vertex, compiled in the rendering context
// when its part of the bead changes and drawn as one mesh geom of the scene
// (mjvGeom::dataid names the display list from mjrContext::baseMesh on, as
// MuJoCo 2.2's renderer calls a mesh geom's list). So the bead gets every
// pass a capsule gets: shadows cast and received, the lights, the depth
// test. Its emission is its chunk's mean colour's where a capsule's was its
// own, and its reflection is not dimmed (the floor shows none of a bead on
// the forearm).

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "metrics/trace.hpp"

namespace ppfc::app {

// one stretch of bead: from a to b (m, the skin at rest), its colour x in
// [0, 1] (image.hpp's colour(x)), and whether it starts where the one before ended
struct BeadSegment {
  Eigen::Vector3d a, b;
  double colour = 0.5;
  bool joined = false;
};

// The bead of the first count deposit points: a segment from a point to the
// first one at least 0.3 mm away (the points lie a control step apart, far
// closer than the bead is wide), none across a jump of more than 5 mm, each
// coloured by the mean layer-height error over its points, gap - h_d against
// [-scale, +scale] mm around target_mm.
std::vector<BeadSegment> bead_segments(const std::vector<DepositPoint>& deposit, std::size_t count,
                                       double target_mm, double scale_mm);

class BeadMeshes {
 public:
  static constexpr std::size_t kChunkSegments = 32;
  static constexpr int kSides = 12;  // around the tube

  BeadMeshes() = default;
  // the display lists are deleted in the context current then (the one they were made in)
  ~BeadMeshes();
  BeadMeshes(const BeadMeshes&) = delete;
  BeadMeshes& operator=(const BeadMeshes&) = delete;

  // the tube of radius (m) through segments: the chunks that changed are
  // remade at the next draw()
  void set(const std::vector<BeadSegment>& segments, double radius);
  // the changed chunks' display lists made in context (current on this
  // thread), and a mesh geom per chunk with bead in it added to scene, moved
  // by offset (m); false when the context's lists cannot be named from
  // baseMesh (the caller then draws capsules)
  bool draw(const mjrContext& context, mjvScene& scene, const Eigen::Vector3d& offset);

 private:
  struct Chunk {
    unsigned list = 0;  // 0: none yet
    bool empty = true;
    bool dirty = true;
    float rgba[4] = {1, 1, 1, 1};  // its mean colour, for the emission
    // its segments, after the one before it and before the one after it if held
    bool before = false, after = false;
    std::vector<BeadSegment> segments;
  };
  void compile(Chunk& chunk) const;

  std::vector<Chunk> chunks_;
  const mjrContext* context_ = nullptr;
  double radius_ = 0.0;
};

}  // namespace ppfc::app
