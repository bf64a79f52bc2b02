#include "rotkey/chord.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
  // Rotation angles from 1e-9 rad to 170°: the chord's 4-D angle is half of each, so the chord
  // set up by series (up to 0.2 rad of rotation), the polynomial sine and arctangent (up to
  // 0.25 rad of 4-D angle) and the library's all run.
  for (double angle : {1e-9, 1e-5, 0.01, 0.1, 0.126, 0.127, 0.2, 0.2003, 0.3, 0.49, 0.5, 0.51, 0.8, 1.5, 3.0}) {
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

TEST(Chord, TurnsMoreThanIsTheRotationAngleComparedRightUpToIt) {
  for (double angle : {1e-6, 0.1, 1.0, 3.0, kPi * 179 / 180}) {
    for (double factor : {0.5, 1 - 1e-9, 1 - 1e-13, 1.0, 1 + 1e-13, 1 + 1e-9, 1.01}) {
      const auto [a, b] = pairApart(std::min(angle * factor, kPi));
      const Chord chord(a, b, 0.0, 1.0);
      EXPECT_EQ(chord.turnsMoreThan(angle), chord.rotationAngle() > angle) << angle << " " << factor;
    }
    const auto [a, b] = pairApart(angle);
    EXPECT_FALSE(Chord(a, b, 0, 1).turnsMoreThan(Chord(a, b, 0, 1).rotationAngle()));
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

// Two great-circle motions in step, A(s) = (cos s, 0, 0, sin s) and B(s) the same tilted by δ
// out of A's plane, over s in [−α/2, α/2]: furthest apart in the middle, by 1/cos(α/2) of their
// distance at the ends. The largest angle between them inside over the larger at the ends.
double middleOverEnds(double alpha, double delta) {
  const auto angle = [delta](double s) {
    const Quat a(std::cos(s), 0, 0, std::sin(s)), b(std::cos(s) * std::cos(delta), std::cos(s) * std::sin(delta), 0, std::sin(s));
    return angularDistance(a, b);
  };
  double inside = 0;
  for (int j = 1; j < 100; ++j) inside = std::max(inside, angle(alpha * (j / 100.0 - 0.5)));
  return inside / std::max(angle(-alpha / 2), angle(alpha / 2));
}

TEST(Chord, AnArcWithoutMiddleCheckStraysInsideNoMoreThanAtItsEnds) {
  // Where the arc is short, the motions' distance inside is within 0.5% of the ends'; where it
  // is long, it is not, and the arc's middle must be checked.
  for (double alpha : {0.01, 0.1, 0.15}) {
    const double chord = 2 * std::sin(alpha / 2), tolerance = 2 * 0.01;  // the ends' error, about
    ASSERT_FALSE(arcNeedsMiddleCheck(chord, tolerance)) << alpha;
    EXPECT_LE(middleOverEnds(alpha, 0.01), 1.005) << alpha;
  }
  EXPECT_GT(middleOverEnds(0.5, 0.01), 1.03);
  EXPECT_TRUE(arcNeedsMiddleCheck(2 * std::sin(0.25), 0.02));
  EXPECT_TRUE(arcNeedsMiddleCheck(0.01, 0.3));  // a chord this far off has no bound from its ends
}

TEST(Chord, TheLongestArcWithoutMiddleCheckIsWhereTheBoundReachesOnePercent) {
  // arcNeedsMiddleCheck by the bound itself: α = 1.01·chord, β = α + tolerance, a factor
  // 1/(1 − (α² + β²)/8) within 1%, and chords up to 0.3.
  for (double tolerance = 0; tolerance < 0.3; tolerance += 0.0037) {
    for (double chord = 0; chord < 0.35; chord += 0.0011) {
      const double alpha = 1.01 * chord, beta = alpha + tolerance, factor = (alpha * alpha + beta * beta) / 8;
      if (std::fabs(factor - 0.01) < 1e-12 || std::fabs(chord - 0.3) < 1e-12) continue;
      EXPECT_EQ(arcNeedsMiddleCheck(chord, tolerance), !(chord <= 0.3 && factor <= 0.01)) << chord << " " << tolerance;
    }
  }
  EXPECT_LT(longestArcWithoutMiddleCheck(0.29), 0);
}

// Random pairs of constant-speed great-circle motions, A over an arc and B within `tolerance`
// of it at both ends: where the ends are all there is to check, B is within 0.5% of the larger
// end error inside too.
TEST(Chord, WhereAnArcNeedsNoMiddleCheckItsEndsBoundItsInside) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  const auto randomRotation = [&](double angle) { return test::aboutAxis(glm::normalize(Vec3(unit(random), unit(random), unit(random)) + Vec3(0, 0, 1e-3)), angle); };
  int bounded = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double arc = 0.4 * std::fabs(unit(random)), tolerance = 0.1 * std::fabs(unit(random));
    const Quat a0 = randomRotation(3.0), a1 = quatMultiply(a0, randomRotation(arc));
    const Quat b0 = quatMultiply(a0, randomRotation(tolerance)), b1 = quatMultiply(a1, randomRotation(tolerance));
    if (arcNeedsMiddleCheck(quatLength(a0 - a1), tolerance)) continue;
    ++bounded;
    const Chord curve(a0, a1, 0, 1), chord(b0, b1, 0, 1);
    const double ends = std::max(angularDistance(a0, b0), angularDistance(a1, b1));
    for (int j = 1; j < 64; ++j) EXPECT_LE(angularDistance(curve.at(j / 64.0), chord.at(j / 64.0)), 1.005 * ends + 1e-15) << trial << " " << j;
  }
  EXPECT_GT(bounded, 500);
}

// Ends a and b of a random chord |a − b| = length apart (b a turn of a about a random axis).
std::pair<Quat, Quat> randomChord(std::mt19937& random, double length) {
  std::uniform_real_distribution<double> unit(-1, 1);
  const Quat a = test::aboutAxis(glm::normalize(Vec3(unit(random), unit(random), unit(random)) + Vec3(0, 0, 1e-3)), 3 * unit(random));
  const Vec3 axis = glm::normalize(Vec3(unit(random), unit(random), unit(random)) + Vec3(1e-3, 0, 0));
  // |a − b| = 2·sin(θ/4) for a rotation by θ.
  return {a, quatMultiply(a, test::aboutAxis(axis, 4 * std::asin(length / 2)))};
}

// The line between a chord's ends strays from its great circle by at most ChordLine's
// curvature term, which is tight (within 1%) for the longest chords it takes: a smaller
// constant would not bound them. A point beyond the line, on the side away from the circle, is
// where the bound has no slack but that term.
TEST(ChordLine, BoundsTheDistanceFromSlerpUpToItsLongestChord) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  double tightest = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const auto [a, b] = randomChord(random, trial == 0 ? 0.9999 * ChordLine::kMaxChord : ChordLine::kMaxChord * std::fabs(unit(random)));
    const ChordLine line(a, b, 1.0, 1.5);
    ASSERT_TRUE(line.usable()) << trial;
    const Chord chord(a, b, 1.0, 1.5);
    for (int j = 1; j < 16; ++j) {
      const double u = j / 16.0, t = 1.0 + 0.5 * u;
      const Quat on_circle = chord.at(t), on_line = a + (b - a) * u;
      const Quat beyond = on_line - (on_circle - on_line);
      const double distance = quatLength(on_circle - beyond);
      // Within at the bound's own value, a hair above the true distance, and not a hair below.
      const double bound = quatLength(on_line - beyond) + u * (1 - u) * 0.504 * quatDot(b - a, b - a);
      EXPECT_LE(distance, bound * (1 + 1e-12)) << trial << " " << u;
      EXPECT_TRUE(line.within(t, beyond, bound * (1 + 1e-12))) << trial << " " << u;
      EXPECT_FALSE(line.within(t, beyond, bound * (1 - 1e-12))) << trial << " " << u;
      const Quat near = on_circle + Quat(1e-4 * unit(random), 1e-4 * unit(random), 1e-4 * unit(random), 1e-4 * unit(random));
      EXPECT_FALSE(line.within(t, near, quatLength(on_circle - near) * (1 - 1e-12))) << trial << " " << u;
      tightest = std::max(tightest, distance / bound);
      // From the distances to the ends alone, the same answers a little way from the limit.
      for (const Quat& q : {beyond, near}) {
        const double limit = quatLength(on_line - q) + u * (1 - u) * 0.504 * quatDot(b - a, b - a);
        for (const double scale : {1 - 1e-6, 1 + 1e-6}) {
          EXPECT_EQ(line.withinByDistances(t, quatDot(a - q, a - q), quatDot(b - q, b - q), limit * scale), scale > 1) << trial << " " << u;
        }
      }
    }
  }
  EXPECT_GT(tightest, 0.99);
  EXPECT_FALSE(ChordLine(Quat(1, 0, 0, 0), Quat(std::cos(0.33), std::sin(0.33), 0, 0), 0, 1).usable());  // |a − b| = 2·sin(0.165) ≈ 0.33
}

