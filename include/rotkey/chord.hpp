// The slerp between two keys as a great circle, for testing it against many points of a curve:
// the reduction's and the tolerance refinement's inner loops. Set up once per pair of keys, a
// point of a short chord costs two short polynomials and a few multiply-adds, and a distance no
// transcendental at all.
#pragma once

#include <algorithm>
#include <cmath>

#include "rotkey/quat.hpp"

namespace rotkey {

namespace chord_polynomials {

// sin(√y)/√y and cos √y by their Taylor polynomials in y = x², for y up to
// Chord::kPolynomialMaxAngle²: the first terms left out are below 1e-19 of the result (y⁷/15!
// and y⁷/14! at the top; below y = 0.0025, x of 0.05 or a rotation of 5.7°, two terms fewer
// leave out y⁵/11! and y⁵/10!). Evaluated in pairs of terms (Estrin's scheme), the chain of
// dependent operations is half Horner's: a scan's points wait on it.
inline double sinOverRoot(double y) {
  const double y2 = y * y;
  if (y <= 0.0025) return (1 - y * (1.0 / 6)) + y2 * ((1.0 / 120 - y * (1.0 / 5040)) + y2 * (1.0 / 362880));
  return (1 - y * (1.0 / 6)) + y2 * ((1.0 / 120 - y * (1.0 / 5040)) + y2 * ((1.0 / 362880 - y * (1.0 / 39916800)) + y2 * (1.0 / 6227020800.0)));
}

inline double cosOfRoot(double y) {
  const double y2 = y * y;
  if (y <= 0.0025) return (1 - y * 0.5) + y2 * ((1.0 / 24 - y * (1.0 / 720)) + y2 * (1.0 / 40320));
  return (1 - y * 0.5) + y2 * ((1.0 / 24 - y * (1.0 / 720)) + y2 * ((1.0 / 40320 - y * (1.0 / 3628800)) + y2 * (1.0 / 479001600)));
}

}  // namespace chord_polynomials

// Slerp from a (at time t0) to b (at t1, sign-matched to a) as a·cos(u x) + p·sin(u x), with p
// the unit quaternion perpendicular to a in their plane, x the angle between them and u from 0
// to 1.
class Chord {
 public:
  // Up to this 4-D angle, sin and cos by their Taylor polynomials: seven multiply-adds each are
  // a fifth of a sincos call. The reduction and the refinement test short chords, at many
  // points each (inline: their loops call at() once a point).
  static constexpr double kPolynomialMaxAngle = 0.25;

  Chord(const Quat& a, const Quat& b, double t0, double t1);
  Quat at(double t) const {
    const double u = (t - t0_) * inverse_span_;
    const double y = u * u * angle_squared_;  // (u x)²
    // p · sin(u x) = direction_ · sin(u x) / x.
    if (!(y <= kPolynomialMaxAngle * kPolynomialMaxAngle)) return farAt(u);
    return start_ * chord_polynomials::cosOfRoot(y) + direction_ * (u * chord_polynomials::sinOverRoot(y));
  }
  // The angle between the two rotations (twice the 4-D angle the chord spans): angularDistance.
  double rotationAngle() const;
  // rotationAngle() > angle, mostly without its root (the reduction asks it of every chord).
  bool turnsMoreThan(double angle) const {
    const double half_squared = 0.25 * angle * angle;
    if (angle_squared_ < half_squared * (1 - 1e-12)) return false;
    if (angle_squared_ > half_squared * (1 + 1e-12)) return true;
    return rotationAngle() > angle;
  }

 private:
  Quat start_;
  Quat direction_;        // p · x
  double angle_squared_;  // x²
  double t0_, inverse_span_;

  Quat farAt(double u) const;  // at() beyond kPolynomialMaxAngle
};

// How far a point is from slerp between a and b, bounded without setting up their Chord: the
// straight 4-D line L(u) = a + u·(b − a) is within u(1 − u)·X²/2 of slerp's great circle c(u)
// (c − L is zero at both ends and (c − L)'' = c'' has length X², X the 4-D angle between a
// and b), and X ≤ 1.0038·|a − b| up to |a − b| = kMaxChord, so X²/2 ≤ 0.504·|a − b|². A chord
// within a tolerance by this bound at every point is within it; where most are (the
// refinement's grid intervals), a point costs a line instead of a Chord's set-up and polynomials.
class ChordLine {
 public:
  static constexpr double kMaxChord = 0.3;

