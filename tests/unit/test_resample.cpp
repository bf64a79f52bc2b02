#include "rotkey/resample.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <initializer_list>
#include <random>

#include "rotation_matchers.hpp"
#include "rotkey/key_snap.hpp"
#include "rotkey/reduce.hpp"
#include "rotkey/refine.hpp"

namespace rotkey {
namespace {

using test::aboutAxis;
using test::sameRotation;

TEST(UniformGrid, TimesComeFromTheIntegerIndexAndEndAtTheLastKey) {
  const std::vector<double> grid = uniformGrid(1666.0, 1667.0, 60.0);
  ASSERT_EQ(grid.size(), 61u);
  for (size_t k = 0; k < grid.size(); ++k) EXPECT_EQ(grid[k], 1666.0 + static_cast<double>(k) / 60.0);
  const std::vector<double> uneven = uniformGrid(0.0, 1.05, 10.0);
  ASSERT_EQ(uneven.size(), 12u);
  EXPECT_EQ(uneven.back(), 1.05);
  // A grid point a rounding step before the last key becomes the last key.
  const std::vector<double> close = uniformGrid(0.0, 0.3 + 1e-9, 10.0);
  EXPECT_EQ(close.size(), 4u);
  EXPECT_EQ(close.back(), 0.3 + 1e-9);
  EXPECT_EQ(uniformGrid(2.0, 2.0, 30.0), std::vector<double>{2.0});
}

Track slerpTrack(const std::vector<double>& times, const std::vector<Quat>& keys) {
  Track t;
  t.times = times;
  t.rotations = keys;
  t.interpolation = Interpolation::kSlerp;
  for (const Quat& q : keys) t.parameters.insert(t.parameters.end(), {q.w, q.x, q.y, q.z});
  return t;
}

// Five slerp keys 0.1 s and 70° apart about Z from time 0: 280° between 0 and 0.4 s.
void appendFastTurnAboutZ(std::vector<double>& times, std::vector<Quat>& keys) {
  for (int k = 0; k <= 4; ++k) {
    times.push_back(k * 0.1);
    keys.push_back(aboutAxis(Vec3(0, 0, 1), k * 70 * kPi / 180));
  }
}

TEST(Resample, OutputIsSignContinuousAndSplitsHalfTurns) {
  // Per-angle Euler from 0° to 270° about Z in one interval: the curve turns 270° between the
  // two grid times, so the interval is split until no segment is 179° or more.
  Track euler;
  euler.format = {Representation::kEuler, {{{0, 1, 2}}, EulerFrame::kIntrinsic}};
  euler.interpolation = Interpolation::kLinear;
  euler.times = {0.0, 1.0};
  euler.parameters = {0, 0, 0, 0, 0, 1.5 * kPi};
  euler.rotations = {identityQuat(), aboutAxis(Vec3(0, 0, 1), 1.5 * kPi)};
  const ResampledTrack r = resampleTrack(euler, {0.0, 1.0}, {});
  EXPECT_EQ(r.report.segments_split, 1);
  for (size_t k = 1; k < r.track.keyCount(); ++k) {
    EXPECT_GE(quatDot(r.track.rotations[k - 1], r.track.rotations[k]), 0.0);
    EXPECT_LT(angularDistance(r.track.rotations[k - 1], r.track.rotations[k]), kMaxSlerpSegmentRad);
  }
  EXPECT_TRUE(sameRotation(RotationCurve(r.track).at(0.5), aboutAxis(Vec3(0, 0, 1), 0.75 * kPi), 1e-12));
}

TEST(Resample, ASlerpChainStaysSignContinuousPastASplit) {
  // Keys 70° apart about Z inside one grid interval (280°: split), then a slow turn about X
  // sampled at keys and between them, its keys given with random signs: every output key is
  // on the previous one's side and is the curve's rotation.
  std::vector<double> times;
  std::vector<Quat> keys;
  appendFastTurnAboutZ(times, keys);
  std::mt19937 engine(5);
  for (int k = 1; k <= 40; ++k) {
    times.push_back(0.4 + k * 0.05);
    const Quat q = aboutAxis(Vec3(1, 0, 0), k * 3 * kPi / 180) * keys[4];
    keys.push_back(engine() % 2 ? -q : q);
  }
  const Track track = slerpTrack(times, keys);
  std::vector<double> grid = {0.0, 0.4};
  for (int k = 1; k <= 50; ++k) grid.push_back(0.4 + k * 0.04);
  const ResampledTrack r = resampleTrack(track, grid, {});
  EXPECT_EQ(r.report.segments_split, 1);
  ASSERT_GT(r.track.keyCount(), grid.size());
  const RotationCurve curve(track);
  for (size_t k = 1; k < r.track.keyCount(); ++k) {
    EXPECT_GT(quatDot(r.track.rotations[k - 1], r.track.rotations[k]), 0.0) << k;
    EXPECT_TRUE(sameRotation(r.track.rotations[k], curve.at(r.track.times[k]), 1e-12)) << k;
  }
}

TEST(Reduce, KeepsEndsAndStaysWithinToleranceAtEveryCheckPoint) {
  std::vector<double> times;
  std::vector<Quat> keys;
  for (int k = 0; k <= 300; ++k) {
    const double t = k / 30.0;
    times.push_back(t);
    keys.push_back(quatMultiply(aboutAxis(Vec3(0, 1, 0), 0.8 * std::sin(t)), aboutAxis(Vec3(1, 0, 0), 0.3 * t)));
  }
  const Track track = slerpTrack(times, keys);
  ResampleOptions options;
  options.tolerance_rad = 0.1 * kPi / 180;
  const ResampledTrack r = resampleTrack(track, times, options);
  EXPECT_LT(r.track.keyCount(), keys.size() / 3);
  EXPECT_EQ(r.track.times.front(), times.front());
  EXPECT_EQ(r.track.times.back(), times.back());
  EXPECT_LE(r.report.max_error_rad, *options.tolerance_rad);
  const RotationCurve reduced(r.track), original(track);
  for (double t = 0; t <= 10; t += 1.0 / 997) EXPECT_LE(angularDistance(reduced.at(t), original.at(t)), *options.tolerance_rad * 1.001);
}

TEST(Reduce, SlerpKeysStayWithinToleranceBetweenCheckPointsToo) {
  // Slerp keys 3° to 40° apart, on grids that fall on them and between them, with tolerances
  // from 0.05° to 8°: where a piece between keys has no middle check point, its ends bound
  // it. Played densely (50 times an input interval), the output is within the tolerance.
  for (const double step : {0.05, 0.3, 0.7, 1.0}) {
    std::vector<double> times;
    std::vector<Quat> keys;
    for (int k = 0; k <= 120; ++k) {
      times.push_back(k / 30.0);
      keys.push_back(quatMultiply(aboutAxis(Vec3(0, 1, 0), step * 3 * std::sin(k * 0.21)), aboutAxis(Vec3(1, 0, 0), step * k)));
    }
    const Track track = slerpTrack(times, keys);
    const RotationCurve original(track);
    for (const double fps : {30.0, 24.0}) {
      for (const double degrees : {0.05, 0.5, 8.0}) {
        ResampleOptions options;
        options.tolerance_rad = degrees * kPi / 180;
        const ResampledTrack r = resampleTrack(track, uniformGrid(0, 4, fps), options);
        const RotationCurve reduced(r.track);
        double worst = 0;
        for (int j = 0; j <= 120 * 50; ++j) worst = std::max(worst, angularDistance(reduced.at(j / 1500.0), original.at(j / 1500.0)));
        EXPECT_LE(worst, *options.tolerance_rad) << step << " " << fps << " " << degrees;
        EXPECT_LE(r.report.max_error_rad, worst * (1 + 1e-9) + 1e-12) << step << " " << fps << " " << degrees;
      }
    }
  }
}

// `count` keys of `motion` (a function of the key's index) at 60 Hz, with check points at the
// given fractions of every interval, on the same motion.
void sampleMotion(const std::function<Quat(double)>& motion, int count, std::initializer_list<double> fractions, KeySequence& keys,
                  CheckPoints& checks) {
  for (int k = 0; k < count; ++k) {
    keys.times.push_back(k / 60.0);
    keys.values.push_back(motion(k));
    checks.begin.push_back(checks.times.size());
    if (k + 1 == count) break;
    for (const double f : fractions) {
      checks.times.push_back((k + f) / 60.0);
      checks.values.push_back(motion(k + f));
    }
  }
}

TEST(Reduce, EveryKeptChordIsWithinToleranceThroughLongHoldsAndSlowDrifts) {
  // A hold of 1500 keys, drifts slow enough that long chords stay within tolerance (where the
  // reduction accepts a chord from the length of the path alone), a slow turn back, and
  // fast motion, all continuous: every kept chord, checked point by point, is within the
  // tolerance.
  KeySequence keys;
  CheckPoints checks;
  const auto rotation = [](double k) {
    const int phase = static_cast<int>(k) / 1500;
    const double z = phase == 0 ? 0 : phase == 1 ? 2e-5 * (k - 1500) : phase == 2 ? 0.03 - 1e-2 * std::sin((k - 3000) * 1e-3) : 0.03 - 1e-2 * std::sin(1.5) + 0.4 * std::sin((k - 4500) * 0.01);
    const double x = phase == 0 ? 0 : 0.01 * std::sin(k * 2e-3);
    return quatMultiply(aboutAxis(Vec3(0, 0, 1), z), aboutAxis(Vec3(1, 0, 0), x));
  };
  sampleMotion(rotation, 6000, {0.5}, keys, checks);
  const double tolerance = 0.1 * kPi / 180;
  const std::vector<size_t> kept = reduceKeys(keys, checks, tolerance).kept;
  EXPECT_LT(kept.size(), 400u);  // the hold and the drifts take few keys
  for (size_t s = 0; s + 1 < kept.size(); ++s) {
    EXPECT_LE(chordError(keys, checks, kept[s], kept[s + 1], tolerance), tolerance) << kept[s] << " " << kept[s + 1];
  }
}

// What slerp through the kept keys shows at every key and check point: the largest angle and
// the sum of the angles squared, measured point by point.
std::pair<double, double> playedError(const KeySequence& keys, const CheckPoints& checks, const std::vector<size_t>& kept) {
  std::vector<double> kept_times;
  std::vector<Quat> kept_values;
  for (size_t k : kept) {
    kept_times.push_back(keys.times[k]);
    kept_values.push_back(keys.values[k]);
  }
  const Track played = slerpTrack(kept_times, kept_values);
  const RotationCurve curve(played);
  double worst = 0, sum = 0;
  const auto measure = [&](double t, const Quat& q) {
    const double e = angularDistance(curve.at(t), q);
    worst = std::max(worst, e);
    sum += e * e;
  };
  for (size_t k = 0; k < keys.times.size(); ++k) measure(keys.times[k], keys.values[k]);
  for (size_t c = 0; c < checks.times.size(); ++c) measure(checks.times[c], checks.values[c]);
  return {worst, sum};
}

TEST(Reduce, ReportsTheErrorOfSlerpThroughTheKeptKeysAtEveryPoint) {
  // A slow curving drift (chords the quick bound passes, each with an error of its own), a
  // zigzag with a corner at every key (single intervals, which the search takes without a
  // look), and ordinary motion, each on its own so that none hides another.
  const std::vector<std::function<Quat(double)>> motions = {
      [](double k) { return quatMultiply(aboutAxis(Vec3(0, 0, 1), 2e-4 * std::sin(k * 0.01)), aboutAxis(Vec3(1, 0, 0), 2e-4 * std::cos(k * 0.01))); },
      [](double k) { return quatMultiply(aboutAxis(Vec3(0, 0, 1), 0.3 * (1 - std::fabs(1 - std::fmod(k, 2.0)))), aboutAxis(Vec3(1, 0, 0), 0.001 * k)); },
      [](double k) { return quatMultiply(aboutAxis(Vec3(0, 0, 1), 0.3 * std::sin(k * 0.05)), aboutAxis(Vec3(1, 0, 0), 0.2 * std::sin(k * 0.01))); },
  };
  for (size_t m = 0; m < motions.size(); ++m) {
    KeySequence keys;
    CheckPoints checks;
    sampleMotion(motions[m], 1000, {0.25, 0.5}, keys, checks);
    const Reduction reduction = reduceKeys(keys, checks, 0.1 * kPi / 180);
    const auto [worst, sum] = playedError(keys, checks, reduction.kept);
    EXPECT_GT(sum, 0.0) << m;
    EXPECT_NEAR(reduction.max_error_rad, worst, 1e-12) << m;
    EXPECT_NEAR(reduction.sum_squared_error, sum, 1e-12 * sum) << m;
  }
}

TEST(Reduce, KeysThatSnapToGridTimesBoundThePiecesNextToThem) {
  // Keys at 120 Hz with times rounded to float32, as glTF stores them, on a 60 fps grid: every
  // other key snaps to a grid time, a rounding step before or after it, and the pieces next to
  // a grid time start or end at that key. Played densely, the output is within the tolerance.
  std::vector<double> times;
  std::vector<Quat> keys;
  for (int k = 0; k <= 600; ++k) {
    const double t = static_cast<float>(k / 120.0);
    times.push_back(t);
    keys.push_back(quatMultiply(aboutAxis(Vec3(0, 1, 0), 2 * std::sin(3 * t)), aboutAxis(Vec3(1, 0, 0), 1.5 * t)));
  }
  const Track track = slerpTrack(times, keys);
  const RotationCurve original(track);
  int snapped_after = 0;
  const std::vector<double> grid = uniformGrid(0, times.back(), 60);
  for (size_t k = 0; k < grid.size(); ++k) snapped_after += times[2 * k] > grid[k];
  ASSERT_GT(snapped_after, 20);
  for (const double degrees : {0.02, 0.1, 1.0}) {
    ResampleOptions options;
    options.tolerance_rad = degrees * kPi / 180;
    const ResampledTrack r = resampleTrack(track, grid, options);
    const RotationCurve reduced(r.track);
    double worst = 0;
    for (int j = 0; j <= 600 * 40; ++j) worst = std::max(worst, angularDistance(reduced.at(times.back() * j / 24000), original.at(times.back() * j / 24000)));
    EXPECT_LE(worst, *options.tolerance_rad) << degrees;
    // The report's, at the corners, is the largest; played at 4800 Hz the corners are missed.
    EXPECT_NEAR(r.report.max_error_rad, worst, 1e-3 * worst) << degrees;
  }
}

TEST(Resample, WithAToleranceSlerpIntervalsThatTurnTooFarAreSplitToo) {
  // Five slerp keys 70° apart about Z inside one grid interval: the curve turns 280° there.
  std::vector<double> times;
  std::vector<Quat> keys;
  appendFastTurnAboutZ(times, keys);
  const Track track = slerpTrack(times, keys);
  ResampleOptions options;
  options.tolerance_rad = 1.0 * kPi / 180;
  const ResampledTrack r = resampleTrack(track, {0.0, 0.4}, options);
  EXPECT_EQ(r.report.segments_split, 1);
  for (size_t k = 1; k < r.track.keyCount(); ++k) EXPECT_LT(angularDistance(r.track.rotations[k - 1], r.track.rotations[k]), kMaxSlerpSegmentRad);
  const RotationCurve reduced(r.track), original(track);
  for (int j = 0; j <= 400; ++j) EXPECT_LE(angularDistance(reduced.at(j / 1000.0), original.at(j / 1000.0)), *options.tolerance_rad) << j;
}

TEST(Resample, TheMeasuredErrorOfASmoothCurveIsItsLargestBetweenGridKeys) {
  // Bézier through slerp keys at 30 Hz, sampled at 24 fps (between keys): slow motion, whose
  // grid intervals turn under 2° and get seven evenly spaced check points (the arc length's own
  // samples), and fast motion, which gets more. The report's largest error, at the check
  // points plus what can lie between them, bounds the largest error of slerp between the grid
  // keys played at 1000x the grid rate, and is at most kMeasureSlackRad above it.
  for (const double speed : {0.05, 0.2, 3.0}) {
    std::vector<double> times;
    std::vector<Quat> keys;
    for (int k = 0; k <= 60; ++k) {
      times.push_back(k / 30.0);
      keys.push_back(quatMultiply(aboutAxis(Vec3(0, 1, 0), speed * std::sin(k * 0.3)), aboutAxis(Vec3(1, 0, 0), speed * 0.5 * k / 30.0)));
    }
    const Track track = slerpTrack(times, keys);
    ResampleOptions options;
    options.method = Interpolation::kBezier;
    const ResampledTrack r = resampleTrack(track, uniformGrid(0, 2, 24), options);
    Track intended = track;
    intended.interpolation = Interpolation::kBezier;
    const RotationCurve played(r.track), original(intended);
    double worst = 0;
    for (int j = 0; j <= 48 * 1000; ++j) worst = std::max(worst, angularDistance(played.at(j / 24000.0), original.at(j / 24000.0)));
    ASSERT_GT(worst, 0.0) << speed;
    EXPECT_GE(r.report.max_error_rad, worst) << speed;
    EXPECT_LE(r.report.max_error_rad, worst + kMeasureSlackRad * (1 + 1e-6)) << speed;
  }
}

TEST(Resample, AGridTimeOnAKeySamplesTheFirstKeyWithinItsSnap) {
  // Keys at 1 − δ and 1, δ within 1's snap: the grid time 1 is the earlier key's time for the
  // methods of the general grid loop. (Slerp's chain takes the later one: keys this close are
  // a jump, and either is a key within the snap.)
  const double delta = 0.5 * keySnapSeconds(1.0);
  const std::vector<Quat> keys = {aboutAxis(Vec3(0, 0, 1), 0.0), aboutAxis(Vec3(0, 0, 1), 0.2), aboutAxis(Vec3(0, 0, 1), 0.3),
                                  aboutAxis(Vec3(0, 0, 1), 0.5)};
  const Track track = slerpTrack({0.0, 1.0 - delta, 1.0, 2.0}, keys);
  for (const Interpolation method : {Interpolation::kBezier, Interpolation::kSquad, Interpolation::kNlerp}) {
    ResampleOptions options;
    options.method = method;
    const ResampledTrack r = resampleTrack(track, {0.0, 1.0, 2.0}, options);
    ASSERT_EQ(r.track.rotations.size(), 3u);
    EXPECT_TRUE(sameRotation(r.track.rotations[1], keys[1], 1e-12)) << static_cast<int>(method);
    EXPECT_TRUE(sameRotation(r.track.rotations[2], keys[3], 1e-12)) << static_cast<int>(method);
  }
}

TEST(Resample, NotMeasuredAToleranceKeepsTheSameKeysAndStillSaysWhereItIsNotMet) {
  // A hold (chords the path-length bound passes, which an unmeasured reduction does not look
  // at), then motion, then a turn in two axes within 15 µs, which intervals of 10 µs cannot
  // follow under 0.1°.
  Track euler;
  euler.format = {Representation::kEuler, {{{0, 1, 2}}, EulerFrame::kIntrinsic}};
  euler.interpolation = Interpolation::kLinear;
  for (int k = 0; k <= 120; ++k) {
    const double t = k / 30.0;
    const double x = k < 40 ? 0 : 0.6 * std::sin((k - 40) * 0.2), y = k <= 100 ? 0.2 * x : 0.2 * x + 0.9;
    euler.times.push_back(k <= 100 ? t : t - 1.0 / 30 + 1.5e-5);  // keys 100 and 101 15 µs apart
    const double p[3] = {x + (k > 100 ? 2.9 : 0), y, 0};
    euler.parameters.insert(euler.parameters.end(), p, p + 3);
    euler.rotations.push_back(quatFromParameters(euler.format, p));
  }
  ResampleOptions measured;
  measured.tolerance_rad = 0.1 * kPi / 180;
  ResampleOptions unmeasured = measured;
  unmeasured.measure = false;
  const std::vector<double> grid = uniformGrid(0, euler.times.back(), 30);
  const ResampledTrack a = resampleTrack(euler, grid, measured), b = resampleTrack(euler, grid, unmeasured);
  EXPECT_EQ(a.track.times, b.track.times);
  EXPECT_EQ(a.track.rotations, b.track.rotations);
  EXPECT_GT(a.report.max_error_rad, *measured.tolerance_rad);
  EXPECT_GT(a.report.rms_error_rad, 0.0);
  EXPECT_EQ(b.report.max_error_rad, 0.0);
  EXPECT_EQ(b.report.rms_error_rad, 0.0);
  // Unmet, the tolerance fails the run (exit 3): the error reached is known measured or not.
  EXPECT_EQ(a.report.unmet_error_rad, a.report.max_error_rad);
  EXPECT_EQ(b.report.unmet_error_rad, a.report.unmet_error_rad);
  EXPECT_TRUE(a.report.warnings.empty());
  EXPECT_EQ(b.report.warnings, a.report.warnings);
}

// A storage that rounds each component to a multiple of 2^-precision, whose keys take
// `precision` bytes each and times 8 bytes each: times are dear, as meshopt's are.
RotationStorage roundingStorage() {
  RotationStorage storage;
  for (int p = 6; p <= 16; ++p) storage.precisions.push_back(p);
  storage.decoded = [](const std::vector<Quat>& units, int p, std::vector<Quat>& out) {
    const auto round = [p](double v) { return std::round(std::ldexp(v, p)) / std::ldexp(1.0, p); };
    out.clear();
    for (const Quat& q : units) out.push_back(Quat(round(q.w), round(q.x), round(q.y), round(q.z)));
  };
  storage.stored_bytes = [](const Track& keys, int p, bool with_times) { return keys.keyCount() * (static_cast<size_t>(p) + (with_times ? 8 : 0)); };
  return storage;
}

TEST(Resample, CompactStorageKeepsEveryKeyCoarserWhereThatStoresSmaller) {
  // A slow turn with a jitter of about 0.05° at 120 Hz (mocap): reducing within 0.1° keeps most
  // keys, each with a time of its own, where every key shares the grid's times.
  std::mt19937 random(7);
  std::normal_distribution<double> jitter(0, 0.05 * kPi / 180);
  std::vector<double> times;
  std::vector<Quat> noisy, smooth;
  for (int k = 0; k < 240; ++k) {
    times.push_back(k / 120.0);
    noisy.push_back(quatMultiply(aboutAxis(Vec3(0, 0, 1), 0.3 * k / 120.0), aboutAxis(Vec3(1, 0, 0), jitter(random))));
    smooth.push_back(aboutAxis(Vec3(0, 0, 1), 0.3 * k / 120.0));
  }
  ResampleOptions options;
  options.tolerance_rad = 0.1 * kPi / 180;
  options.float32_times = true;
  options.storage = roundingStorage();
  ResampleOptions without_choice = options;
  without_choice.storage->stored_bytes = nullptr;
  const ResampledTrack every = resampleTrack(slerpTrack(times, noisy), times, options);
  const ResampledTrack reduced = resampleTrack(slerpTrack(times, noisy), times, without_choice);
  ASSERT_LT(reduced.track.keyCount(), times.size());
  ASSERT_GT(reduced.track.keyCount(), times.size() * 2 / 5);
  EXPECT_EQ(every.track.times, times);
  EXPECT_LT(every.report.storage_precision, reduced.report.storage_precision);
  EXPECT_LT(options.storage->stored_bytes(every.track, every.report.storage_precision, false),
            options.storage->stored_bytes(reduced.track, reduced.report.storage_precision, true));
  // Within the tolerance as played: each stored key, decoded, against its own (the curve is
  // the chain of these keys, so between keys the error is at most the larger of its ends').
  std::vector<Quat> stored;
  options.storage->decoded(noisy, every.report.storage_precision, stored);
  double worst = 0;
  for (size_t k = 0; k < times.size(); ++k) worst = std::max(worst, angularDistance(quatNormalize(stored[k]), noisy[k]));
  EXPECT_LE(worst, every.report.max_error_rad + 1e-12);
  EXPECT_LE(every.report.max_error_rad, *options.tolerance_rad);
  // A smooth turn reduces to its ends, which no coarser storage of every key beats.
  const ResampledTrack turn = resampleTrack(slerpTrack(times, smooth), times, options);
  EXPECT_EQ(turn.track.keyCount(), 2u);
}

TEST(Reduce, DecidesEveryChordAsItsPointByPointErrorDoes) {
  // Smooth motions fast enough that most chords end within a few thousandths of the tolerance
  // of it somewhere: where ChordParabola decides a chord, its decision is the one a Chord's
  // scan would make. Every kept chord is within the tolerance, and the one a key longer, which
  // the search found beyond it, is beyond.
  size_t chords_kept = 0, longer = 0;
  for (const double tolerance_deg : {0.1, 0.5, 2.0}) {
    for (const double speed : {0.5, 1.5, 4.0}) {
      KeySequence keys;
      CheckPoints checks;
      const auto rotation = [speed](double k) {
        const double t = k / 60.0;
        return quatMultiply(aboutAxis(Vec3(0, 0, 1), speed * std::sin(1.3 * t)), aboutAxis(Vec3(1, 0, 0), 0.5 * speed * std::sin(2.9 * t + 1)));
      };
      sampleMotion(rotation, 3000, {0.4}, keys, checks);
      const double tolerance = tolerance_deg * kPi / 180;
      for (const bool measure : {false, true}) {
        const std::vector<size_t> kept = reduceKeys(keys, checks, tolerance, measure).kept;
        chords_kept += kept.size() - 1;
        for (size_t s = 0; s + 1 < kept.size(); ++s) {
          longer += kept[s + 1] > kept[s] + 1;
          // A chord of one interval is taken without a look (the refinement made it so).
          if (kept[s + 1] > kept[s] + 1) {
            EXPECT_LE(chordError(keys, checks, kept[s], kept[s + 1], tolerance), tolerance) << tolerance_deg << " " << speed << " " << kept[s];
          }
          if (kept[s + 1] + 1 < keys.times.size()) {
            EXPECT_GT(chordError(keys, checks, kept[s], kept[s + 1] + 1, tolerance), tolerance) << tolerance_deg << " " << speed << " " << kept[s];
          }
        }
      }
    }
  }
  EXPECT_GT(longer, chords_kept / 2) << chords_kept;  // most chords were looked at
}

TEST(Reduce, ChordsOfHalfTurnsAreNeverKept) {
  KeySequence keys;
  CheckPoints checks;
  for (int k = 0; k <= 2; ++k) {
    keys.times.push_back(k);
    keys.values.push_back(aboutAxis(Vec3(0, 0, 1), k * kPi / 2));
    checks.begin.push_back(0);
  }
  EXPECT_TRUE(std::isinf(chordError(keys, checks, 0, 2, 1.0)));
  EXPECT_EQ(reduceKeys(keys, checks, 1.0).kept.size(), 3u);
}

}  // namespace
}  // namespace rotkey
