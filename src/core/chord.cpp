#include "rotkey/chord.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotkey {

namespace {

// Up to this angle, sin and cos by their Taylor polynomials: the first terms left out
// (x¹⁵/15!, x¹⁴/14!) are below 1e-19 of the result, and seven multiply-adds each are a fifth
// of a sincos call. The reduction and the refinement test short chords, at many points each.
constexpr double kPolynomialMaxAngle = 0.25;

// atan2(difference, sum) for the lengths |a − b| and |a + b| of two unit quaternions: half
// the angle between them. Up to half of kPolynomialMaxAngle, r = difference/sum is at most
// 0.126 and atan r = r − r³/3 + r⁵/5 − … needs ten terms to leave out less than 1e-18 of it;
// up to r² = 1e-3 (keys 7° apart), six.
double halfAngle(double difference, double sum) {
  if (!(difference <= sum * 0.1257)) return std::atan2(difference, sum);
  const double r = difference / sum, r2 = r * r;
  if (r2 <= 1e-3) return r * (1 - r2 * (1.0 / 3 - r2 * (1.0 / 5 - r2 * (1.0 / 7 - r2 * (1.0 / 9 - r2 * (1.0 / 11))))));
  return r * (1 - r2 * (1.0 / 3 - r2 * (1.0 / 5 - r2 * (1.0 / 7 - r2 * (1.0 / 9 - r2 * (1.0 / 11 - r2 * (1.0 / 13 - r2 * (1.0 / 15 - r2 * (1.0 / 17 - r2 * (1.0 / 19))))))))));
}

void smallSinCos(double x, double* sine, double* cosine) {
  const double x2 = x * x;
  if (x2 <= 0.0025) {  // |x| ≤ 0.05 (a chord of 5.7°): x¹¹/11! and x¹⁰/10! are below 1e-19
    *sine = x * (1 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880)))));
    *cosine = 1 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320))));
    return;
  }
  *sine = x * (1 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800 + x2 * (1.0 / 6227020800.0)))))));
  *cosine = 1 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320 + x2 * (-1.0 / 3628800 + x2 * (1.0 / 479001600))))));
}

}  // namespace

Chord::Chord(const Quat& a, const Quat& b, double t0, double t1) : start_(a), t0_(t0), inverse_span_(1.0 / (t1 - t0)) {
  const Quat bb = quatDot(a, b) < 0 ? -b : b;
  // The 4-D angle between a and bb, accurate at both ends (see angularDistance).
  angle_ = 2 * halfAngle(quatLength(a - bb), quatLength(a + bb));
  // bb less its part along a; for nearly equal keys both are tiny and so is sin x, so the
  // rounding of the direction does not show.
  const Quat along = bb - a * quatDot(a, bb);
  const double length = quatLength(along);
  perpendicular_ = length > 0 ? along * (1.0 / length) : Quat(0, 0, 0, 0);
}

Quat Chord::at(double t) const {
  const double x = angle_ * ((t - t0_) * inverse_span_);
  double sine, cosine;
  if (std::fabs(x) <= kPolynomialMaxAngle) {
    smallSinCos(x, &sine, &cosine);
  } else {
    sine = std::sin(x);
    cosine = std::cos(x);
  }
  return start_ * cosine + perpendicular_ * sine;
}

double chordSquared(const Quat& a, const Quat& b) {
  const double dw = a.w - b.w, dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  const double sw = a.w + b.w, sx = a.x + b.x, sy = a.y + b.y, sz = a.z + b.z;
  return std::min(dw * dw + dx * dx + dy * dy + dz * dz, sw * sw + sx * sx + sy * sy + sz * sz);
}

double angleFromChordSquared(double chord_squared) { return 4 * std::asin(std::min(1.0, std::sqrt(chord_squared) / 2)); }

double squaredAngleFromChordSquared(double c) {
  // (4·asin(√c / 2))² = 8 Σ cⁿ / (n² C(2n, n)): up to c = 0.01 (11.5°) the terms left out are
  // below 1e-17 of the sum.
  if (c > 0.01) return angleFromChordSquared(c) * angleFromChordSquared(c);
  return c * (4 + c * (1.0 / 3 + c * (2.0 / 45 + c * (1.0 / 140 + c * (2.0 / 1575 + c * (1.0 / 4158 + c * (1.0 / 21021)))))));
}

double chordSquaredFromAngle(double angle) {
  return angle >= kPi ? std::numeric_limits<double>::infinity() : 4 * std::sin(angle / 4) * std::sin(angle / 4);
}

bool arcNeedsMiddleCheck(double arc_chord, double tolerance) {
  // Two constant-speed great-circle motions A and B over time T, with 4-D angles α and β, part
  // by g = |A − B|², and g'' = 2|A' − B'|² − (α² + β²)·g/T² ≥ −(α² + β²)·max g/T²: g rises
  // above its larger end value by at most a factor 1/(1 − (α² + β²)/8). β, the chord's, is at
  // most α plus the errors at the ends (half the tolerance each, in 4-D); α ≤ 1.01·arc_chord
  // up to arc_chord = 0.3. A factor within 1% is within 0.5% in angle.
  const double alpha = 1.01 * arc_chord, beta = alpha + tolerance;
  return !(arc_chord <= 0.3 && (alpha * alpha + beta * beta) / 8 <= 0.01);
}

}  // namespace rotkey
