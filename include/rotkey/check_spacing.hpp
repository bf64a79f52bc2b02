// How far a smooth rotation curve can stray between the points it was checked at, for curves
// that are not chains of great-circle arcs (Bézier, squad, Euler and other parameter lerps).
#pragma once

#include <cstddef>

#include "rotkey/quat.hpp"

namespace rotkey {

// Between neighbouring points t_j and t_{j+1}, h apart, a curve c leaves the constant-speed
// great circle g through c_j and c_{j+1} by at most h²/8 · sup|c'' − g''| in R⁴ (the
// interpolation error of c − g, which vanishes at both ends), with |g''| = ω², ω = |c_{j+1} −
// c_j| / h. A chord that is within d_j and d_{j+1} of the curve at the two points is then
// within max(d_j, d_{j+1}) + that much of it between them. sup|c''| is estimated as
// kAccelerationFactor times the largest second difference of three neighbouring points on one
// smooth piece of the curve (docs/numerics.md, "Between check points").
constexpr double kAccelerationFactor = 2.0;

struct CheckSpacing {
  double acceleration = 0;  // the estimate of sup|c''|, in R⁴ per second squared
  double excess = 0;        // max over neighbours of h²/8 · (acceleration + ω²), an R⁴ distance
};

// The points are (t0, q0), (times[k], values[k]) for k < count, and (t1, q1): times
// nondecreasing (a point within a millionth of t1 − t0 of the last is left out), unit
// quaternions along the curve (a sign flip between neighbours is undone). bends[k] says the
// curve may bend sharply at point k (an input key: Euler lerp turns a corner there), so no
// second difference is taken around it; the curve is smooth between such points. The
// acceleration is at least `known_acceleration` (an estimate from other points of the same
// stretch of curve). Cost: O(count).
CheckSpacing checkSpacing(double t0, const Quat& q0, const double* times, const Quat* values, const unsigned char* bends, size_t count,
                          double t1, const Quat& q1, double known_acceleration = 0);

}  // namespace rotkey
