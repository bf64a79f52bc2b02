#include "rotkey/chord.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rotation_matchers.hpp"
#include "rotkey/interpolate.hpp"

namespace rotkey {
namespace {

using test::aboutAxis;

// A key and one rotated from it by `angle` about a skew axis.
std::pair<Quat, Quat> pairApart(double angle) {
  const Quat a = aboutAxis(glm::normalize(Vec3(0.3, -0.5, 0.8)), 0.7);
  return {a, quatMultiply(a, aboutAxis(glm::normalize(Vec3(1, 2, -0.5)), angle))};
}

TEST(Chord, IsSlerpOnBothSidesOfWhereItsPolynomialsStop) {
  // Rotation angles from 1e-9 rad to 170°: the chord's 4-D angle is half of each, so the
  // polynomial sine and arctangent (up to 0.25 rad of 4-D angle) and the library's both run.
  for (double angle : {1e-9, 1e-5, 0.01, 0.1, 0.3, 0.49, 0.5, 0.51, 0.8, 1.5, 3.0}) {
    const auto [a, b] = pairApart(angle);
    const Chord chord(a, b, 2.0, 2.5);
    EXPECT_NEAR(chord.rotationAngle(), angularDistance(a, b), 1e-15 * (1 + angle)) << angle;
    for (double u = 0; u <= 1; u += 1.0 / 32) {
      const Quat expected = slerp(a, b, u), q = chord.at(2.0 + 0.5 * u);
      EXPECT_NEAR(q.w, expected.w, 1e-15) << angle << " " << u;
      EXPECT_NEAR(q.x, expected.x, 1e-15) << angle << " " << u;
      EXPECT_NEAR(q.y, expected.y, 1e-15) << angle << " " << u;
      EXPECT_NEAR(q.z, expected.z, 1e-15) << angle << " " << u;
    }
  }
}

TEST(Chord, TakesTheShortPathWhateverTheSecondKeysSign) {
  const auto [a, b] = pairApart(0.2);
  const Chord chord(a, -b, 0.0, 1.0);
  EXPECT_NEAR(chord.rotationAngle(), 0.2, 1e-15);
  const Quat end = chord.at(1.0);
  EXPECT_NEAR(chordSquared(end, b), 0.0, 1e-30);
  EXPECT_GT(quatDot(end, b), 0.0);
}

TEST(Chord, SquaredAngleIsTheAngleSquaredOnBothSidesOfWhereItsPolynomialStops) {
  for (double angle : {0.0, 1e-9, 1e-5, 0.001, 0.1, 0.19, 0.2, 0.21, 1.0, 3.0}) {
    const auto [a, b] = pairApart(angle);
    const double c = chordSquared(a, b);
    const double expected = angleFromChordSquared(c) * angleFromChordSquared(c);
    EXPECT_NEAR(squaredAngleFromChordSquared(c), expected, 4e-16 * expected) << angle;
  }
}

}  // namespace
}  // namespace rotkey
