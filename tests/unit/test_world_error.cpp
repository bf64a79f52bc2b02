// worldErrorBounds against forward kinematics done here with matrices: random trees with
// non-uniform scales, every channel off by its error in a random direction, the origins and
// shell points of every node; worldTolerances within its distance; reduceValueKeys against a
// naive check of every dropped key.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "rotkey/value_reduce.hpp"
#include "rotkey/world_error.hpp"

namespace rotkey {
namespace {

using Vec = std::array<double, 3>;
using Mat = std::array<Vec, 3>;  // rows

struct Transform {
  Mat linear;
  Vec offset;
};

Vec transformed(const Mat& m, const Vec& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2], m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}
Mat times(const Mat& a, const Mat& b) {
  Mat out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) out[r][c] += a[r][k] * b[k][c];
  return out;
}
Mat rodrigues(const Vec& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  return {{{t * x * x + c, t * x * y - s * z, t * x * z + s * y}, {t * x * y + s * z, t * y * y + c, t * y * z - s * x}, {t * x * z - s * y, t * y * z + s * x, t * z * z + c}}};
}
Vec unit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Vec v{n(rng), n(rng), n(rng)};
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / l, v[1] / l, v[2] / l};
}
double distance(const Vec& a, const Vec& b) { return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2)); }

struct Local {
  Vec t;
  Mat r;
  Vec s;
};
Transform compose(const Transform& parent, const Local& l) {
  Mat rs = l.r;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rs[r][c] *= l.s[c];
  const Vec moved = transformed(parent.linear, l.t);
  return {times(parent.linear, rs), {parent.offset[0] + moved[0], parent.offset[1] + moved[1], parent.offset[2] + moved[2]}};
}

TEST(WorldError, BoundsForwardKinematicsOfRandomTrees) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const size_t count = 2 + trial % 7;
    std::vector<BoundNode> nodes(count);
    std::vector<Local> input(count), output(count);
    std::vector<BoundChannel> channels;
    std::vector<double> errors;
    for (size_t n = 0; n < count; ++n) {
      nodes[n].parent = n == 0 ? -1 : static_cast<int>(rng() % n);
      const Vec axis = unit(rng);
      const double length = 2 * u(rng);
      input[n] = {{axis[0] * length, axis[1] * length, axis[2] * length}, rodrigues(unit(rng), 3 * u(rng)), {0.5 + u(rng), 0.5 + u(rng), 0.5 + u(rng)}};
      if (trial % 3 == 0) input[n].s = {200 * input[n].s[0], 200 * input[n].s[0], 200 * input[n].s[0]};  // uniform, large
      nodes[n].translation = length;
      nodes[n].scale_max = std::max({input[n].s[0], input[n].s[1], input[n].s[2]});
      nodes[n].scale_min = std::min({input[n].s[0], input[n].s[1], input[n].s[2]});
      nodes[n].shell = trial % 2 ? 3 * u(rng) : 0;
      output[n] = input[n];
      // Each channel off by exactly its error, in a random direction.
      const double angle = 0.05 * u(rng), shift = 0.01 * u(rng), stretch = 0.01 * u(rng);
      output[n].r = times(rodrigues(unit(rng), angle), input[n].r);
      const Vec d = unit(rng), e = unit(rng);
      for (int c = 0; c < 3; ++c) output[n].t[c] += shift * d[c];
      for (int c = 0; c < 3; ++c) output[n].s[c] += stretch * e[c];
      for (const auto& [path, error] : {std::pair{Path::kRotation, angle}, {Path::kTranslation, shift}, {Path::kScale, stretch}}) {
        channels.push_back({static_cast<int>(n), path});
        errors.push_back(error);
      }
    }
    const std::vector<double> bounds = worldErrorBounds(nodes, channels, errors);
    // Parents come before children, so the world transforms are made in order.
    std::vector<Transform> in(count), out(count);
    const Transform identity{{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, 0, 0}};
    for (size_t n = 0; n < count; ++n) {
      const int p = nodes[n].parent;
      in[n] = compose(p < 0 ? identity : in[static_cast<size_t>(p)], input[n]);
      out[n] = compose(p < 0 ? identity : out[static_cast<size_t>(p)], output[n]);
      double worst = distance(in[n].offset, out[n].offset);
      // Shell points: world offsets of length shell from the origin, pulled back through the input's linear part.
      for (int k = 0; k < 20 && nodes[n].shell > 0; ++k) {
        const Vec w = unit(rng);
        const Mat& l = in[n].linear;
        // Solve l x = shell·w by Cramer's rule.
        const double det = l[0][0] * (l[1][1] * l[2][2] - l[1][2] * l[2][1]) - l[0][1] * (l[1][0] * l[2][2] - l[1][2] * l[2][0]) +
                           l[0][2] * (l[1][0] * l[2][1] - l[1][1] * l[2][0]);
        Vec x{};
        for (int c = 0; c < 3; ++c) {
          Mat m = l;
          for (int r = 0; r < 3; ++r) m[r][c] = nodes[n].shell * w[r];
          x[c] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                  m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) / det;
        }
        const Vec a = transformed(in[n].linear, x), b = transformed(out[n].linear, x);
        worst = std::max(worst, distance({in[n].offset[0] + a[0], in[n].offset[1] + a[1], in[n].offset[2] + a[2]},
                                         {out[n].offset[0] + b[0], out[n].offset[1] + b[1], out[n].offset[2] + b[2]}));
      }
      ASSERT_LE(worst, bounds[n] * (1 + 1e-9) + 1e-12) << "trial " << trial << " node " << n;
    }
    // The tolerances keep the bound within the distance, and are not all zero.
    const std::vector<double> tolerances = worldTolerances(nodes, channels, 0.01);
    const std::vector<double> reached = worldErrorBounds(nodes, channels, tolerances);
    for (size_t n = 0; n < count; ++n) ASSERT_LE(reached[n], 0.01) << "trial " << trial;
    ASSERT_GT(*std::max_element(tolerances.begin(), tolerances.end()), 0);
  }
}

