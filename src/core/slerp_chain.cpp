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

Quat SlerpChain::between(double u) const {
  const Quat& a = keys_[segment_];
  const Quat& b = keys_[segment_ + 1];
  if (cos_ >= kSlerpWeightMinCos) {
    // Unit to rounding without normalising (|w.a·a + w.b·b| = 1 for unit keys).
    const SlerpWeights w = slerpWeights(cos_, u);
    return a * w.a + b * w.b;
  }
  return slerp(a, b, u);
}

}  // namespace rotkey
