// The slerp between two keys as a great circle, for testing it against many points of a curve:
// the reduction's and the tolerance refinement's inner loops. Set up once per pair of keys, a
// point costs one sincos and a few multiply-adds, and a distance no transcendental at all.
#pragma once

#include "rotkey/quat.hpp"

namespace rotkey {

// Slerp from a (at time t0) to b (at t1, sign-matched to a) as a·cos(u x) + p·sin(u x), with p
// the unit quaternion perpendicular to a in their plane, x the angle between them and u from 0
// to 1.
class Chord {
 public:
  Chord(const Quat& a, const Quat& b, double t0, double t1);
  Quat at(double t) const;
  // The angle between the two rotations (twice the 4-D angle the chord spans): angularDistance.
  double rotationAngle() const;

 private:
  Quat start_;
  Quat direction_;        // p · x
  double angle_squared_;  // x²
  double t0_, inverse_span_;
};

// |a − b|² with b's sign matched to a: for unit quaternions 4·sin²(θ/4), θ the angle between
// the rotations. It grows with θ and is exact for small angles (no 1 − cos cancellation), so
// chords are compared by it and converted to an angle once at the end.
double chordSquared(const Quat& a, const Quat& b);
double angleFromChordSquared(double chord_squared);
// angleFromChordSquared squared, without its asin for small angles: an RMS over many points.
double squaredAngleFromChordSquared(double chord_squared);
// The chordSquared of angle θ (infinite from π on, beyond any chordSquared).
double chordSquaredFromAngle(double angle);

// Whether a chord held to `tolerance` (an angle) at both ends of an arc, a piece of one great
// circle with its ends `arc_chord` apart (|a − b| in 4-D), can stray from the arc inside by more
// than 0.5% (in angle) over its larger end error: if not, the ends are all there is to check.
bool arcNeedsMiddleCheck(double arc_chord, double tolerance);

}  // namespace rotkey
