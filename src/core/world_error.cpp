#include "rotkey/world_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotkey {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The world displacement an error moves a point by, per unit of the coefficient: a rotation by
// θ moves a point at distance r by 2 sin(θ/2)·r; a translation or scale error is a distance.
double displacement(Path path, double error) { return path == Path::kRotation ? 2 * std::sin(std::min(error, kPi) / 2) : error; }

// The error that moves a point by `moved` for a coefficient of 1: displacement's inverse.
double errorFor(Path path, double moved) {
  if (path != Path::kRotation) return moved;
  return moved >= 2 ? kPi : 2 * std::asin(moved / 2);
}

// The parts of the bound that do not depend on the point: for node i, the largest singular
// value of its parent's world linear part in the output (whose scales may be off by their
// errors) and the smallest in the input.
struct ParentScales {
  std::vector<double> output_max, input_min;
};

ParentScales parentScales(const std::vector<BoundNode>& nodes, const std::vector<double>& scale_errors) {
  ParentScales s{std::vector<double>(nodes.size(), 1.0), std::vector<double>(nodes.size(), 1.0)};
  for (size_t n = 0; n < nodes.size(); ++n) {
    for (int m = nodes[n].parent; m >= 0; m = nodes[static_cast<size_t>(m)].parent) {
      const BoundNode& a = nodes[static_cast<size_t>(m)];
      s.output_max[n] *= a.scale_max + scale_errors[static_cast<size_t>(m)];
      s.input_min[n] *= a.scale_min;
    }
  }
  return s;
}

// Calls visit(channel, coefficient) for every channel at node n or above it: the point of n
// that moves most moves by at most coefficient × displacement(path, error) through that channel.
// The terms are those of W'x - Wx = sum_i P'_i (A'_i - A_i) Q_i x, with P'_i the output's
// transforms above node i and Q_i the input's below it (docs/numerics.md).
template <typename Visit>
void forEachCoefficient(const std::vector<BoundNode>& nodes, const std::vector<std::vector<size_t>>& channels_of, const std::vector<BoundChannel>& channels,
                        const ParentScales& scales, size_t n, Visit&& visit) {
  // below: a bound on |S_i v| for the vector v from node i's origin to node n's, in i's frame.
  double below = 0;
  for (size_t i = n;;) {
    const BoundNode& node = nodes[i];
    const double shell = nodes[n].shell > 0 ? nodes[n].shell / scales.input_min[i] : 0;  // 0/0: no shell
    const double lever = below + shell;
    for (const size_t c : channels_of[i]) {
      const Path path = channels[c].path;
      double coefficient = scales.output_max[i];
      if (path == Path::kRotation) coefficient *= lever;
      if (path == Path::kScale) coefficient = lever > 0 ? coefficient * lever / node.scale_min : 0;
      if (std::isnan(coefficient)) coefficient = kInfinity;
      visit(c, coefficient);
    }
    if (node.parent < 0) break;
    const size_t parent = static_cast<size_t>(node.parent);
    below = nodes[parent].scale_max * (node.translation + below);
    i = parent;
  }
}

std::vector<std::vector<size_t>> channelsOfNodes(size_t node_count, const std::vector<BoundChannel>& channels) {
  std::vector<std::vector<size_t>> of(node_count);
  for (size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].path != Path::kWeights) of[static_cast<size_t>(channels[c].node)].push_back(c);
  }
  return of;
}

std::vector<double> scaleErrors(size_t node_count, const std::vector<BoundChannel>& channels, const std::vector<double>& errors) {
  std::vector<double> of(node_count, 0.0);
  for (size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].path == Path::kScale) of[static_cast<size_t>(channels[c].node)] += errors[c];
  }
  return of;
}

// One round of sharing: tolerances from the scale errors the output may have.
std::vector<double> sharedTolerances(const std::vector<BoundNode>& nodes, const std::vector<BoundChannel>& channels, double distance,
                                     const std::vector<double>& scale_errors, const std::vector<double>& boost) {
  const std::vector<std::vector<size_t>> channels_of = channelsOfNodes(nodes.size(), channels);
  const ParentScales scales = parentScales(nodes, scale_errors);
  // The weights, (demand² × the largest coefficient)^(1/3): a world distance for rotations
  // (rad² × distance per rad) and for translations (distance × 1) alike. Still channels keep a
  // thousandth of the largest weight, so that none is held to an exact copy.
  std::vector<double> largest(channels.size(), 0.0);
  for (size_t n = 0; n < nodes.size(); ++n) {
    forEachCoefficient(nodes, channels_of, channels, scales, n, [&](size_t c, double coefficient) { largest[c] = std::max(largest[c], coefficient); });
  }
  std::vector<double> weight(channels.size(), 0.0);
  double heaviest = 0;
  for (size_t c = 0; c < channels.size(); ++c) {
    const double size = channels[c].demand * channels[c].demand * largest[c];
    weight[c] = std::isfinite(size) ? std::cbrt(size) : 0;
    heaviest = std::max(heaviest, weight[c]);
  }
  for (size_t c = 0; c < channels.size(); ++c) weight[c] = boost[c] * std::max(weight[c], heaviest > 0 ? 1e-3 * heaviest : 1.0);
  std::vector<double> moved(channels.size(), kInfinity);  // the displacement each channel may cause, per unit coefficient
  for (size_t n = 0; n < nodes.size(); ++n) {
    double total = 0;
    forEachCoefficient(nodes, channels_of, channels, scales, n, [&](size_t c, double) { total += weight[c]; });
    forEachCoefficient(nodes, channels_of, channels, scales, n, [&](size_t c, double coefficient) {
      if (coefficient > 0) moved[c] = std::min(moved[c], distance * weight[c] / total / coefficient);
    });
  }
  // The slack: every node whose bound is below the distance lets the channels above it grow by
  // their ratio; a channel grows by the least ratio below it, so that no node exceeds it.
  for (int round = 0; round < 4; ++round) {
    std::vector<double> bound(nodes.size(), 0.0);
    std::vector<double> growth(channels.size(), kInfinity);
    for (size_t n = 0; n < nodes.size(); ++n) {
      forEachCoefficient(nodes, channels_of, channels, scales, n, [&](size_t c, double coefficient) {
        if (coefficient > 0 && std::isfinite(moved[c])) bound[n] += coefficient * moved[c];
      });
      forEachCoefficient(nodes, channels_of, channels, scales, n, [&](size_t c, double coefficient) {
        if (coefficient > 0) growth[c] = std::min(growth[c], bound[n] > 0 ? distance / bound[n] : kInfinity);
      });
    }
    for (size_t c = 0; c < channels.size(); ++c) {
      if (std::isfinite(growth[c]) && growth[c] > 1) moved[c] *= growth[c];
    }
  }
  std::vector<double> tolerances(channels.size(), 0.0);
  for (size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].path == Path::kWeights) continue;
    tolerances[c] = std::isfinite(moved[c]) ? errorFor(channels[c].path, moved[c]) : (channels[c].path == Path::kRotation ? kPi : 1e300);
  }
  return tolerances;
}

}  // namespace

