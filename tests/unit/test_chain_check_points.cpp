#include "rotkey/chain_check_points.hpp"

#include <gtest/gtest.h>

#include "rotation_matchers.hpp"
#include "rotkey/chord.hpp"
#include "rotkey/refine.hpp"

namespace rotkey {
namespace {

using test::aboutAxis;

Track slerpTrack(const std::vector<double>& times, const std::vector<Quat>& keys) {
  Track t;
  t.times = times;
  t.rotations = keys;
  t.interpolation = Interpolation::kSlerp;
  return t;
}

// Keys `step` radians apart about one skew axis, at the given times.
Track turningTrack(const std::vector<double>& times, double step) {
  std::vector<Quat> keys;
  for (size_t k = 0; k < times.size(); ++k) keys.push_back(aboutAxis(glm::normalize(Vec3(1, 2, 3)), step * static_cast<double>(k)));
  return slerpTrack(times, keys);
}

constexpr double kLimit = 1e-4;  // a chordSquared, about 1.1° of rotation

TEST(ChainIntervals, AcceptsAnIntervalClearOfSnapsWithItsCornersAsPoints) {
  const Track track = turningTrack({0, 0.25, 0.5, 0.75, 1.0}, 0.01);
  const RotationCurve played(track);
  CurveSampler curve(played);
  const std::vector<Quat>& keys = curve.keys();
  {
    ChainIntervals chain(curve, kLimit, 1.0);  // no piece gets a middle
    std::vector<double> times;
    std::vector<Quat> values;
    Quat end;
    ASSERT_TRUE(chain.accept(0.0, keys[0], 0.5, times, values, &end));
    EXPECT_EQ(times, std::vector<double>{0.25});
    EXPECT_EQ(values, std::vector<Quat>{keys[1]});
    EXPECT_EQ(end, keys[2]);
    // Between keys: the curve at t1 is its segment's slerp, as RotationCurve finds it.
    ASSERT_TRUE(chain.accept(0.5, keys[2], 0.6, times, values, &end));
    EXPECT_EQ(times.size(), 1u);
    EXPECT_EQ(end, curve.atSegment(2, (0.6 - 0.5) / 0.25));
  }
  {
    ChainIntervals chain(curve, kLimit, -1);  // every piece gets a middle
    std::vector<double> times;
    std::vector<Quat> values;
    Quat end;
    ASSERT_TRUE(chain.accept(0.0, keys[0], 0.5, times, values, &end));
    EXPECT_EQ(times, (std::vector<double>{0.125, 0.25, 0.375}));
    ASSERT_EQ(values.size(), 3u);
    EXPECT_EQ(values[0], quatNormalize(keys[0] + keys[1]));
    EXPECT_EQ(values[1], keys[1]);
    EXPECT_EQ(values[2], quatNormalize(keys[1] + keys[2]));
  }
}

// What the refinement's general path decides (snaps, ends outside the keys, chords that stray,
// turns near 180°) is declined, with nothing appended.
TEST(ChainIntervals, DeclinesWhatTheGeneralPathMustDecide) {
  const auto declines = [](const Track& track, double t0, double t1, double limit = kLimit) {
    const RotationCurve played(track);
    CurveSampler curve(played);
    ChainIntervals chain(curve, limit, 1.0);
    std::vector<double> times{-1.0};
    std::vector<Quat> values{Quat(1, 0, 0, 0)};
    Quat end;
    const bool accepted = chain.accept(t0, curve.at(t0), t1, times, values, &end);
    if (!accepted) {
      EXPECT_EQ(times.size(), 1u);
      EXPECT_EQ(values.size(), 1u);
    }
    return !accepted;
  };
  const double snap = 0.5 * 0x1p-23;  // within keySnapSeconds of 0.5 and of 1
  EXPECT_FALSE(declines(turningTrack({0, 0.5, 0.75, 1.0}, 0.01), 0.5, 1.0));  // the common case, for contrast
  EXPECT_TRUE(declines(turningTrack({0, 0.5 + snap, 0.75, 1.0}, 0.01), 0.5, 1.0));   // a key inside snaps to t0
  EXPECT_TRUE(declines(turningTrack({0, 0.5, 0.75, 1.0 - snap, 2.0}, 0.01), 0.5, 1.0));  // ... to t1
  EXPECT_TRUE(declines(turningTrack({0, 0.5, 0.75, 1.0 + snap, 2.0}, 0.01), 0.5, 1.0));  // a key after t1 snaps to it
  EXPECT_TRUE(declines(turningTrack({0.6, 0.75, 1.0}, 0.01), 0.5, 1.0));    // t0 before the first key
  EXPECT_TRUE(declines(turningTrack({0, 0.5, 0.75, 0.9}, 0.01), 0.5, 1.0));  // t1 after the last
  // A corner of 0.1 rad about another axis: the chord strays there by about 0.05 rad.
  const Quat bend = aboutAxis(Vec3(1, 0, 0), 0.1);
  const Track bent = slerpTrack({0, 0.5, 0.75, 1.0}, {Quat(1, 0, 0, 0), Quat(1, 0, 0, 0), bend, quatMultiply(aboutAxis(Vec3(0, 1, 0), 0.1), bend)});
  EXPECT_TRUE(declines(bent, 0.5, 1.0));
  EXPECT_FALSE(declines(bent, 0.5, 1.0, 1e-2));  // ... which a larger limit takes
  EXPECT_TRUE(declines(turningTrack({0, 0.5, 0.75, 1.0}, 1.6), 0.5, 1.0, 1e9));   // two pieces of 92°: too wide
}

// A run takes the intervals accept() takes, one after another, and stops at the first it
// declines: the same points, each end as the next key (its sign matched to the last key), and
// *start at the last end taken.
TEST(ChainIntervals, AcceptsARunOfIntervalsUpToTheFirstItDeclines) {
  // Turning slowly, then a corner of 0.1 rad about another axis at 1.25, where the chord of
  // (1.0, 1.5] strays by about 0.05 rad.
  std::vector<double> times;
  std::vector<Quat> keys;
  for (int k = 0; k <= 8; ++k) {
    times.push_back(0.25 * k);
    const Quat turn = aboutAxis(glm::normalize(Vec3(1, 2, 3)), 0.01 * k);
    keys.push_back(k <= 5 ? turn : quatMultiply(aboutAxis(Vec3(1, 0, 0), 0.1), turn));
  }
  const Track track = slerpTrack(times, keys);
  const RotationCurve played(track);
  CurveSampler curve(played);
  const std::vector<double> grid = {0, 0.5, 1.0, 1.5, 2.0};

  ChainIntervals one_by_one(curve, kLimit, 1.0);
  std::vector<double> expected_times;
  std::vector<Quat> expected_values, ends;
  Quat start = curve.keys()[0];
  for (size_t k = 1; k < grid.size(); ++k) {
    Quat end;
    if (!one_by_one.accept(grid[k - 1], start, grid[k], expected_times, expected_values, &end)) break;
    ends.push_back(end);
    start = end;
  }
  ASSERT_EQ(ends.size(), 2u);  // (1.0, 1.5] is declined

  ChainIntervals chain(curve, kLimit, 1.0);
  std::vector<double> run_times{-1.0};
  std::vector<Quat> run_values{Quat(1, 0, 0, 0)};
  std::vector<AcceptedInterval> intervals;
  KeySequence dense{{0.0}, {-curve.keys()[0]}};  // the other sign: every end is matched to it
  Quat run_start = curve.keys()[0];
  EXPECT_EQ(chain.acceptRun(grid, 1, &run_start, run_times, run_values, intervals, dense), 3u);
  EXPECT_EQ(std::vector<double>(run_times.begin() + 1, run_times.end()), expected_times);
  EXPECT_EQ(std::vector<Quat>(run_values.begin() + 1, run_values.end()), expected_values);
  ASSERT_EQ(intervals.size(), 2u);
  EXPECT_EQ(intervals[0].t0, 0.0);
  EXPECT_EQ(intervals[0].t1, 0.5);
  EXPECT_EQ(intervals[0].begin, 1u);
  EXPECT_EQ(intervals[1].t0, 0.5);
  EXPECT_EQ(intervals[1].t1, 1.0);
  EXPECT_EQ(intervals[1].begin, 2u);  // after the corner at 0.25
  EXPECT_EQ(dense.times, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(dense.values, (std::vector<Quat>{-curve.keys()[0], -ends[0], -ends[1]}));
  EXPECT_EQ(run_start, ends[1]);
  // From the declined interval, nothing is taken.
  EXPECT_EQ(chain.acceptRun(grid, 3, &run_start, run_times, run_values, intervals, dense), 3u);
  EXPECT_EQ(intervals.size(), 2u);
  EXPECT_EQ(dense.times.size(), 3u);
}

}  // namespace
}  // namespace rotkey
