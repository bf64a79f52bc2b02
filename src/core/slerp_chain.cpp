#include "rotkey/slerp_chain.hpp"

#include <algorithm>
#include <cmath>

#include "rotkey/slerp_weight.hpp"

namespace rotkey {
namespace {

// For unit keys a⁻¹b = [a·b, v] with |v|² = 1 − (a·b)²: the sine of the half-angle between
// them without the product.
double halfAngleSine(double dot) {
  const double c = std::min(1.0, dot);
  return std::sqrt((1 - c) * (1 + c));
}

}  // namespace

SlerpChain::SlerpChain(const std::vector<double>& times, const std::vector<Quat>& keys, const std::vector<size_t>* wide_segments)
    : times_(times), keys_(keys), wide_segments_(wide_segments) {}

double SlerpChain::turnBound() const {
  const size_t last = keys_.size() - 1;
  double bound = 0;
  // Each segment's bound, weighted by the part of it between the two times.
  for (size_t k = previous_segment_; k <= segment_ && k < last; ++k) {
    const double from = k == previous_segment_ ? previous_u_ : 0;
    const double to = k == segment_ ? u_ : 1;
    if (to > from) bound += (to - from) * kPi * halfAngleSine(quatDot(keys_[k], keys_[k + 1]));
  }
  return bound;
}

Quat SlerpChain::between() {
  const Quat& a = keys_[segment_];
  const Quat& b = keys_[segment_ + 1];
  if (cos_segment_ != segment_) {
    cos_ = std::min(1.0, quatDot(a, b));
    cos_segment_ = segment_;
  }
  if (cos_ >= kSlerpWeightMinCos) {
    // Unit to rounding without normalising (|w.a·a + w.b·b| = 1 for unit keys).
    const SlerpWeights w = slerpWeights(cos_, u_);
    return a * w.a + b * w.b;
  }
  return slerp(a, b, u_);
}

}  // namespace rotkey
