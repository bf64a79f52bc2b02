#include "rotkey/interpolate.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rotation_matchers.hpp"
#include "rotkey/bezier_segment.hpp"
#include "rotkey/playback.hpp"
#include "rotkey/refine.hpp"
#include "rotkey/rotation.hpp"

namespace rotkey {
namespace {

using test::aboutAxis;
using test::randomRotations;
using test::sameRotation;

// The lecture's slerp formula, sin((1-u)θ)/sin θ · q1 + sin(uθ)/sin θ · q2, short path.
Quat naiveSlerp(const Quat& a, Quat b, double u) {
  double d = quatDot(a, b);
  if (d < 0) b = -b, d = -d;
  const double theta = std::acos(std::min(1.0, d));
  if (theta < 1e-9) return quatNormalize(a * (1 - u) + b * u);
  return a * (std::sin((1 - u) * theta) / std::sin(theta)) + b * (std::sin(u * theta) / std::sin(theta));
}
// Shoemake's constructions: Double(p, q) = 2(p·q)q - p, Bisect(p, q) = (p + q)/|p + q|.
Quat naiveDouble(const Quat& p, const Quat& q) { return q * (2 * quatDot(p, q)) - p; }
Quat naiveBisect(const Quat& p, const Quat& q) { return quatNormalize(p + q); }

// Smooth random keys: a random walk of rotations up to about 40° apart.
std::vector<Quat> walk(size_t count, unsigned seed, double step = 0.7) {
  std::mt19937 engine(seed);
  std::normal_distribution<double> normal(0.0, step / 2);
  std::vector<Quat> keys = {randomRotations(1, seed)[0]};
  for (size_t k = 1; k < count; ++k) {
    const Vec3 v(normal(engine), normal(engine), normal(engine));
    keys.push_back(quatMultiply(keys.back(), quatFromRotationVector(v)));
  }
  return keys;
}

TEST(Slerp, MatchesTheLectureFormulaAndTakesTheShortPath) {
  const auto a = randomRotations(50, 31), b = randomRotations(50, 32);
  for (size_t n = 0; n < a.size(); ++n) {
    for (double u : {0.0, 0.1, 0.5, 0.77, 1.0}) {
      EXPECT_TRUE(sameRotation(slerp(a[n], b[n], u), naiveSlerp(a[n], b[n], u), 1e-12));
      // Sign of either key does not matter.
      EXPECT_TRUE(sameRotation(slerp(a[n], -b[n], u), slerp(a[n], b[n], u), 1e-14));
    }
    const double total = angularDistance(a[n], b[n]);
    EXPECT_NEAR(angularDistance(a[n], slerp(a[n], b[n], 0.25)), total / 4, 1e-12);
  }
}

TEST(Slerp, IsSafeAtZeroAndNearHalfTurns) {
  const Quat a = aboutAxis(Vec3(0, 1, 0), 0.3);
  const Quat same = slerp(a, a, 0.5);
  EXPECT_TRUE(sameRotation(same, a, 0.0));
  const Quat tiny = quatMultiply(aboutAxis(Vec3(1, 0, 0), 1e-12), a);
  // Measured to what doubles can hold: a 1e-12 rad turn is known to about 1e-16 rad.
  EXPECT_NEAR(angularDistance(a, slerp(a, tiny, 0.5)), 0.5e-12, 1e-16);
  const Quat almost_half = quatMultiply(aboutAxis(Vec3(0, 0, 1), kPi - 1e-7), a);
  EXPECT_NEAR(angularDistance(a, slerp(a, almost_half, 0.5)), (kPi - 1e-7) / 2, 1e-12);
}

TEST(Nlerp, StaysOnTheShortArc) {
  const Quat a = aboutAxis(Vec3(0, 0, 1), 0.0), b = -aboutAxis(Vec3(0, 0, 1), 1.0);
  EXPECT_LT(angularDistance(a, nlerp(a, b, 0.5)), 0.5 + 1e-12);
}

TEST(Signs, MakeContinuousNegatesOnlyWhatIsNeeded) {
  std::vector<Quat> keys = walk(100, 41);
  std::vector<Quat> flipped = keys;
  for (size_t k = 3; k < flipped.size(); k += 7) flipped[k] = -flipped[k];
  EXPECT_EQ(makeSignsContinuous(keys), 0);
  EXPECT_GT(makeSignsContinuous(flipped), 0);
  for (size_t k = 0; k < keys.size(); ++k) {
    EXPECT_EQ(flipped[k], keys[k]);
    if (k > 0) {
      EXPECT_GE(quatDot(flipped[k - 1], flipped[k]), 0.0);
    }
  }
}

// walk(n, seed) with a third of its keys negated at random.
std::vector<Quat> walkWithFlips(size_t n, unsigned seed, unsigned flip_seed) {
  std::vector<Quat> keys = walk(n, seed);
  std::mt19937 engine(flip_seed);
  for (Quat& q : keys) {
    if (engine() % 3 == 0) q = -q;
  }
  return keys;
}

TEST(Signs, FixingReportsTheKeysAsGiven) {
  // Random flips and exact half turns (dot products of +0 and -0): the pass that fixes signs
  // sees what signReport sees of the keys as given.
  std::vector<Quat> keys = walkWithFlips(200, 43, 44);
  // First, where nothing before decides a sign: the identity, its negation (which the fix
  // negates back), then a half turn about x, whose dot product with either is exactly ±0.
  const Quat x_half(0, 1, 0, 0);
  keys.insert(keys.begin(), {identityQuat(), -identityQuat(), x_half, -identityQuat(), -x_half, identityQuat()});
  const SignReport given = signReport(keys);
  std::vector<Quat> fixed = keys;
  const SignReport fixing = makeSignsContinuousReporting(fixed);
  EXPECT_EQ(fixing.flips, given.flips);
  EXPECT_EQ(fixing.first_half_turn, given.first_half_turn);
  EXPECT_EQ(given.first_half_turn, 1u);
  EXPECT_GT(given.flips, 50);
  EXPECT_EQ(fixing.negated, makeSignsContinuous(keys));
  EXPECT_EQ(keys, fixed);
  // The wide pairs, more than 10° apart, in order, from both passes.
  std::vector<size_t> wide;
  for (size_t k = 0; k + 1 < keys.size(); ++k) {
    if (std::fabs(quatDot(keys[k], keys[k + 1])) < std::cos(kPi / 36)) wide.push_back(k);
  }
  EXPECT_GT(wide.size(), 3u);
  EXPECT_LT(wide.size(), keys.size() - 10);
  EXPECT_EQ(given.wide_segments, wide);
  EXPECT_EQ(fixing.wide_segments, wide);
}

TEST(Signs, BlocksGiveTheKeysAndReportOfOnePass) {
  // The keys of FixingReportsTheKeysAsGiven's kind: flips, wide pairs and exact half turns,
  // some of them across the ends of blocks.
  std::vector<Quat> keys = walkWithFlips(300, 45, 46);
  const Quat x_half(0, 1, 0, 0);
  keys.insert(keys.begin() + 40, {x_half, identityQuat(), -x_half, -identityQuat()});
  std::vector<Quat> whole = keys;
  const SignReport once = makeSignsContinuousReporting(whole);
  ASSERT_GT(once.negated, 50);
  ASSERT_GT(once.wide_segments.size(), 3u);
  ASSERT_EQ(once.first_half_turn, 40u);
  for (const std::vector<size_t>& sizes : {std::vector<size_t>{1, 1, 38, 1, 1, 1, 261}, std::vector<size_t>{41, 0, 2, 261},
                                            std::vector<size_t>{304}, std::vector<size_t>{7, 7, 7, 283}}) {
    std::vector<Quat> blocks = keys;
    ContinuousSigns signs(blocks.size());
    size_t begin = 0;
    for (size_t size : sizes) {
      signs.makeContinuous(blocks.data() + begin, size);
      begin += size;
    }
    ASSERT_EQ(begin, blocks.size());
    const SignReport report = std::move(signs).report();
    EXPECT_EQ(blocks, whole);
    EXPECT_EQ(report.flips, once.flips);
    EXPECT_EQ(report.negated, once.negated);
    EXPECT_EQ(report.first_half_turn, once.first_half_turn);
    EXPECT_EQ(report.wide_segments, once.wide_segments);
  }
}

TEST(WideSegmentCursor, FindsWhatASearchFinds) {
  // Ranges mostly moving forward, as walks ask, some back, some starting or ending on a wide
  // segment or right after one, and lists with none, one, and wide segments side by side.
  for (const std::vector<size_t>& wide : {std::vector<size_t>{}, std::vector<size_t>{0}, std::vector<size_t>{5},
                                          std::vector<size_t>{3, 4, 5, 9, 17, 18, 30}}) {
    WideSegmentCursor cursor;
    std::mt19937 engine(47);
    size_t from = 0;
    for (int question = 0; question < 2000; ++question) {
      const unsigned step = engine() % 8;
      from = step == 0 ? from - std::min<size_t>(from, engine() % 6) : std::min<size_t>(from + step / 3, 35);
      const size_t to = from + engine() % 4;
      bool any = false;
      for (size_t w : wide) any = any || (w >= from && w <= to);
      ASSERT_EQ(cursor.anyIn(wide, from, to), any) << "[" << from << ", " << to << "] question " << question;
    }
  }
}

TEST(Bezier, UniformKeysMatchTheLectureConstruction) {
  const std::vector<Quat> keys = walk(12, 51);
  std::vector<double> times;
  for (size_t k = 0; k < keys.size(); ++k) times.push_back(0.5 + k / 30.0);
  const BezierControls c = bezierControls(times, keys);
  for (size_t i = 1; i + 1 < keys.size(); ++i) {
    const Quat big_a = naiveBisect(naiveDouble(keys[i - 1], keys[i]), keys[i + 1]);
    const Quat a = naiveSlerp(keys[i], big_a, 1.0 / 3.0);
    const Quat b = naiveDouble(a, keys[i]);
    EXPECT_TRUE(sameRotation(c.a[i], a, 1e-9)) << i;
    EXPECT_TRUE(sameRotation(c.b[i], b, 1e-9)) << i;
  }
  // The curve itself: naive de Casteljau on the naive controls.
  for (size_t i = 1; i + 2 < keys.size(); ++i) {
    const Quat a = naiveSlerp(keys[i], naiveBisect(naiveDouble(keys[i - 1], keys[i]), keys[i + 1]), 1.0 / 3.0);
    const Quat a1 = naiveSlerp(keys[i + 1], naiveBisect(naiveDouble(keys[i], keys[i + 1]), keys[i + 2]), 1.0 / 3.0);
    const Quat b1 = naiveDouble(a1, keys[i + 1]);
    for (double u : {0.1, 0.5, 0.9}) {
      const Quat p01 = naiveSlerp(keys[i], a, u), p12 = naiveSlerp(a, b1, u), p23 = naiveSlerp(b1, keys[i + 1], u);
      const Quat expected = naiveSlerp(naiveSlerp(p01, p12, u), naiveSlerp(p12, p23, u), u);
      EXPECT_TRUE(sameRotation(bezierPoint(keys[i], c.a[i], c.b[i + 1], keys[i + 1], u), expected, 1e-9));
    }
  }
}

TEST(Bezier, NonUniformControlsMatchTheLectureConstruction) {
  const std::vector<Quat> keys = walk(30, 53);
  const std::vector<double> times = test::unevenTimes(keys.size(), 0.0, 0.01, 0.1, 54);
  const BezierControls c = bezierControls(times, keys);
  for (size_t i = 1; i + 1 < keys.size(); ++i) {
    const double h_before = times[i] - times[i - 1], h_after = times[i + 1] - times[i];
    const Quat doubled = naiveSlerp(keys[i - 1], keys[i], 1 + h_after / h_before);
    const Quat a = naiveSlerp(keys[i], naiveSlerp(doubled, keys[i + 1], 0.5), 1.0 / 3.0);
    const Quat b = naiveSlerp(keys[i], a, -h_before / h_after);
    EXPECT_TRUE(sameRotation(c.a[i], a, 1e-12)) << i;
    EXPECT_TRUE(sameRotation(c.b[i], b, 1e-12)) << i;
  }
}

// The segment's shared series against de Casteljau with the lecture's slerp, on control legs
// from a hundredth of a degree to past the 120° where it hands over to bezierPoint.
TEST(Bezier, ASegmentPlaysNaiveDeCasteljau) {
  std::mt19937 engine(55);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double step : {2e-4, 0.01, 0.1, 0.5, 1.2, 2.5}) {
    for (int trial = 0; trial < 40; ++trial) {
      const std::vector<Quat> p = walk(4, 100 + trial, step);
      std::vector<Quat> controls = p;
      makeSignsContinuous(controls);
      const BezierSegment segment(controls[0], controls[1], controls[2], controls[3]);
      for (int j = 0; j < 20; ++j) {
        const double u = j == 0 ? 0.0 : j == 1 ? 1.0 : unit(engine);
        const Quat p01 = naiveSlerp(controls[0], controls[1], u), p12 = naiveSlerp(controls[1], controls[2], u);
        const Quat p23 = naiveSlerp(controls[2], controls[3], u);
        const Quat expected = quatNormalize(naiveSlerp(naiveSlerp(p01, p12, u), naiveSlerp(p12, p23, u), u));
        const Quat got = segment.at(u);
        EXPECT_NEAR(quatLength(got), 1.0, 1e-15);
        EXPECT_LT(quatLength(got - matchSign(got, expected)), 2e-15) << "step " << step << " u " << u;
        EXPECT_LT(quatLength(got - bezierPoint(controls[0], controls[1], controls[2], controls[3], u)), 1e-15);
      }
    }
  }
}

// Body-frame angular velocity of a curve at t, from one side (h > 0 right, h < 0 left).
Vec3 angularVelocity(const RotationCurve& curve, double t, double h) {
  const Quat a = curve.at(t), b = curve.at(t + h);
  Quat relative = quatMultiply(quatConjugate(a), b);
  relative = quatCanonical(relative);
  return 2.0 * quatLog(relative) / h;
}

Track rotationTrack(const std::vector<double>& times, const std::vector<Quat>& keys, Interpolation interpolation) {
  Track track;
  track.times = times;
  track.rotations = keys;
  track.interpolation = interpolation;
  for (const Quat& q : keys) track.parameters.insert(track.parameters.end(), {q.w, q.x, q.y, q.z});
  return track;
}

TEST(Bezier, InterpolatesKeysAndIsC1InTimeOnNonUniformKeys) {
  std::vector<Quat> keys = walk(10, 61);
  for (size_t k = 1; k < keys.size(); k += 3) keys[k] = -keys[k];  // sign flips in the input
  const std::vector<double> times = {0, 0.1, 0.5, 0.55, 1.3, 1.4, 2.0, 2.9, 3.0, 4.5};
  const Track track = rotationTrack(times, keys, Interpolation::kBezier);
  const RotationCurve curve(track);
  for (size_t k = 0; k < keys.size(); ++k) EXPECT_TRUE(sameRotation(curve.at(times[k]), keys[k], 1e-14));
  const double h = 1e-6;
  for (size_t k = 1; k + 1 < keys.size(); ++k) {
    const Vec3 left = angularVelocity(curve, times[k], -h);
    const Vec3 right = angularVelocity(curve, times[k], h);
    // One-sided differences carry an O(h·acceleration) error.
    EXPECT_LT(glm::length(left - right), 1e-3 * (1 + glm::length(left))) << "key " << k;
  }
  // Slerp through the same keys has velocity jumps at the keys.
  const Track linear_track = rotationTrack(times, keys, Interpolation::kSlerp);
  const RotationCurve linear(linear_track);
  double jumps = 0;
  for (size_t k = 1; k + 1 < keys.size(); ++k) {
    jumps += glm::length(angularVelocity(linear, times[k], -h) - angularVelocity(linear, times[k], h));
  }
  EXPECT_GT(jumps, 1.0);
}

TEST(Bezier, HasLessAngularAccelerationThanSlerp) {
  const std::vector<Quat> keys = walk(20, 71);
  std::vector<double> times;
  for (size_t k = 0; k < keys.size(); ++k) times.push_back(k * 0.2);
  const Track bezier_track = rotationTrack(times, keys, Interpolation::kBezier);
  const Track slerp_track = rotationTrack(times, keys, Interpolation::kSlerp);
  const RotationCurve bezier(bezier_track), slerp_curve(slerp_track);
  // ∫|dω/dt|² dt by central differences: finite for a C1 spline, and for slerp dominated by
  // the velocity jumps at the keys (each contributes jump²/dt).
  auto totalAcceleration = [&](const RotationCurve& curve) {
    double sum = 0;
    const double dt = 0.01;
    for (double t = dt; t + dt < times.back(); t += dt) {
      const Vec3 change = angularVelocity(curve, t, dt) - angularVelocity(curve, t, -dt);
      sum += glm::dot(change, change) / dt;
    }
    return sum;
  };
  EXPECT_LT(totalAcceleration(bezier), 0.5 * totalAcceleration(slerp_curve));
}

TEST(Bezier, TwoKeysAreSlerp) {
  const std::vector<Quat> keys = {aboutAxis(Vec3(1, 0, 0), 0.2), aboutAxis(Vec3(0, 1, 0), 1.0)};
  const Track track = rotationTrack({0.0, 1.0}, keys, Interpolation::kBezier);
  const RotationCurve curve(track);
  for (double t : {0.25, 0.5, 0.75}) EXPECT_TRUE(sameRotation(curve.at(t), slerp(keys[0], keys[1], t), 1e-12));
}

// The angle a Bézier segment turns, measured: the sum of the angles between 2000 points on it.
double measuredTurn(const std::vector<Quat>& keys, const BezierControls& c, size_t k) {
  double turn = 0;
  Quat previous = keys[k];
  for (int j = 1; j <= 2000; ++j) {
    const Quat q = bezierPoint(keys[k], c.a[k], c.b[k + 1], keys[k + 1], j / 2000.0);
    turn += angularDistance(previous, q);
    previous = q;
  }
  return turn;
}

TEST(Bezier, TheKeysBoundTheTurnOfEverySegmentOrSayTheyCannot) {
  size_t bounded = 0, unbounded = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    // Steps from small to about 80°, on times whose intervals differ up to 8-fold.
    std::vector<Quat> keys = walk(12, seed, 0.05 * seed);
    makeSignsContinuous(keys);
    std::mt19937 engine(seed);
    std::uniform_real_distribution<double> interval(0.05, 0.4);
    std::vector<double> times = {0};
    for (size_t k = 1; k < keys.size(); ++k) times.push_back(times.back() + interval(engine));
    const std::vector<double> bounds = bezierTurnBoundsFromKeys(times, keys);
    const BezierControls c = bezierControls(times, keys);
    ASSERT_EQ(bounds.size(), keys.size() - 1);
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
      if (std::isinf(bounds[k])) {
        ++unbounded;
        continue;
      }
      ++bounded;
      // Above the control polygon, which is above the curve.
      const double polygon = angularDistance(keys[k], c.a[k]) + angularDistance(c.a[k], c.b[k + 1]) + angularDistance(c.b[k + 1], keys[k + 1]);
      EXPECT_GE(bounds[k], polygon) << "seed " << seed << " segment " << k;
      EXPECT_GE(bounds[k], measuredTurn(keys, c, k)) << "seed " << seed << " segment " << k;
      // And not so loose as to be useless: a few times the chord.
      EXPECT_LE(bounds[k], kPi / 2 * 5) << "seed " << seed << " segment " << k;
    }
  }
  // Both cases were met.
  EXPECT_GT(bounded, 150u);
  EXPECT_GT(unbounded, 150u);
}

