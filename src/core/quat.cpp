#include "rotkey/quat.hpp"

#include <algorithm>
#include <cmath>

namespace rotkey {

Quat quatMultiply(const Quat& q, const Quat& p) {
  return Quat(q.w * p.w - q.x * p.x - q.y * p.y - q.z * p.z,
              q.w * p.x + p.w * q.x + (q.y * p.z - q.z * p.y),
              q.w * p.y + p.w * q.y + (q.z * p.x - q.x * p.z),
              q.w * p.z + p.w * q.z + (q.x * p.y - q.y * p.x));
}

Quat quatConjugate(const Quat& q) { return Quat(q.w, -q.x, -q.y, -q.z); }

Quat quatInverse(const Quat& q) {
  const double n2 = quatDot(q, q);
  return Quat(q.w / n2, -q.x / n2, -q.y / n2, -q.z / n2);
}

Quat quatCanonical(const Quat& q) { return q.w < 0.0 ? -q : q; }

Vec3 quatLog(const Quat& q) {
  const Vec3 v(q.x, q.y, q.z);
  const double s = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (s == 0.0) return Vec3(0.0);
  const double theta = std::atan2(s, q.w);  // in [0, π]; atan2 is accurate at both ends
  return v * (theta / s);
}

Quat quatExp(const Vec3& v) {
  const double theta = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  // sin(θ)/θ by its Taylor series where the division would lose digits; the series error
  // θ^4/120 is below 1e-17 for θ < 1e-4.
  const double sinc = theta < 1e-4 ? 1.0 - theta * theta / 6.0 : std::sin(theta) / theta;
  return Quat(std::cos(theta), v.x * sinc, v.y * sinc, v.z * sinc);
}

Quat quatPow(const Quat& q, double t) { return quatExp(quatLog(q) * t); }

Vec3 rotateVector(const Quat& q, const Vec3& v) {
  // q v q^-1 expanded: v + 2w (u × v) + 2 u × (u × v), u = vector part; identical for unit q.
  const Vec3 u(q.x, q.y, q.z);
  const Vec3 uv = glm::cross(u, v);
  const Vec3 uuv = glm::cross(u, uv);
  return v + 2.0 * (q.w * uv + uuv);
}

double angularDistance(const Quat& a, const Quat& b) {
  const Quat bb = quatDot(a, b) < 0.0 ? -b : b;
  const Quat diff = a - bb;
  const Quat sum = a + bb;
  // With cos φ = a·b (φ the arc on the 4-sphere), |a - b| = 2 sin(φ/2) and |a + b| = 2 cos(φ/2);
  // the rotation angle is 2φ.
  return 4.0 * std::atan2(quatLength(diff), quatLength(sum));
}

}  // namespace rotkey
