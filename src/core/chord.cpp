#include "rotkey/chord.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotkey {

namespace {

// atan2(difference, sum) for the lengths |a − b| and |a + b| of two unit quaternions: half
// the angle between them. Up to half of Chord::kPolynomialMaxAngle, r = difference/sum is at
// most 0.126 and atan r = r − r³/3 + r⁵/5 − … needs ten terms to leave out less than 1e-18 of
// it.
double halfAngle(double difference, double sum) {
  if (!(difference <= sum * 0.1257)) return std::atan2(difference, sum);
  const double r = difference / sum, r2 = r * r;
  return r * (1 - r2 * (1.0 / 3 - r2 * (1.0 / 5 - r2 * (1.0 / 7 - r2 * (1.0 / 9 - r2 * (1.0 / 11 - r2 * (1.0 / 13 - r2 * (1.0 / 15 - r2 * (1.0 / 17 - r2 * (1.0 / 19))))))))));
}

// Up to this 4-D chord squared c (a rotation of 11.5°), a chord is set up from c by two series
// alone, both in c and evaluated side by side: no square root, no division, no arctangent. The
// reduction and the refinement set up a chord for every few points they test, and wait for it.
constexpr double kSeriesMaxChordSquared = 0.01;

// x / sin x for the 4-D angle x of the chord c: with s = sin(x/2) = √c/2 it is
// asin s / (s √(1 − s²)) = Σ 4ⁿ (n!)² / (2n + 1)! · s²ⁿ. Up to c = kSeriesMaxChordSquared,
// s² ≤ 0.0025 and the terms left out are below 2e-19 of the sum. In pairs of terms, as
// chord_polynomials.
double angleOverSineFromChordSquared(double c) {
  const double w = c / 4, w2 = w * w;
  return (1 + w * (2.0 / 3)) + w2 * ((8.0 / 15 + w * (16.0 / 35)) + w2 * ((128.0 / 315 + w * (256.0 / 693)) + w2 * (1024.0 / 3003)));
}

}  // namespace

Chord::Chord(const Quat& a, const Quat& b, double t0, double t1) : start_(a), t0_(t0), inverse_span_(1.0 / (t1 - t0)) {
  const Quat bb = quatDot(a, b) < 0 ? -b : b;
  const Quat difference = a - bb;
  const double chord_squared = quatDot(difference, difference);
  // bb less its part along a: p · sin x.
  const Quat along = bb - a * quatDot(a, bb);
  if (chord_squared <= kSeriesMaxChordSquared) {
    // The 4-D angle is half the rotation angle.
    angle_squared_ = squaredAngleFromChordSquared(chord_squared) / 4;
    direction_ = along * angleOverSineFromChordSquared(chord_squared);
    return;
  }
  // The 4-D angle between a and bb, accurate at both ends (see angularDistance).
  const double angle = 2 * halfAngle(quatLength(difference), quatLength(a + bb));
  angle_squared_ = angle * angle;
  // For nearly equal keys `along` is tiny and so is sin x, so the rounding of its direction
  // does not show.
  const double length = quatLength(along);
  direction_ = length > 0 ? along * (angle / length) : Quat(0, 0, 0, 0);
}

double Chord::rotationAngle() const { return 2 * std::sqrt(angle_squared_); }

Quat Chord::farAt(double u) const {
  const double angle = std::sqrt(angle_squared_);
  return start_ * std::cos(u * angle) + direction_ * (std::sin(u * angle) / angle);
}

double angleFromChordSquared(double chord_squared) { return 4 * std::asin(std::min(1.0, std::sqrt(chord_squared) / 2)); }

double squaredAngleFromChordSquared(double c) {
  // (4·asin(√c / 2))² = 8 Σ cⁿ / (n² C(2n, n)): up to c = 0.01 (11.5°) the terms left out are
  // below 1e-17 of the sum. In pairs of terms, as chord_polynomials.
  if (c > 0.01) return angleFromChordSquared(c) * angleFromChordSquared(c);
  const double c2 = c * c;
  return c * ((4 + c * (1.0 / 3)) + c2 * ((2.0 / 45 + c * (1.0 / 140)) + c2 * ((2.0 / 1575 + c * (1.0 / 4158)) + c2 * (1.0 / 21021))));
}

double chordSquaredFromAngle(double angle) {
  return angle >= kPi ? std::numeric_limits<double>::infinity() : 4 * std::sin(angle / 4) * std::sin(angle / 4);
}

double longestArcWithoutMiddleCheck(double tolerance) {
  // Two constant-speed great-circle motions A and B over time T, with 4-D angles α and β, part
  // by g = |A − B|², and g'' = 2|A' − B'|² − (α² + β²)·g/T² ≥ −(α² + β²)·max g/T²: g rises
  // above its larger end value by at most a factor 1/(1 − (α² + β²)/8). β, the chord's, is at
  // most α plus the errors at the ends (half the tolerance each, in 4-D); α ≤ 1.01·arc_chord
  // up to arc_chord = 0.3. A factor within 1% is within 0.5% in angle: (α² + β²)/8 ≤ 0.01 with
  // β = α + tolerance, that is 2α² + 2α·tolerance + tolerance² ≤ 0.08.
  if (!(tolerance * tolerance <= 0.08)) return -1;
  const double alpha = (std::sqrt(0.16 - tolerance * tolerance) - tolerance) / 2;
  return std::min(0.3, alpha / 1.01);
}

bool arcNeedsMiddleCheck(double arc_chord, double tolerance) { return !(arc_chord <= longestArcWithoutMiddleCheck(tolerance)); }

}  // namespace rotkey