// Keys mostly just under 10° apart (narrow), with jumps (wide), on times mostly 0.1 apart but
// some 1.9, 3 and 8 times longer: the cases the width test tells apart.
struct NarrowAndWide {
  std::vector<double> times;
  std::vector<Quat> keys;
};
NarrowAndWide narrowAndWideKeys() {
  NarrowAndWide c{{0}, {identityQuat()}};
  for (size_t k = 1; k < 200; ++k) {
    const double step = k % 17 == 3 ? 1.5 : k % 5 == 0 ? 0.02 * (k % 7) : 0.174;
    c.keys.push_back(quatMultiply(aboutAxis(Vec3(std::sin(0.3 * k), std::cos(0.7 * k), 0.5), step), c.keys.back()));
    c.times.push_back(c.times.back() + (k % 23 == 11 ? 0.8 : k % 19 == 5 ? 0.3 : k % 13 == 7 ? 0.19 : 0.1));
  }
  makeSignsContinuous(c.keys);
  return c;
}

TEST(Bezier, ACurveBoundsItsSegmentsAsTheKeysDoAllAtOnce) {
  const NarrowAndWide c = narrowAndWideKeys();
  const std::vector<double> all = bezierTurnBoundsFromKeys(c.times, c.keys);
  ASSERT_EQ(all.size(), c.keys.size() - 1);
  for (const auto& [begin, end] : std::vector<std::pair<size_t, size_t>>{{0, 1}, {0, 199}, {1, 2}, {5, 70}, {198, 199}, {150, 199}}) {
    std::vector<double> some = {7.0};
    bezierTurnBoundsOf(c.times, c.keys, begin, end, some);
    EXPECT_EQ(some, std::vector<double>(all.begin() + static_cast<std::ptrdiff_t>(begin), all.begin() + static_cast<std::ptrdiff_t>(end))) << begin;
  }
  // Asked forward, backward and at random, the curve's bound is the keys' (where it is finite).
  const Track track = rotationTrack(c.times, c.keys, Interpolation::kBezier);
  const RotationCurve played(track);
  CurveSampler curve(played);
  std::vector<size_t> order;
  for (size_t k = 0; k < all.size(); ++k) order.push_back(k);
  for (size_t k = all.size(); k-- > 0;) order.push_back(k);
  std::mt19937 engine(7);
  for (int j = 0; j < 300; ++j) order.push_back(engine() % all.size());
  size_t finite = 0;
  for (size_t k : order) {
    if (std::isinf(all[k])) continue;
    ++finite;
    EXPECT_EQ(curve.segmentTurnBound(k), all[k]) << k;
  }
  EXPECT_GT(finite, order.size() / 2);
}

