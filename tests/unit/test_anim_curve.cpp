#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace rotkey
