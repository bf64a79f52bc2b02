#include "rotkey/playback.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rotation_matchers.hpp"
#include "rotkey/express.hpp"
#include "rotkey/refine.hpp"

namespace rotkey {
namespace {

using test::aboutAxis;
using test::sameRotation;

constexpr double kDeg = kPi / 180;

Track eulerTrack(const std::vector<double>& times, const std::vector<Vec3>& angles_deg, Interpolation interpolation) {
  Track track;
  track.target = "joint";
  track.times = times;
  track.interpolation = interpolation;
  track.format = {Representation::kEuler, {{{2, 0, 1}}, EulerFrame::kIntrinsic}};
  for (const Vec3& a : angles_deg) {
    const double p[3] = {a.x * kDeg, a.y * kDeg, a.z * kDeg};
    track.parameters.insert(track.parameters.end(), p, p + 3);
    track.rotations.push_back(quatFromParameters(track.format, p));
  }
  return track;
}

TEST(Locate, FindsSegmentsAndClampsOutsideTheKeys) {
  const std::vector<double> times = {1.0, 2.0, 4.0};
  EXPECT_EQ(locate(times, 0.0).segment, 0u);
  EXPECT_EQ(locate(times, 0.0).u, 0.0);
  EXPECT_EQ(locate(times, 1.5).segment, 0u);
  EXPECT_DOUBLE_EQ(locate(times, 1.5).u, 0.5);
  EXPECT_EQ(locate(times, 2.0).segment, 1u);
  EXPECT_EQ(locate(times, 2.0).u, 0.0);
  EXPECT_DOUBLE_EQ(locate(times, 3.0).u, 0.5);
  EXPECT_EQ(locate(times, 9.0).segment, 2u);
}

// The hinted search finds what the binary one finds from any hint: forward and backward steps,
// jumps, times on keys, outside them, and hints past the end.
TEST(Locate, AHintedSearchFindsWhatTheBinaryOneFinds) {
  std::vector<double> times;
  for (int k = 0; k < 200; ++k) times.push_back(0.01 * k + 0.0012 * (k % 7));  // uneven, increasing
  std::mt19937 engine(5);
  std::uniform_real_distribution<double> when(-0.1, 2.2);
  std::uniform_int_distribution<int> step(-6, 6);
  size_t hint = 0;
  double t = 0.5;
  for (int i = 0; i < 20000; ++i) {
    t = i % 50 == 0 ? when(engine) : i % 13 == 0 ? times[static_cast<size_t>(i) % times.size()] : t + 0.004 * step(engine);
    if (i % 997 == 0) hint = 100000;
    const SegmentPosition hinted = locate(times, t, &hint), searched = locate(times, t);
    ASSERT_EQ(hinted.segment, searched.segment) << t;
    ASSERT_EQ(hinted.u, searched.u) << t;
    ASSERT_EQ(hint, searched.segment) << t;
  }
}

TEST(Playback, StepHoldsAndSlerpTakesTheShortPath) {
  Track track;
  track.times = {0, 1};
  track.rotations = {identityQuat(), -aboutAxis(Vec3(0, 0, 1), 1.0)};
  track.interpolation = Interpolation::kStep;
  EXPECT_TRUE(sameRotation(RotationCurve(track).at(0.99), identityQuat(), 0));
  EXPECT_TRUE(sameRotation(RotationCurve(track).at(1.0), track.rotations[1], 0));
  track.interpolation = Interpolation::kSlerp;
  EXPECT_TRUE(sameRotation(RotationCurve(track).at(0.5), aboutAxis(Vec3(0, 0, 1), 0.5), 1e-15));
  EXPECT_EQ(RotationCurve(track).signFlips(), 1);
}

TEST(Playback, CubicSplineIsHermiteOnComponentsWithTangentsScaledByTheInterval) {
  Track track;
  track.times = {0, 2};
  track.interpolation = Interpolation::kCubicSpline;
  track.rotations = {identityQuat(), aboutAxis(Vec3(0, 0, 1), 1.0)};
  track.rotation_in_tangents = {Quat(0, 0, 0, 0), Quat(0, 0, 0, 0.1)};
  track.rotation_out_tangents = {Quat(0, 0, 0, 0.2), Quat(0, 0, 0, 0)};
  const RotationCurve curve(track);
  const double u = 0.25, dt = 2;
  const Quat p0 = track.rotations[0], p1 = track.rotations[1];
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  const Quat expected = quatNormalize(p0 * h00 + Quat(0, 0, 0, 0.2) * (h10 * dt) + p1 * h01 + Quat(0, 0, 0, 0.1) * (h11 * dt));
  EXPECT_TRUE(sameRotation(curve.at(0.5), expected, 1e-15));
  // CUBICSPLINE values are used as stored, not unit: at a key, and beyond the last, the curve
  // is the value normalised.
  Track scaled = track;
  for (Quat& q : scaled.rotations) q = q * 2.0;
  const RotationCurve scaled_curve(scaled);
  for (const double t : {0.0, 2.0, 3.0}) {
    EXPECT_NEAR(quatLength(scaled_curve.at(t)), 1.0, 1e-15) << t;
    EXPECT_TRUE(sameRotation(scaled_curve.at(t), t == 0 ? p0 : p1, 1e-15)) << t;
  }
}

TEST(Playback, VectorTracksInterpolateLinearlyAndClamp) {
  Track track;
  track.path = Path::kTranslation;
  track.width = 3;
  track.interpolation = Interpolation::kLinear;
  track.times = {1, 3};
  track.values = {0, 0, 0, 2, 4, 6};
  double out[3];
  sampleValues(track, 2.0, out);
  EXPECT_DOUBLE_EQ(out[1], 2.0);
  sampleValues(track, 0.0, out);
  EXPECT_DOUBLE_EQ(out[2], 0.0);
  sampleValues(track, 5.0, out);
  EXPECT_DOUBLE_EQ(out[2], 6.0);
}

// derivativesAtKey against one-sided difference quotients of the curve itself (fourth order,
// from points 1e-4 of the interval apart), for slerp and Bézier keys with uneven times and
// sign flips in the input: the key's own sign, zero where the curve holds.
TEST(Playback, KeyDerivativesAreTheCurvesOneSidedDerivatives) {
  const std::vector<double> times = {0.0, 0.1, 0.5, 0.55, 1.3, 1.4, 2.0};
  std::vector<Quat> keys;
  for (size_t k = 0; k < times.size(); ++k) {
    const Quat q = aboutAxis(Vec3(0.3 + 0.1 * k, 1.0, -0.2 * k), 0.3 * k + 0.05 * k * k);
    keys.push_back(k % 3 == 1 ? -q : q);
  }
  for (const Interpolation interpolation : {Interpolation::kSlerp, Interpolation::kBezier}) {
    Track track;
    track.times = times;
    track.rotations = keys;
    track.interpolation = interpolation;
    const RotationCurve curve(track);
    CurveCursor cursor;
    const auto derivative = [&](double t, double delta) {
      // (−25 c(t) + 48 c(t+δ) − 36 c(t+2δ) + 16 c(t+3δ) − 3 c(t+4δ)) / 12δ, on one side of t.
      const Quat c0 = curve.at(t);
      Quat sum = c0 * -25.0;
      const double weights[] = {48, -36, 16, -3};
      for (int j = 1; j <= 4; ++j) sum += matchSign(c0, curve.at(t + j * delta)) * weights[j - 1];
      return sum * (1 / (12 * delta));
    };
    for (size_t k = 0; k < times.size(); ++k) {
      KeyDerivatives d;
      ASSERT_TRUE(curve.derivativesAtKey(k, cursor, &d));
      const Quat& q = curve.keys()[k];
      EXPECT_NEAR(quatDot(q, d.in), 0, 1e-12);
      EXPECT_NEAR(quatDot(q, d.out), 0, 1e-12);
      const double before = k > 0 ? times[k] - times[k - 1] : 1, after = k + 1 < times.size() ? times[k + 1] - times[k] : 1;
      const Quat in = k > 0 ? derivative(times[k], -1e-4 * before) : Quat(0, 0, 0, 0);
      const Quat out = k + 1 < times.size() ? derivative(times[k], 1e-4 * after) : Quat(0, 0, 0, 0);
      EXPECT_LT(quatLength(d.in - in), 1e-6 * (1 + quatLength(in))) << k;
      EXPECT_LT(quatLength(d.out - out), 1e-6 * (1 + quatLength(out))) << k;
    }
  }
  Track squad;
  squad.times = times;
  squad.rotations = keys;
  squad.interpolation = Interpolation::kSquad;
  KeyDerivatives d;
  CurveCursor cursor;
  EXPECT_FALSE(RotationCurve(squad).derivativesAtKey(1, cursor, &d));
}

TEST(Refine, EulerLinearKeysBecomeSlerpKeysWithinTolerance) {
  // 0° -> 270° about X in one segment, per angle: slerp alone would go 90° the other way.
  const Track track = eulerTrack({0, 1, 2}, {{0, 0, 0}, {0, 270, 0}, {40, 300, 10}}, Interpolation::kLinear);
  const RotationCurve curve(track);
  CurveSampler sampler(curve);
  const double tolerance = 0.01 * kDeg;
  const SlerpKeys keys = refineToSlerp(sampler, tolerance);
  EXPECT_GT(keys.keys_inserted, 0);
  Track played;
  played.times = keys.times;
  played.rotations = keys.rotations;
  played.interpolation = Interpolation::kSlerp;
  const RotationCurve replay(played);
  double worst = 0;
  for (double t = 0; t <= 2.0; t += 1.0 / 4096) worst = std::max(worst, angularDistance(replay.at(t), curve.at(t)));
  EXPECT_LE(worst, tolerance * 1.01);
  for (size_t k = 1; k < keys.rotations.size(); ++k) {
    EXPECT_GE(quatDot(keys.rotations[k - 1], keys.rotations[k]), 0.0);
    EXPECT_LT(angularDistance(keys.rotations[k - 1], keys.rotations[k]), kMaxSlerpSegmentRad);
  }
}

TEST(Express, SameEulerRepresentationKeepsKeysAndPerAngleMeaning) {
  const Track track = eulerTrack({0, 1}, {{0, 0, 0}, {0, 270, 0}}, Interpolation::kLinear);
  const ExpressedTrack e = expressTrack(track, track.format, OutputKind::kKeyframes, 0.01 * kDeg);
  EXPECT_FALSE(e.keys_inserted);
  EXPECT_EQ(e.track.parameters, track.parameters);
  EXPECT_EQ(e.track.interpolation, Interpolation::kLinear);
}

TEST(Express, OtherRepresentationsGetContinuousKeys) {
  const Track track = eulerTrack({0, 1, 2, 3}, {{0, 0, 0}, {170, 0, 0}, {190, 0, 0}, {350, 0, 0}}, Interpolation::kSlerp);
  const RotationFormat xyz{Representation::kEuler, {{{0, 1, 2}}, EulerFrame::kIntrinsic}};
  const ExpressedTrack e = expressTrack(track, xyz, OutputKind::kKeyframes, 0.01 * kDeg);
  ASSERT_EQ(e.track.parameters.size(), 12u);
  // Z (the third XYZ angle) keeps growing past 180° instead of jumping to -170°.
  EXPECT_NEAR(e.track.parameters[3 * 2 + 2], 190 * kDeg, 1e-12);
  EXPECT_NEAR(e.track.parameters[3 * 3 + 2], 350 * kDeg, 1e-12);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_TRUE(sameRotation(quatFromParameters(xyz, &e.track.parameters[3 * k]), track.rotations[k], 1e-12));
  }
}

TEST(Express, GltfGetsSignContinuousQuaternions) {
  Track track;
  track.times = {0, 1, 2};
  track.rotations = {identityQuat(), -aboutAxis(Vec3(1, 0, 0), 0.5), aboutAxis(Vec3(1, 0, 0), 1.0)};
  track.interpolation = Interpolation::kSlerp;
  for (const Quat& q : track.rotations) track.parameters.insert(track.parameters.end(), {q.w, q.x, q.y, q.z});
  const ExpressedTrack e = expressTrack(track, track.format, OutputKind::kGltf, 0.01 * kDeg);
  EXPECT_EQ(e.sign_flips_fixed, 1);
  for (size_t k = 1; k < 3; ++k) EXPECT_GE(quatDot(e.track.rotations[k - 1], e.track.rotations[k]), 0.0);
}

}  // namespace
}  // namespace rotkey