TEST(Bezier, NarrowSegmentsTurnLessOnlyWhereTheirBoundsDo) {
  const NarrowAndWide c = narrowAndWideKeys();
  const std::vector<double> bounds = bezierTurnBoundsFromKeys(c.times, c.keys);
  for (Interpolation interpolation : {Interpolation::kBezier, Interpolation::kNlerp}) {
    const Track track = rotationTrack(c.times, c.keys, interpolation);
    const RotationCurve played(track);
    CurveSampler curve(played);
    size_t shown = 0, not_shown = 0;
    for (double angle : {kMaxSlerpSegmentRad, 2.0, 1.1, 0.7}) {
      for (size_t length = 1; length <= 5; ++length) {
        for (size_t first = 0; first + length < c.keys.size(); ++first) {
          double sum = 0;
          for (size_t k = first; k < first + length; ++k) {
            sum += interpolation == Interpolation::kBezier ? bounds[k] : angularDistanceUpperBound(c.keys[k], c.keys[k + 1]);
          }
          if (curve.narrowSegmentsTurnLess(first, first + length, angle)) {
            ++shown;
            EXPECT_LT(sum, angle) << "segments " << first << " + " << length;
          } else {
            ++not_shown;
          }
        }
      }
    }
    EXPECT_GT(shown, 500u);
    EXPECT_GT(not_shown, 500u);
  }
  // Other curves: not known.
  const Track track = rotationTrack(c.times, c.keys, Interpolation::kSquad);
  const RotationCurve curve(track);
  EXPECT_FALSE(CurveSampler(curve).narrowSegmentsTurnLess(20, 21, kMaxSlerpSegmentRad));
}

