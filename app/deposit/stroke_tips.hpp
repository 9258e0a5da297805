#pragma once

// The nozzle's recent tips along a stroke, which the deposit lays its bead
// from (deposit/deposited_surface.hpp): each control step's tip and axis
// (the grid's local frame), its arc length along the stroke as seen down the
// grid's z, and the volume delivered over the step that ends there. A step's
// segment (from the tip before to its own) is laid once the nozzle has gone
// a lead past its end, so that every node its shares reach has the nozzle's
// plane of the tip that passed over it: the tips around the node's arc
// length, interpolated. Fixed capacity; nothing allocates after
// construction.

#include <Eigen/Core>
#include <vector>

namespace ppfc::app {

class StrokeTips {
 public:
  struct Tip {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();   // local
    Eigen::Vector3d axis = -Eigen::Vector3d::UnitZ();  // local, unit, into the skin
    double arc = 0.0;                                  // m along the stroke, seen down z
    double volume = 0.0;                               // m^3 over the step that ends here
  };

  explicit StrokeTips(int capacity);

  void clear();
  // appends a tip, its arc the last one's plus the distance between them
  void push(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double volume);
  bool full() const { return end_ - first_ == static_cast<long>(ring_.size()); }
  bool empty() const { return end_ == first_; }

  // tips by absolute index, first() <= i < end()
  long first() const { return first_; }
  long end() const { return end_; }
  const Tip& at(long i) const { return ring_[static_cast<std::size_t>(i) % ring_.size()]; }
  const Tip& last() const { return at(end_ - 1); }

  // the next segment to lay (it ends at that tip), and that it was laid
  long next_segment() const { return next_; }
  void laid(long segment);
  // forgets the tips more than `behind` of arc before the next segment's start
  void forget(double behind);

  // the tip at arc length s: interpolated between the two known tips around
  // it, the first or the last beyond them; `hint`, a tip near it, starts the search
  Tip at_arc(double s, long hint) const;
  // m^3 delivered over the segments not laid yet
  double queued_volume() const;

 private:
  std::vector<Tip> ring_;
  long first_ = 0, end_ = 0, next_ = 1;
};

}  // namespace ppfc::app
