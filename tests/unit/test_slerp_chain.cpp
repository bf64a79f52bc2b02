#include "rotkey/slerp_chain.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rotation_matchers.hpp"
#include "rotkey/interpolate.hpp"
#include "rotkey/rotation.hpp"

namespace rotkey {
namespace {

using test::aboutAxis;
using test::randomRotations;

// Sign-continuous keys up to about 170° apart, some repeated (a hold).
std::vector<Quat> chainKeys(size_t count, unsigned seed) {
  std::vector<Quat> keys = randomRotations(count, seed);
  keys[3] = keys[2];
  makeSignsContinuous(keys);
  return keys;
}

TEST(SlerpChain, AgreesWithSlerpAtIncreasingTimesInsideAndOutsideTheKeys) {
  const std::vector<Quat> keys = chainKeys(12, 5);
  const std::vector<double> times = test::unevenTimes(keys.size(), 0.5, 0.01, 0.9, 3);
  std::mt19937 engine(4);
  std::uniform_real_distribution<double> gap(0.01, 0.9);
  SlerpChain chain(times, keys);
  // Samples before, between (several per segment, or none), on the keys, and after.
  std::vector<double> samples = {0.0, 0.2, 0.5};
  for (double t = 0.5; t < times.back() + 1; t += gap(engine) / 3) samples.push_back(t);
  samples.insert(samples.end(), {times.back() + 2, times.back() + 3});
  for (double t : samples) {
    Quat expected;
    if (t <= times.front()) expected = keys.front();
    else if (t >= times.back()) expected = keys.back();
    else {
      size_t k = 0;
      while (times[k + 1] <= t) ++k;
      expected = slerp(keys[k], keys[k + 1], (t - times[k]) / (times[k + 1] - times[k]));
    }
    const Quat got = chain.at(t);
    EXPECT_LT(quatLength(got - expected), 1e-14) << "t = " << t;
  }
}

TEST(SlerpChain, BoundsTheTurnBetweenSamplesFromAbove) {
  const std::vector<Quat> keys = chainKeys(20, 8);
  std::vector<double> times;
  for (size_t k = 0; k < keys.size(); ++k) times.push_back(0.25 * k);
  SlerpChain chain(times, keys);
  chain.at(-1);
  EXPECT_EQ(chain.turnBound(), 0);
  double previous_t = -1;
  for (double t = -0.6; t < 6; t += 0.37) {
    chain.at(t);
    // The exact turn: the arc lengths of the pieces between previous_t and t.
    double exact = 0;
    auto value = [&](double s) {
      if (s <= times.front()) return keys.front();
      if (s >= times.back()) return keys.back();
      const size_t k = static_cast<size_t>(s / 0.25);
      return slerp(keys[k], keys[k + 1], (s - times[k]) / 0.25);
    };
    Quat previous = value(previous_t);
    for (double key : times) {
      if (key > previous_t && key < t) {
        exact += angularDistance(previous, value(key));
        previous = value(key);
      }
    }
    exact += angularDistance(previous, value(t));
    EXPECT_GE(chain.turnBound(), exact - 1e-12) << "t = " << t;
    EXPECT_LE(chain.turnBound(), exact * kPi / 2 + 1e-12) << "t = " << t;  // π·sin(θ/2) ≤ πθ/2
    previous_t = t;
  }
}

TEST(SlerpChain, MayTurnAnAngleWhenItsTurnBoundReachesIt) {
  // Keys a few degrees apart, most just under 10° (as wide as a narrow segment is), with a
  // few jumps (wide segments), sampled at steps that cross none, one or several keys, and
  // from keys to just before keys: the list of wide segments only spares looking at the
  // others, whose bound must be as tight as the narrowest cosine allows.
  std::vector<Quat> keys = {identityQuat()};
  std::mt19937 engine(12);
  std::uniform_real_distribution<double> angle(0.005, 0.17);
  for (size_t k = 1; k < 60; ++k) {
    const double step = k % 13 == 5 ? 2.5 : k % 4 == 0 ? angle(engine) : 0.1742;
    const Vec3 axis = glm::normalize(Vec3(std::sin(0.3 * k), std::cos(0.7 * k), 0.5));
    keys.push_back(quatMultiply(aboutAxis(axis, step), keys.back()));
  }
  makeSignsContinuous(keys);
  const SignReport signs = signReport(keys);
  ASSERT_GE(signs.wide_segments.size(), 4u);
  std::vector<double> times;
  for (size_t k = 0; k < keys.size(); ++k) times.push_back(0.1 * k);
  std::vector<double> uneven, key_to_key;
  for (double t = 0.03; t < 6.5; t += 0.017 * (1 + static_cast<int>(t * 7) % 9)) uneven.push_back(t);
  for (size_t k = 0; k + 3 < times.size(); k += 3) key_to_key.insert(key_to_key.end(), {times[k], times[k + 3] - 1e-6});
  for (const std::vector<double>* samples : {&uneven, &key_to_key}) {
    for (double threshold : {0.2, 0.5, 0.8, 1.0, 3.0}) {
      SlerpChain chain(times, keys, &signs.wide_segments);
      chain.at(0);
      int reached = 0;
      for (double t : *samples) {
        chain.at(t);
        const bool reaches = chain.turnBound() >= threshold;
        EXPECT_EQ(chain.mayTurn(threshold), reaches) << "t = " << t << ", threshold " << threshold;
        reached += reaches;
      }
      if (threshold < 3) {
        EXPECT_GT(reached, 0) << threshold;
      }
    }
  }
}

TEST(SlerpChain, SnapsTimesNearAKeyToThatKey) {
  const std::vector<Quat> keys = chainKeys(4, 2);
  const std::vector<double> times = {0, 0.4, 0.8, 1.2};
  SlerpChain chain(times, keys);
  // 3 · 0.4 is not 1.2 in double, and float32(0.8) is 1.2e-8 above 0.8.
  EXPECT_EQ(chain.at(0.4 - 1e-12), keys[1]);
  EXPECT_EQ(chain.at(static_cast<float>(0.8)), keys[2]);
  EXPECT_EQ(chain.at(3 * 0.4), keys[3]);
}

TEST(SlerpChain, HoldsASingleKey) {
  const std::vector<Quat> keys = chainKeys(4, 2);
  const std::vector<Quat> one = {keys[0]};
  const std::vector<double> times = {1.0};
  SlerpChain chain(times, one);
  EXPECT_EQ(chain.at(0), keys[0]);
  EXPECT_EQ(chain.at(7), keys[0]);
  EXPECT_EQ(chain.turnBound(), 0);
}

}  // namespace
}  // namespace rotkey
