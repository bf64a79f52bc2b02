// A chain of slerp segments through sign-continuous keys, sampled at increasing times in one
// pass: the hot loop of resampling, where most grid times fall in the segment of the last one
// or the next. Moving past a key costs a comparison, a sample between keys one dot product
// for its segment and the series of slerpWeights; the results agree with slerp() to rounding.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "rotkey/interpolate.hpp"
#include "rotkey/key_snap.hpp"
#include "rotkey/platform/memory.hpp"
#include "rotkey/quat.hpp"

namespace rotkey {

class SlerpChain {
 public:
  // keys sign-continuous (neighbour dot products >= 0), times strictly increasing, same size
  // >= 1; both must outlive the chain. A time within keySnapSeconds of a key is that key's.
  // `wide_segments`, if given, are the segments whose keys' dot product is below
  // kNarrowSegmentDot, in order (SignReport's; it must outlive the chain too): every other
  // one turns less than 10°, so mayTurn() need not look at them one by one.
  SlerpChain(const std::vector<double>& times, const std::vector<Quat>& keys, const std::vector<size_t>* wide_segments = nullptr);

  // The chain at t, for t not below the previous call's (outside the keys: the end keys).
  // Always inline: it is the loop body of every slerp resample (docs/performance.md).
  [[gnu::always_inline]] inline Quat at(double t) {
    const size_t last = keys_.size() - 1;
    const double* times = times_.data();
    previous_segment_ = segment_;
    previous_u_ = u_;
    // Move to the segment holding t; a time that snaps to the next key belongs to it.
    const double snap = keySnapSeconds(t);
    size_t segment = segment_;
    while (segment < last && t >= times[segment + 1] - snap) ++segment;
    double u = 0;
    if (segment < last && t - times[segment] > snap) u = (t - times[segment]) / (times[segment + 1] - times[segment]);
    segment_ = segment;
    u_ = u;
    if (!started_) {  // no turn before the first time
      previous_segment_ = segment;
      previous_u_ = u;
      started_ = true;
    }
    platform::prefetchAfter(keys_, segment);
    if (u == 0) return keys_[segment];
    return between();
  }

  // An upper bound of the angle the chain turns between the previous call's time and the
  // last one's (0 after the first call): each segment's angle θ = 2φ, φ its half-angle, is
  // bounded by π·sin φ, which is within 24% of θ up to 90° and costs no arctangent.
  double turnBound() const;
  // Whether that turn may reach `angle` (false: it does not), mostly without turnBound():
  // between the two times, segments none of which is wide turn less than 10° each.
  bool mayTurn(double angle) {
    if (wide_segments_ != nullptr && !wide_cursor_.anyIn(*wide_segments_, previous_segment_, segment_) &&
        static_cast<double>(segment_ - previous_segment_ + 1) * kNarrowSegmentTurnBound * (1 + 1e-9) < angle) {
      return false;
    }
    return turnBound() >= angle;
  }

 private:
  // The chain at u_ in (0, 1) of the current segment.
  Quat between();

  const std::vector<double>& times_;
  const std::vector<Quat>& keys_;
  const std::vector<size_t>* wide_segments_;
  WideSegmentCursor wide_cursor_;
  size_t segment_ = 0;
  double u_ = 0;
  size_t previous_segment_ = 0;  // where the previous call's time was
  double previous_u_ = 0;
  size_t cos_segment_ = static_cast<size_t>(-1);  // the segment cos_ is of
  double cos_ = 1;
  bool started_ = false;
};

}  // namespace rotkey
