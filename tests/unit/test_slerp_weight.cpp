#include "rotkey/slerp_weight.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rotation_matchers.hpp"
#include "rotkey/interpolate.hpp"

namespace rotkey {
namespace {

using test::aboutAxis;
using test::sameRotation;

TEST(SlerpWeight, IsTheRatioOfSinesOverTheWholeRangeOfTheSeries) {
  // φ from 1e-6 rad to the 60° where slerp stops using the series; u across its whole range.
  for (double phi : {1e-6, 1e-3, 0.01, 0.1, 0.3, 0.6, 0.9, 1.0, std::acos(kSlerpWeightMinCos)}) {
    for (double u = kSlerpWeightMinU; u <= kSlerpWeightMaxU; u += 1.0 / 64) {
      const SlerpWeights w = slerpWeights(std::cos(phi), u);
      EXPECT_NEAR(w.a, std::sin((1 - u) * phi) / std::sin(phi), 2e-15) << "phi " << phi << " u " << u;
      EXPECT_NEAR(w.b, std::sin(u * phi) / std::sin(phi), 2e-15) << "phi " << phi << " u " << u;
    }
  }
}

TEST(SlerpWeight, EndsAndEqualKeysAreExact) {
  for (double c : {1.0, 0.99, 0.7, kSlerpWeightMinCos}) {
    EXPECT_EQ(slerpWeights(c, 0.0).b, 0.0);
    EXPECT_NEAR(slerpWeights(c, 0.0).a, 1.0, 1e-16);
    EXPECT_EQ(slerpWeights(c, 1.0).a, 0.0);
    EXPECT_NEAR(slerpWeights(c, 1.0).b, 1.0, 1e-16);
  }
  // Equal keys: the weights are 1 − u and u, as the limit of sin(uφ)/sin φ says.
  EXPECT_EQ(slerpWeights(1.0, 0.3).b, 0.3);
  EXPECT_EQ(slerpWeights(1.0, 0.3).a, 0.7);
}

TEST(SlerpWeight, SlerpAgreesOnBothSidesOfWhereTheSeriesStops) {
  // Keys just nearer and just farther than 120° apart take the two ways of computing slerp.
  const Quat a = aboutAxis(Vec3(0.3, -0.5, 0.8), 0.4);
  for (double apart : {2.0943951023931953 - 1e-9, 2.0943951023931953 + 1e-9, 0.05, 3.0}) {
    const Quat b = quatMultiply(a, aboutAxis(Vec3(1, 2, -1), apart));
    for (double u : {-1.5, 0.1, 0.5, 0.9, 2.0, 2.7}) {
      const Quat got = slerp(a, b, u);
      EXPECT_NEAR(quatLength(got), 1.0, 1e-15);
      EXPECT_TRUE(sameRotation(got, quatMultiply(a, aboutAxis(Vec3(1, 2, -1), u * apart)), 1e-14)) << apart << " " << u;
    }
  }
}

}  // namespace
}  // namespace rotkey
