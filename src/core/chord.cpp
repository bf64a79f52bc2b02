#include "rotkey/chord.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotkey {

Chord::Chord(const Quat& a, const Quat& b, double t0, double t1) : start_(a), t0_(t0), inverse_span_(1.0 / (t1 - t0)) {
  const Quat bb = quatDot(a, b) < 0 ? -b : b;
  // The 4-D angle between a and bb, accurate at both ends (see angularDistance).
  angle_ = 2 * std::atan2(quatLength(a - bb), quatLength(a + bb));
  // bb less its part along a; for nearly equal keys both are tiny and so is sin x, so the
  // rounding of the direction does not show.
  const Quat along = bb - a * quatDot(a, bb);
  const double length = quatLength(along);
  perpendicular_ = length > 0 ? along * (1.0 / length) : Quat(0, 0, 0, 0);
}

Quat Chord::at(double t) const {
  const double x = angle_ * ((t - t0_) * inverse_span_);
  return start_ * std::cos(x) + perpendicular_ * std::sin(x);
}

double chordSquared(const Quat& a, const Quat& b) {
  const double dw = a.w - b.w, dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  const double sw = a.w + b.w, sx = a.x + b.x, sy = a.y + b.y, sz = a.z + b.z;
  return std::min(dw * dw + dx * dx + dy * dy + dz * dz, sw * sw + sx * sx + sy * sy + sz * sz);
}

double angleFromChordSquared(double chord_squared) { return 4 * std::asin(std::min(1.0, std::sqrt(chord_squared) / 2)); }

double chordSquaredFromAngle(double angle) {
  return angle >= kPi ? std::numeric_limits<double>::infinity() : 4 * std::sin(angle / 4) * std::sin(angle / 4);
}

}  // namespace rotkey