  // b sign-matched to a (a · b ≥ 0), t1 > t0.
  ChordLine(const Quat& a, const Quat& b, double t0, double t1)
      : start_(a), step_(b - a), t0_(t0), span_(t1 - t0), chord_squared_(quatDot(step_, step_)), curvature_(0.504 * chord_squared_) {}
  // |a − b| ≤ kMaxChord, which also puts b on a's side (a · b ≥ 0.955).
  bool usable() const { return chord_squared_ <= kMaxChord * kMaxChord; }
  // Whether |c(u) − q| ≤ distance at time t in [t0, t1] by the bound (when usable()). Squared:
  // no root to wait for.
  bool within(double t, const Quat& q, double distance) const {
    const double u = (t - t0_) / span_;
    const Quat off_line = start_ + step_ * u - q;
    const double room = distance - u * (1 - u) * curvature_;
    return room >= 0 && quatDot(off_line, off_line) <= room * room;
  }
  // within(t, q, distance) from q's squared distances to a and b alone: by Stewart's theorem
  // |L(u) − q|² = (1 − u)·|a − q|² + u·|b − q|² − u(1 − u)·|a − b|².
  bool withinByDistances(double t, double to_start_squared, double to_end_squared, double distance) const {
    const double u = (t - t0_) / span_, inner = u * (1 - u);
    const double room = distance - inner * curvature_;
    return room >= 0 && (1 - u) * to_start_squared + u * to_end_squared - inner * chord_squared_ <= room * room;
  }

 private:
  Quat start_, step_;
  double t0_, span_;
  double chord_squared_;  // |a − b|²
  double curvature_;      // 0.504·|a − b|²: the bound of |c − L| is u(1 − u) times this
};

// The parabola P(u) = a + u·(b − a) + 4u(1 − u)·κ·(a + b), κ = 1/|a + b| − 1/2, through slerp's
// ends and middle, is within 0.0084·|a − b|³ of slerp's great circle c(u) up to |a − b| =
// kMaxChord. In the orthonormal basis (a + b)/|a + b|, (b − a)/|b − a| of their plane, with h
// half the 4-D angle and s = u − 1/2, c = (cos 2hs, sin 2hs) and P = (1 − 4s²(1 − cos h),
// 2s·sin h). By Taylor's theorem with its remainder, the first coordinates differ by at most
// h⁴/96 + h⁶/720 and the second by at most h³·max|s − 4s³|/3 + h⁵/120 = h³/(9√3) + h⁵/120;
// h ≤ 1.0038·|a − b|/2 up to kMaxChord, and the sum is at most 0.00834·|a − b|³ (its largest
// value is 0.0081·|a − b|³). For the reduction's chords this is a few thousandths of the
// tolerance: a point nearer than the tolerance by more than the bound is within, one farther by
// more is beyond, and only the few in between need a Chord.
class ChordParabola {
 public:
  static constexpr double kMaxChord = 0.3;

  ChordParabola(const Quat& a, const Quat& b, double t0, double t1)
      : start_(a), step_(b - a), t0_(t0), inverse_span_(1.0 / (t1 - t0)), chord_squared_(quatDot(step_, step_)) {
    const Quat sum = a + b;
    bulge_ = sum * (1 / std::sqrt(quatDot(sum, sum)) - 0.5);
  }
  // |a − b| ≤ kMaxChord (which also puts b on a's side: a · b ≥ 0.955).
  bool usable() const { return chord_squared_ <= kMaxChord * kMaxChord; }
  // How far P may be from the great circle (when usable()).
  double bound() const { return 0.0084 * chord_squared_ * std::sqrt(chord_squared_); }
  // |P(u) − q|² at time t.
  double distanceSquared(double t, const Quat& q) const {
    const double u = (t - t0_) * inverse_span_;
    const Quat off = start_ + step_ * u + bulge_ * (4 * u * (1 - u)) - q;
    return quatDot(off, off);
  }

 private:
  Quat start_, step_;
  Quat bulge_;  // κ·(a + b)
  double t0_, inverse_span_;
  double chord_squared_;  // |a − b|²
};

// |a − b|² with b's sign matched to a: for unit quaternions 4·sin²(θ/4), θ the angle between
// the rotations. It grows with θ and is exact for small angles (no 1 − cos cancellation), so
// chords are compared by it and converted to an angle once at the end.
inline double chordSquared(const Quat& a, const Quat& b) {
  const double dw = a.w - b.w, dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  const double difference = dw * dw + dx * dx + dy * dy + dz * dz;
  // |a − b|² + |a + b|² = 4: up to 1.9 the difference is the smaller, and nearly always it is.
  if (difference <= 1.9) return difference;
  const double sw = a.w + b.w, sx = a.x + b.x, sy = a.y + b.y, sz = a.z + b.z;
  return std::min(difference, sw * sw + sx * sx + sy * sy + sz * sz);
}
double angleFromChordSquared(double chord_squared);
// angleFromChordSquared squared, without its asin for small angles: an RMS over many points.
double squaredAngleFromChordSquared(double chord_squared);
// The chordSquared of angle θ (infinite from π on, beyond any chordSquared).
double chordSquaredFromAngle(double angle);

// Whether a chord held to `tolerance` (an angle) at both ends of an arc, a piece of one great
// circle with its ends `arc_chord` apart (|a − b| in 4-D), can stray from the arc inside by more
// than 0.5% (in angle) over its larger end error: if not, the ends are all there is to check.
bool arcNeedsMiddleCheck(double arc_chord, double tolerance);
// The arc_chord up to which arcNeedsMiddleCheck says no (below 0: none), for comparing many.
double longestArcWithoutMiddleCheck(double tolerance);

}  // namespace rotkey
