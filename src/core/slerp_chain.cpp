#include "rotkey/slerp_chain.hpp"

#include <algorithm>
#include <cmath>

#include "rotkey/interpolate.hpp"
#include "rotkey/key_snap.hpp"
#include "rotkey/slerp_weight.hpp"

namespace rotkey {

SlerpChain::SlerpChain(const std::vector<double>& times, const std::vector<Quat>& keys)
    : times_(times), keys_(keys) {
  enter(0);
}

void SlerpChain::enter(size_t segment) {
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

Quat SlerpChain::at(double t) {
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

  const Quat& a = keys_[segment_];
  if (u == 0) return a;
  const Quat& b = keys_[segment_ + 1];
  if (cos_ >= kSlerpWeightMinCos) {
    // Unit to rounding without normalising (|w.a·a + w.b·b| = 1 for unit keys).
    const SlerpWeights w = slerpWeights(cos_, u);
    return a * w.a + b * w.b;
  }
  return slerp(a, b, u);
}

}  // namespace rotkey