TEST(Bezier, ACurveComputesControlsAsItNeedsThemInAnyOrder) {
  std::vector<Quat> keys = walk(40, 91);
  std::vector<double> times;
  for (size_t k = 0; k < keys.size(); ++k) times.push_back(k * 0.1 + (k % 3) * 0.03);
  const Track track = rotationTrack(times, keys, Interpolation::kBezier);
  const RotationCurve curve(track);
  makeSignsContinuous(keys);
  const BezierControls c = bezierControls(times, keys);
  // Forward, backward and jumping across the keys, so that remembered controls are reused and
  // replaced: every value is the one of the controls computed all at once.
  std::mt19937 engine(92);
  std::uniform_real_distribution<double> when(times.front(), times.back());
  std::vector<double> order;
  for (double t = times.front(); t < times.back(); t += 0.013) order.push_back(t);
  for (double t = times.back(); t > times.front(); t -= 0.029) order.push_back(t);
  for (int j = 0; j < 500; ++j) order.push_back(when(engine));
  for (double t : order) {
    const SegmentPosition p = locate(times, t);
    const Quat expected = p.u == 0 ? keys[p.segment] : BezierSegment(keys[p.segment], c.a[p.segment], c.b[p.segment + 1], keys[p.segment + 1]).at(p.u);
    const Quat q = curve.at(t);
    EXPECT_EQ(q.w, expected.w) << t;
    EXPECT_EQ(q.x, expected.x) << t;
    EXPECT_EQ(q.y, expected.y) << t;
    EXPECT_EQ(q.z, expected.z) << t;
  }
}

