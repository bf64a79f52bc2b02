// When a sample time is an input key's time. Grid times come from integer indices (3 · 0.4
// is not 1.2 in double) and glTF stores them as float32, so a grid time within one float32
// step of a key is that key: a step curve sampled a rounding error early would show the
// previous key, and a fast turn would be sampled visibly off the key.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace rotkey {

// The distance within which time t snaps to a key: one float32 ulp of t (2^-23 relative),
// and at least a nanosecond.
inline double keySnapSeconds(double t) { return std::max(1e-9, std::fabs(t) * 0x1p-23); }

// A time within keySnapSeconds of an input key is that key's time. `first` is the index of the
// first key at or after t − keySnapSeconds(t), however the caller found it.
inline double snapToKey(const std::vector<double>& keys, size_t first, double t) {
  return first < keys.size() && std::fabs(keys[first] - t) <= keySnapSeconds(t) ? keys[first] : t;
}

inline double snapToKey(const std::vector<double>& keys, double t) {
  const auto first = std::lower_bound(keys.begin(), keys.end(), t - keySnapSeconds(t));
  return snapToKey(keys, static_cast<size_t>(first - keys.begin()), t);
}

}  // namespace rotkey