double keyDemand(const Track& track) {
  const size_t n = track.keyCount();
  const bool rotation = track.path == Path::kRotation;
  const int width = rotation ? 4 : track.width;
  if (n < 3 || width == 0 || track.interpolation == Interpolation::kStep) return 0;
  const auto value = [&](size_t k, int c, double sign) { return sign * (rotation ? track.rotations[k][c] : track.values[k * width + c]); };
  double demand = 0;
  for (size_t k = 1; k + 1 < n; ++k) {
    const double h0 = track.times[k] - track.times[k - 1], h1 = track.times[k + 1] - track.times[k];
    // Neighbours on the key's hemisphere; a quaternion's chord is half its angle.
    double before = 1, after = 1;
    if (rotation) {
      before = quatDot(track.rotations[k - 1], track.rotations[k]) < 0 ? -1 : 1;
      after = quatDot(track.rotations[k + 1], track.rotations[k]) < 0 ? -1 : 1;
    }
    double squared = 0;
    for (int c = 0; c < width; ++c) {
      const double bend = (value(k + 1, c, after) - value(k, c, 1)) / h1 - (value(k, c, 1) - value(k - 1, c, before)) / h0;
      squared += bend * bend;
    }
    const double curvature = (rotation ? 2 : 1) * 2 * std::sqrt(squared) / (h0 + h1);
    demand += std::sqrt(curvature / 8) * (h0 + h1) / 2;
  }
  return demand;
}

std::vector<double> worldErrorBounds(const std::vector<BoundNode>& nodes, const std::vector<BoundChannel>& channels, const std::vector<double>& errors) {
  const std::vector<std::vector<size_t>> channels_of = channelsOfNodes(nodes.size(), channels);
  const ParentScales scales = parentScales(nodes, scaleErrors(nodes.size(), channels, errors));
  std::vector<double> bounds(nodes.size(), 0.0);
  for (size_t n = 0; n < nodes.size(); ++n) {
    forEachCoefficient(nodes, channels_of, channels, scales, n, [&](size_t c, double coefficient) {
      const double moved = displacement(channels[c].path, errors[c]);
      if (moved > 0) bounds[n] += coefficient * moved;  // an exact channel adds nothing, even at an unbounded lever
    });
  }
  return bounds;
}

std::vector<double> worldTolerances(const std::vector<BoundNode>& nodes, const std::vector<BoundChannel>& channels, double distance) {
  // Scale errors widen the output's parent scales, which the tolerances depend on: each round
  // shares the distance with the scale tolerances of the round before, which are larger than
  // its own, and the last is checked and shrunk until its bound is within the distance. A
  // channel below the least error it can be played with gets a larger weight the next round.
  std::vector<double> tolerances(channels.size(), 0.0);
  std::vector<double> scale_errors(nodes.size(), 0.0);
  std::vector<double> boost(channels.size(), 1.0);
  for (int round = 0; round < 6; ++round) {
    tolerances = sharedTolerances(nodes, channels, distance, scale_errors, boost);
    scale_errors = scaleErrors(nodes.size(), channels, tolerances);
    for (size_t c = 0; c < channels.size(); ++c) {
      if (tolerances[c] < channels[c].least && tolerances[c] > 0) boost[c] *= 1.25 * channels[c].least / tolerances[c];
    }
  }
  for (int check = 0; check < 8; ++check) {
    const std::vector<double> bounds = worldErrorBounds(nodes, channels, tolerances);
    const double worst = bounds.empty() ? 0 : *std::max_element(bounds.begin(), bounds.end());
    if (worst <= distance) return tolerances;
    // Every term is linear in its channel's displacement, and smaller scale errors only make
    // the coefficients smaller: dividing each displacement by `over` divides the bound at least.
    const double over = worst / distance * (1 + 1e-12);
    for (size_t c = 0; c < channels.size(); ++c) tolerances[c] = errorFor(channels[c].path, displacement(channels[c].path, tolerances[c]) / over);
  }
  return std::vector<double>(channels.size(), 0.0);
}

}  // namespace rotkey
