// The check points of slerp chains, where the tolerance refinement compares a grid interval's
// chord with the curve: the keys inside the interval (the chain's corners) and the middles of
// the arcs between them. ChainPoints walks an interval's arcs for the refinement's general path
// (checkPoints in resample.cpp) and for ChainIntervals, its common case without searches.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "rotkey/playback.hpp"
#include "rotkey/quat.hpp"
#include "rotkey/reduce.hpp"

namespace rotkey {

// The check points of a slerp chain walked arc by arc from (t0, q0), appended to `times` and
// `values`: each great-circle arc between two keys gets its middle, the normalised sum of its
// ends (slerp at half the arc, without its trigonometry), unless its chord squared is at most
// `unchecked_arc_squared` (checked against a tolerance, its ends bound it: see
// arcNeedsMiddleCheck); each key, where the chain turns a corner, is a point itself. Keys that
// snap to an end of the interval (keySnapSeconds) get no points: their short arcs add to the
// turn only. An arc turns at most π times its chord, so the walk bounds the turn:
// π Σ chord ≤ π √(n Σ chord²) over its n arcs, no root an arc.
class ChainPoints {
 public:
  ChainPoints(double t0, const Quat& q0, double unchecked_arc_squared, std::vector<double>& times, std::vector<Quat>& values)
      : previous_(&q0), previous_time_(t0), unchecked_arc_squared_(unchecked_arc_squared), times_(times), values_(values) {}

  // To a key that snaps to an end: it adds to the turn only.
  void toSnappedKey(double t, const Quat& q) {
    squaredChordTo(q);
    moveTo(t, q);
  }
  // To the end of an arc, with its middle (q must outlive the walk).
  void toArcEnd(double t, const Quat& q) {
    if (!(squaredChordTo(q) <= unchecked_arc_squared_)) {
      times_.push_back(0.5 * (previous_time_ + t));
      values_.push_back(quatNormalize(*previous_ + q));
    }
    moveTo(t, q);
  }
  // To a key: an arc, then the key itself.
  void toKey(double t, const Quat& q) {
    toArcEnd(t, q);
    times_.push_back(t);
    values_.push_back(q);
  }
  // The turn to q, the end, from a snapped key.
  void toEndPastSnappedKeys(const Quat& q) { squaredChordTo(q); }
  double turnBound() const { return kPi * std::sqrt(arcs_ * chords_squared_); }
  // The arcs walked (snapped ones too), and the chords squared of the first and the last.
  int arcs() const { return arcs_; }
  double firstChordSquared() const { return first_chord_squared_; }
  double lastChordSquared() const { return last_chord_squared_; }
  // Whether turnBound() is below `angle` by more than its rounding, without the root.
  bool turnsLessThan(double angle) const { return arcs_ * chords_squared_ < (angle / kPi) * (angle / kPi) * (1 - 1e-12); }

 private:
  double squaredChordTo(const Quat& next) {
    const Quat difference = *previous_ - next;
    const double chord_squared = quatDot(difference, difference);
    chords_squared_ += chord_squared;
    if (arcs_++ == 0) first_chord_squared_ = chord_squared;
    last_chord_squared_ = chord_squared;
    return chord_squared;
  }
  void moveTo(double t, const Quat& q) {
    previous_ = &q;
    previous_time_ = t;
  }

  const Quat* previous_;
  double previous_time_;
  double unchecked_arc_squared_;
  std::vector<double>& times_;
  std::vector<Quat>& values_;
  double chords_squared_ = 0;
  int arcs_ = 0;
  double first_chord_squared_ = 0, last_chord_squared_ = 0;
};

// A grid interval the tolerance refinement accepted (an output segment), whose check points
// start at `begin`.
struct AcceptedInterval {
  double t0, t1;
  size_t begin;
};

// The tolerance refinement's common case on a slerp chain, the general path's work without its
// searches: a grid interval (t0, t1] whose ends and inner keys are clear of each other's snaps
// (so that every key inside is a corner with points, and the curve at t1 is its sample), which
// does not turn too far, and whose chord from `start`, the curve at t0, stays within `limit` of
// the curve at every check point (checkPoints' points, the same values). Most intervals are,
// and this is where the refinement spends its time.
class ChainIntervals {
 public:
  ChainIntervals(CurveSampler& curve, double limit, double unchecked_arc_squared)
      : curve_(curve), limit_(limit), line_limit_(std::sqrt(limit) * (1 - 1e-9)), unchecked_arc_squared_(unchecked_arc_squared) {}

  // If (t0, t1] is such an interval: its check points appended to `times` and `values`, the
  // curve at t1 into *end, and true. If not, false and nothing appended. t0 must not decrease
  // from one call to the next.
  bool accept(double t0, const Quat& start, double t1, std::vector<double>& times, std::vector<Quat>& values, Quat* end);
  // accept() for the grid intervals (grid[k − 1], grid[k]] from k on, while they are accepted:
  // each one's points appended to `times` and `values`, the interval to `intervals`, and the
  // curve at its end, its sign matched to the last key, to `keys`. *start, the curve at
  // grid[k − 1], becomes the curve at the last accepted end. Returns the first k not accepted.
  size_t acceptRun(const std::vector<double>& grid, size_t k, Quat* start, std::vector<double>& times, std::vector<Quat>& values,
                   std::vector<AcceptedInterval>& intervals, KeySequence& keys);

 private:
  // Whether ChordLine's bound puts the chord within the limit at the points from `begin` on (a
  // hair inside it, so that the chord's own rounding could not say otherwise).
  bool lineKeepsWithin(const Quat& start, const Quat& end, double t0, double t1, const std::vector<double>& times, const std::vector<Quat>& values,
                       size_t begin, const ChainPoints& points) const;

  CurveSampler& curve_;
  double limit_;
  double line_limit_;  // the limit as a distance, a hair inside
  double unchecked_arc_squared_;
  size_t after_t0_ = 0;  // the first key after the last call's t0
};

}  // namespace rotkey
