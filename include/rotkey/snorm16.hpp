// Rotations and weights stored as normalised 16-bit integers (glTF 2.0 §3.11, SHORT
// normalized): what a player decodes, so that resampling can measure it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rotkey/quat.hpp"
#include "rotkey/track.hpp"

namespace rotkey {

// The glTF encoding of a number in [-1, 1]: round(v · 32767), clamped.
inline int16_t snorm16(double v) { return static_cast<int16_t>(std::lround(std::clamp(v, -1.0, 1.0) * 32767.0)); }
// What a player decodes: max(c / 32767, -1).
inline double fromSnorm16(int16_t c) { return std::max(c / 32767.0, -1.0); }
// Whether every value lies in [-1, 1], which normalised integers hold (morph weights may not).
inline bool fitsSnorm16(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return v >= -1.0 && v <= 1.0; });
}
// Whether compact storage keeps a track's weights as normalised SHORT: linear or step weights
// whose values all fit (io::storesShorts writes them so, resampling measures them so).
inline bool weightsFitSnorm16(const Track& t) {
  return t.path == Path::kWeights && t.interpolation != Interpolation::kCubicSpline && !t.values.empty() && fitsSnorm16(t.values);
}

// A unit quaternion as a player decodes it once stored in SHORT: not quite unit. Storing the
// result again gives the same integers.
inline Quat storedAsSnorm16(const Quat& q) {
  return Quat(fromSnorm16(snorm16(q.w)), fromSnorm16(snorm16(q.x)), fromSnorm16(snorm16(q.y)), fromSnorm16(snorm16(q.z)));
}

// The largest rotation angle between a unit quaternion and its stored value, normalised: each
// component is off by at most 0.5/32767, so the four by at most 1/32767, the normalised
// quaternion by at most twice that, and the rotation by twice the quaternion's angle.
constexpr double kSnorm16RotationErrorRad = 4.0 / 32767.0;

}  // namespace rotkey
