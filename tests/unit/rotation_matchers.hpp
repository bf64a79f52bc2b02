// Test helpers: rotations compared by angle modulo sign (STYLE, habit 3), random rotations.
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "rotkey/quat.hpp"

namespace rotkey::test {

// Passes when a and b are the same rotation to within tolerance_rad (q and -q are equal).
inline ::testing::AssertionResult sameRotation(const Quat& a, const Quat& b, double tolerance_rad) {
  const double angle = angularDistance(quatNormalize(a), quatNormalize(b));
  if (angle <= tolerance_rad) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "rotations differ by " << angle << " rad (limit " << tolerance_rad << "): [w "
         << a.w << ", x " << a.x << ", y " << a.y << ", z " << a.z << "] vs [w " << b.w << ", x "
         << b.x << ", y " << b.y << ", z " << b.z << "]";
}

// Uniformly distributed unit quaternions (Shoemake's subgroup algorithm), fixed seed.
inline std::vector<Quat> randomRotations(size_t count, unsigned seed = 12345) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Quat> out;
  for (size_t n = 0; n < count; ++n) {
    const double u1 = unit(engine), u2 = unit(engine), u3 = unit(engine);
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    out.emplace_back(b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2),
                     a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3));
  }
  return out;
}

// `count` increasing key times from `start`, gaps drawn uniformly from [min_gap, max_gap).
inline std::vector<double> unevenTimes(size_t count, double start, double min_gap, double max_gap, unsigned seed) {
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> gap(min_gap, max_gap);
  std::vector<double> times = {start};
  while (times.size() < count) times.push_back(times.back() + gap(engine));
  return times;
}

inline Quat aboutAxis(const Vec3& axis, double angle) {
  const Vec3 n = glm::normalize(axis);
  return Quat(std::cos(angle / 2), n.x * std::sin(angle / 2), n.y * std::sin(angle / 2),
              n.z * std::sin(angle / 2));
}

// Rotations that break naive code: identity, near identity, 180° turns about axes and
// diagonals, just short of 180°, and their negations.
inline std::vector<Quat> hardRotations() {
  std::vector<Quat> out = {identityQuat()};
  const std::vector<Vec3> axes = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 0),
                                  Vec3(1, 1, 1), Vec3(-1, 2, 0.5)};
  for (const Vec3& axis : axes) {
    for (double angle : {1e-15, 1e-9, 1e-5, kPi / 2, kPi - 1e-9, kPi, -kPi / 3}) {
      out.push_back(aboutAxis(axis, angle));
    }
  }
  const size_t count = out.size();
  for (size_t n = 0; n < count; ++n) out.push_back(-out[n]);
  return out;
}

}  // namespace rotkey::test
