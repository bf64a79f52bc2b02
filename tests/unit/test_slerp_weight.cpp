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

// SlerpWeightsAt's fixed number of terms leaves out less than 1e-17 of each weight: the
// series' tail past termsFor, summed in long double from its own recurrence, and the weights
// themselves against the ratio of sines.
TEST(SlerpWeightsAt, ItsTermsLeaveOutLessThanTheLastPlace) {
  for (double phi : {0.0, 1e-6, 1e-3, 0.01, 0.05, 0.2, 0.5, 1.0, std::acos(kSlerpWeightMinCos)}) {
    const double d = std::cos(phi) - 1;
    const int terms = SlerpWeightsAt::termsFor(-d);
    ASSERT_LE(terms, SlerpWeightsAt::kMaxTerms) << phi;
    for (double u = 0; u <= 1; u += 1.0 / 32) {
      for (const double x : {u, 1 - u}) {
        long double term = 1, tail = 0;
        for (int i = 1; i <= 80; ++i) {
          term *= (static_cast<long double>(x) * x - static_cast<long double>(i) * i) / (static_cast<long double>(i) * (2 * i + 1)) * d;
          if (i > terms) tail += std::fabs(term);
        }
        EXPECT_LE(static_cast<double>(x * tail), 1e-17) << "phi " << phi << " u " << u;
      }
      const SlerpWeights w = SlerpWeightsAt(u, terms)(d);
      const double expected_a = phi == 0 ? 1 - u : std::sin((1 - u) * phi) / std::sin(phi);
      const double expected_b = phi == 0 ? u : std::sin(u * phi) / std::sin(phi);
      EXPECT_NEAR(w.a, expected_a, 2e-15) << "phi " << phi << " u " << u;
      EXPECT_NEAR(w.b, expected_b, 2e-15) << "phi " << phi << " u " << u;
      // A table with more terms gives the same weights from its first ones.
      const SlerpWeights shared = SlerpWeightsAt(u, SlerpWeightsAt::kMaxTerms)(d, terms);
      EXPECT_EQ(shared.a, w.a);
      EXPECT_EQ(shared.b, w.b);
    }
  }
  EXPECT_GT(SlerpWeightsAt::termsFor(0.6), SlerpWeightsAt::kMaxTerms);
}

}  // namespace
}  // namespace rotkey
