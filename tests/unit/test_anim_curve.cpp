#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rotkey/anim_curve.hpp"
#include "rotkey/rotation.hpp"

namespace rotkey {
namespace {

// Keys a and b one second apart, cubic with slopes s0, s1 and the given weights.
AnimCurve cubic(double v0, double s0, double w0, double v1, double s1, double w1) {
  CurveKey a{0.0, v0, CurveSegment::kCubic, w0, w0 * s0, 0, 0};
  CurveKey b{1.0, v1, CurveSegment::kLinear, 0, 0, w1, w1 * s1};
  return AnimCurve{{a, b}, 0};
}

TEST(AnimCurve, UnweightedCubicIsTheHermiteWithTheSlopes) {
  const AnimCurve c = cubic(1, 4, 1.0 / 3, 3, -2, 1.0 / 3);
  for (double u = 0; u <= 1; u += 1.0 / 64) {
    const double hermite = (2 * u * u * u - 3 * u * u + 1) * 1 + (u * u * u - 2 * u * u + u) * 4 + (-2 * u * u * u + 3 * u * u) * 3 + (u * u * u - u * u) * -2;
    EXPECT_NEAR(evaluateCurve(c, u), hermite, 1e-13) << u;
  }
}

TEST(AnimCurve, WeightedCubicSolvesItsBezierForTime) {
  const AnimCurve c = cubic(0, 3, 0.7, 1, 0, 0.1);
  for (double s = 0; s <= 1; s += 1.0 / 32) {  // a point of the Bézier and the time it is at
    const double r = 1 - s;
    const double x = 3 * r * r * s * 0.7 + 3 * r * s * s * 0.9 + s * s * s;
    const double y = 3 * r * r * s * (0.7 * 3) + 3 * r * s * s * 1 + s * s * s * 1;
    EXPECT_NEAR(evaluateCurve(c, x), y, 1e-12) << s;
  }
}

TEST(AnimCurve, HoldsAndEnds) {
  AnimCurve c{{{0.0, 5, CurveSegment::kConstant}, {1.0, 7, CurveSegment::kConstantNext}, {2.0, 9, CurveSegment::kLinear}}, -1};
  EXPECT_EQ(evaluateCurve(c, -1), 5);
  EXPECT_EQ(evaluateCurve(c, 0.99), 5);
  EXPECT_EQ(evaluateCurve(c, 1.0), 7);
  EXPECT_EQ(evaluateCurve(c, 1.01), 9);
  EXPECT_EQ(evaluateCurve(c, 3), 9);
  EXPECT_EQ(evaluateCurve(AnimCurve{{}, -1}, 0.5), -1);
}

TEST(EulerCurves, PreAndPostWrapTheAngles) {
  EulerCurves e;
  e.euler = {{{2, 0, 1}}, EulerFrame::kExtrinsic};
  e.angles[0].default_value = 0.3;
  e.angles[1].default_value = -0.2;
  e.angles[2].default_value = 1.1;
  e.pre = quatFromAxisAngle(glm::normalize(Vec3(1, 2, 3)), 0.7);
  e.post = quatConjugate(e.pre);
  const Quat inner = quatFromEuler(Vec3(0.3, -0.2, 1.1), e.euler);
  const Quat q = evaluateEulerCurves(e, 0.0);
  const Quat expected = quatMultiply(quatMultiply(e.pre, inner), e.post);
  EXPECT_NEAR(std::fabs(quatDot(q, expected)), 1.0, 1e-15);
}

// A curve of every kind of segment, keys at uneven times: cubic weighted and not, linear, holds.
AnimCurve mixedCurve(std::mt19937& rng, int keys) {
  std::uniform_real_distribution<double> value(-2, 2), gap(0.05, 0.5), weight(0.05, 0.6);
  AnimCurve c;
  double t = 0;
  for (int k = 0; k < keys; ++k, t += gap(rng)) {
    const CurveSegment kind = static_cast<CurveSegment>(k % 4);
    c.keys.push_back({t, value(rng), kind, 0, 0, 0, 0});
  }
  for (size_t k = 0; k + 1 < c.keys.size(); ++k) {
    const double h = c.keys[k + 1].time - c.keys[k].time;
    const double w0 = k % 3 ? h / 3 : weight(rng) * h, w1 = k % 5 ? h / 3 : weight(rng) * h;
    c.keys[k].right_dx = w0;
    c.keys[k].right_dy = w0 * value(rng) * 4;
    c.keys[k + 1].left_dx = w1;
    c.keys[k + 1].left_dy = w1 * value(rng) * 4;
  }
  return c;
}

TEST(AnimCurve, AHintedSearchAgreesWithTheBinaryOneFromAnyHint) {
  std::mt19937 rng(3);
  const AnimCurve c = mixedCurve(rng, 40);
  std::uniform_real_distribution<double> time(-0.5, c.keys.back().time + 0.5);
  size_t hint = 0;
  for (int i = 0; i < 2000; ++i) {
    // Forward runs, jumps back, and now and then a hint from another curve.
    const double t = i % 7 ? time(rng) : c.keys[static_cast<size_t>(i) % c.keys.size()].time;
    if (i % 97 == 0) hint = 1000;
    EXPECT_EQ(evaluateCurve(c, t, &hint), evaluateCurve(c, t)) << t;
  }
  hint = 0;
  for (double t = -0.1; t < c.keys.back().time + 0.1; t += 1e-3) ASSERT_EQ(evaluateCurve(c, t, &hint), evaluateCurve(c, t)) << t;
}

TEST(AnimCurve, TheVariationBoundHoldsOnEveryInterval) {
  std::mt19937 rng(5);
  const AnimCurve c = mixedCurve(rng, 31);  // a key pair for every tenth interval
  const double end = c.keys.back().time;
  std::uniform_real_distribution<double> time(-0.2, end + 0.2);
  for (int i = 0; i < 300; ++i) {
    double t0 = time(rng), t1 = time(rng);
    if (t1 < t0) std::swap(t0, t1);
    if (i % 10 == 0) t0 = c.keys[static_cast<size_t>(i / 10)].time, t1 = c.keys[static_cast<size_t>(i / 10) + 1].time;
    double variation = 0, previous = evaluateCurve(c, t0);
    for (int j = 1; j <= 400; ++j) {
      const double v = evaluateCurve(c, t0 + (t1 - t0) * j / 400);
      variation += std::fabs(v - previous);
      previous = v;
    }
    EXPECT_LE(variation, curveVariationBound(c, t0, t1) * (1 + 1e-12) + 1e-12) << t0 << " " << t1;
  }
}

TEST(EulerCurves, TheTurnBoundHoldsBetweenAnyTwoTimes) {
  std::mt19937 rng(9);
  EulerCurves e;
  e.euler = {{{1, 2, 1}}, EulerFrame::kIntrinsic};
  for (AnimCurve& a : e.angles) a = mixedCurve(rng, 25);
  e.pre = quatFromAxisAngle(glm::normalize(Vec3(1, -2, 3)), 0.9);
  e.post = quatFromAxisAngle(glm::normalize(Vec3(0, 1, 1)), -0.4);
  std::uniform_real_distribution<double> time(0, 5);
  for (int i = 0; i < 500; ++i) {
    double t0 = time(rng), t1 = time(rng);
    if (t1 < t0) std::swap(t0, t1);
    const Quat q0 = evaluateEulerCurves(e, t0);
    const double bound = eulerCurvesTurnBound(e, t0, t1);
    for (int j = 1; j <= 50; ++j) {
      EXPECT_LE(angularDistance(q0, evaluateEulerCurves(e, t0 + (t1 - t0) * j / 50)), bound + 1e-12) << t0 << " " << t1;
    }
  }
}

}  // namespace
}  // namespace rotkey