TEST(WorldError, RotationsNearTheRootGetTheSmallestTolerances) {
  std::vector<BoundNode> chain(10);
  std::vector<BoundChannel> channels;
  for (size_t n = 0; n < chain.size(); ++n) {
    chain[n] = {static_cast<int>(n) - 1, 0.1, 1, 1, 0.1};
    channels.push_back({static_cast<int>(n), Path::kRotation});
  }
  const std::vector<double> tolerances = worldTolerances(chain, channels, 0.001);
  for (size_t n = 1; n < chain.size(); ++n) EXPECT_LT(tolerances[n - 1], tolerances[n]);
}

TEST(ValueReduce, EveryDroppedKeyIsWithinTheTolerance) {
  std::mt19937 rng(9);
  std::normal_distribution<double> step(0, 0.01);
  for (const bool stepped : {false, true}) {
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<double> times, values;
      double x = 0, y = 0;
      for (int k = 0; k < 500; ++k) {
        times.push_back(k / 30.0 + (k % 3) * 0.001);
        x += step(rng);
        y += (k / 100) % 2 ? 0 : step(rng);  // with still stretches
        values.insert(values.end(), {x, y});
      }
      const double tolerance = 0.002 * (1 + trial % 5);
      const std::vector<size_t> kept = reduceValueKeys(times, values, 2, tolerance, stepped);
      ASSERT_EQ(kept.front(), 0u);
      ASSERT_EQ(kept.back(), times.size() - 1);
      ASSERT_LT(kept.size(), times.size());
      for (size_t i = 0; i + 1 < kept.size(); ++i) {
        const size_t a = kept[i], b = kept[i + 1];
        for (size_t k = a + 1; k < b; ++k) {
          const double s = stepped ? 0 : (times[k] - times[a]) / (times[b] - times[a]);
          const double dx = values[2 * a] + (values[2 * b] - values[2 * a]) * s - values[2 * k];
          const double dy = values[2 * a + 1] + (values[2 * b + 1] - values[2 * a + 1]) * s - values[2 * k + 1];
          ASSERT_LE(std::hypot(dx, dy), tolerance) << "key " << k;
        }
      }
    }
  }
}

}  // namespace
}  // namespace rotkey