// The parabola through a chord's ends and middle strays from its great circle by at most
// ChordParabola's bound, which is tight (within 5%) for the longest chords it takes: 0.0081 of
// |a − b|³ would not bound them.
TEST(ChordParabola, BoundsTheDistanceFromSlerpUpToItsLongestChord) {
  std::mt19937 random(12);
  std::uniform_real_distribution<double> unit(-1, 1);
  double tightest = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const auto [a, b] = randomChord(random, trial == 0 ? 0.9999 * ChordParabola::kMaxChord : ChordParabola::kMaxChord * std::fabs(unit(random)));
    const ChordParabola parabola(a, b, 1.0, 1.5);
    ASSERT_TRUE(parabola.usable()) << trial;
    EXPECT_NEAR(parabola.bound(), 0.0084 * std::pow(quatLength(b - a), 3), 1e-15) << trial;
    const Chord chord(a, b, 1.0, 1.5);
    for (int j = 0; j <= 64; ++j) {
      const double t = 1.0 + 0.5 * j / 64.0;
      const double distance = std::sqrt(parabola.distanceSquared(t, chord.at(t)));
      EXPECT_LE(distance, parabola.bound() + 1e-15) << trial << " " << j;
      if (parabola.bound() > 1e-6) tightest = std::max(tightest, distance / parabola.bound());
    }
    // Away from the circle, the distance is to the parabola.
    const Quat off = chord.at(1.2) + Quat(0.01, -0.02, 0.005, 0.01);
    EXPECT_NEAR(std::sqrt(parabola.distanceSquared(1.2, off)), quatLength(off - chord.at(1.2)), parabola.bound() + 1e-15) << trial;
  }
  EXPECT_GT(tightest, 0.95);
  EXPECT_FALSE(ChordParabola(Quat(1, 0, 0, 0), Quat(std::cos(0.33), std::sin(0.33), 0, 0), 0, 1).usable());  // |a − b| ≈ 0.33
}

}  // namespace
}  // namespace rotkey
