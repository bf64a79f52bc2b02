// Quaternion algebra in double precision.
//
// A quaternion is glm::dquat, which stores x, y, z, w but whose constructor takes (w, x, y, z);
// glTF's xyzw order is converted in exactly one place, include/rotkey/io/xyzw.hpp.
//
// Conventions (lecture, "Quaternion Math" and "Compose Rotations"):
//   q = [w, v] = [cos(θ/2), sin(θ/2)·n] rotates by θ about the unit axis n, counter-clockwise
//   when n points at the viewer (right-handed); it rotates a vector by Rot_q(v) = q v q^-1.
//   Products compose right to left: Rot_q(Rot_p(v)) = Rot_{qp}(v), so q*p means "p, then q".
//   q and -q are the same rotation.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace rotkey {

using Quat = glm::dquat;
using Vec3 = glm::dvec3;

constexpr double kPi = 3.14159265358979323846;

inline Quat identityQuat() { return Quat(1.0, 0.0, 0.0, 0.0); }

// Hamilton product: [s1, v1][s2, v2] = [s1 s2 - v1·v2, s1 v2 + s2 v1 + v1 × v2].
Quat quatMultiply(const Quat& q, const Quat& p);
// [w, -v]; for a unit quaternion this is also the inverse.
Quat quatConjugate(const Quat& q);
// [w, -v] / |q|^2. Precondition: q is not zero.
Quat quatInverse(const Quat& q);
// Inline, with quatLength and quatNormalize: the resampling's inner loops take several a point.
inline double quatDot(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
// hypot-style scaling is unnecessary: readers reject non-finite values and GLM-sized inputs
// never approach overflow; sqrt of the dot keeps this bit-identical to a naive reference.
inline double quatLength(const Quat& q) { return std::sqrt(quatDot(q, q)); }
// q / |q|. Precondition: q is finite and not zero (the readers check this).
inline Quat quatNormalize(const Quat& q) {
  const double n = quatLength(q);
  return Quat(q.w / n, q.x / n, q.y / n, q.z / n);
}
// q or −q (the same rotation), whichever is on previous's side: sign-continuous keys.
inline Quat matchSign(const Quat& previous, const Quat& q) { return quatDot(previous, q) < 0 ? -q : q; }
// The sign of q with w >= 0 (the same rotation); used for canonical forms.
Quat quatCanonical(const Quat& q);

// For a unit quaternion q = [cos θ, sin θ·n]: log q = [0, θ·n] with θ in [0, π].
// The imaginary part is returned; for q = ±identity the axis is undefined and zero is returned.
Vec3 quatLog(const Quat& q);
// exp [0, v] = [cos|v|, sin|v|·v/|v|], accurate for tiny |v| (no division by zero, unlike
// glm::exp without GLM_FORCE_CTOR_INIT).
Quat quatExp(const Vec3& v);
// q^t = exp(t log q) for unit q: the rotation by t times q's angle about q's axis. q is used as
// written (no sign change), so q^t and (-q)^t differ: callers pick the sign first.
Quat quatPow(const Quat& q, double t);

// Rot_q(v) = q v q^-1 for unit q.
Vec3 rotateVector(const Quat& q, const Vec3& v);

// The angle of the rotation taking a to b, in [0, π], modulo sign: 2·acos(min(1, |a·b|)),
// computed as 4·atan2(|a - b|, |a + b|) with b's sign chosen to match a, which stays accurate
// near 0 where acos loses half its digits. Inputs are unit quaternions.
double angularDistance(const Quat& a, const Quat& b);
// An upper bound of angularDistance without a transcendental, at most π/2 times it: with
// c = |a·b| = cos(θ/2), θ/2 <= (π/2)·sin(θ/2) = (π/2)·sqrt(1 − c²) on [0, π/2]. Inline: the
// turn bounds of resampling take one a key.
inline double angularDistanceUpperBound(const Quat& a, const Quat& b) {
  const double c = std::min(1.0, std::fabs(quatDot(a, b)));
  return kPi * std::sqrt(1.0 - c * c);
}

}  // namespace rotkey
