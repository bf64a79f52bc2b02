// A chain of slerp segments through sign-continuous keys, sampled at increasing times in one
// pass: the hot loop of resampling, where most grid times fall in the segment of the last one
// or the next. A segment costs one dot product and a square root (for the turn bound), a
// sample the series of slerpWeights; the results agree with slerp() to rounding.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "rotkey/key_snap.hpp"
#include "rotkey/quat.hpp"

namespace rotkey {

class SlerpChain {
 public:
  // keys sign-continuous (neighbour dot products >= 0), times strictly increasing, same size
  // >= 1; both must outlive the chain. A time within keySnapSeconds of a key is that key's.
  SlerpChain(const std::vector<double>& times, const std::vector<Quat>& keys);

  // The chain at t, for t not below the previous call's (outside the keys: the end keys).
  // Inline: it is the loop body of every slerp resample.
  Quat at(double t) {
    const size_t last = keys_.size() - 1;
    // Move to the segment holding t; a time that snaps to the next key belongs to it.
    const double snap = keySnapSeconds(t);
    while (segment_ < last && t >= times_[segment_ + 1] - snap) {
      start_bound_ += kPi * sine_;
      enter(segment_ + 1);
    }
    double u = 0;
    if (segment_ < last && t - times_[segment_] > snap) u = (t - times_[segment_]) / (times_[segment_ + 1] - times_[segment_]);

    const double bound = start_bound_ + u * kPi * sine_;
    turn_bound_ = started_ ? bound - previous_bound_ : 0;
    previous_bound_ = bound;
    started_ = true;

    if (u == 0) return keys_[segment_];
    return between(u);
  }
  // An upper bound of the angle the chain turns between the previous call's time and the
  // last one's (0 after the first call): each segment's angle θ = 2φ, φ its half-angle, is
  // bounded by π·sin φ, which is within 24% of θ up to 90° and costs no arctangent.
  double turnBound() const { return turn_bound_; }

 private:
  void enter(size_t segment) {
    segment_ = segment;
    if (segment + 1 >= keys_.size()) {
      cos_ = 1;
      sine_ = 0;
      return;
    }
    // For unit keys a⁻¹b = [a·b, v] with |v|² = 1 − (a·b)²: its half-angle without the product.
    cos_ = std::min(1.0, quatDot(keys_[segment], keys_[segment + 1]));
    sine_ = std::sqrt((1 - cos_) * (1 + cos_));
  }
  // The chain at u in (0, 1) of the current segment.
  Quat between(double u) const;

  const std::vector<double>& times_;
  const std::vector<Quat>& keys_;
  size_t segment_ = 0;
  double cos_ = 1;         // keys[segment] · keys[segment + 1]: cos of the half-angle between them
  double sine_ = 0;        // sin of that half-angle
  double start_bound_ = 0; // bound of the chain's angle from key 0 to key segment_
  double previous_bound_ = 0;
  double turn_bound_ = 0;
  bool started_ = false;
};

}  // namespace rotkey