TEST(Squad, RepeatedKeysNeverGiveAZeroQuaternion) {
  const Quat q = aboutAxis(Vec3(0, 0, 1), 0.4);
  const std::vector<Quat> keys = {q, q, -q, q};  // repeated and sign-flipped, as GLM chokes on
  const Track track = rotationTrack({0, 1, 2, 3}, keys, Interpolation::kSquad);
  const RotationCurve curve(track);
  for (double t = 0; t <= 3; t += 0.125) {
    const Quat p = curve.at(t);
    EXPECT_NEAR(quatLength(p), 1.0, 1e-14);
    EXPECT_TRUE(sameRotation(p, q, 1e-14));
  }
}

TEST(Squad, InterpolatesKeys) {
  const std::vector<Quat> keys = walk(8, 81);
  const Track track = rotationTrack({0, 1, 2, 3, 4, 5, 6, 7}, keys, Interpolation::kSquad);
  const RotationCurve curve(track);
  for (size_t k = 0; k < keys.size(); ++k) EXPECT_TRUE(sameRotation(curve.at(static_cast<double>(k)), keys[k], 1e-14));
}

TEST(Lecture, EntryWiseLerpOfRotationMatricesIsNotARotation) {
  const Mat3 plus = matrixFromQuat(aboutAxis(Vec3(0, 0, 1), kPi / 2));
  const Mat3 minus = matrixFromQuat(aboutAxis(Vec3(0, 0, 1), -kPi / 2));
  Mat3 half{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) half[r][c] = (plus[r][c] + minus[r][c]) / 2;
  EXPECT_NEAR(determinant(half), 0.0, 1e-15);  // [[0,0,0],[0,0,0],[0,0,1]]
  EXPECT_FALSE(quatFromMatrix(half).ok());
  // Slerp of the same pair is a rotation: the identity, halfway between ±90° about z.
  EXPECT_TRUE(sameRotation(slerp(aboutAxis(Vec3(0, 0, 1), kPi / 2), aboutAxis(Vec3(0, 0, 1), -kPi / 2), 0.5),
                           identityQuat(), 1e-15));
}

}  // namespace
}  // namespace rotkey
