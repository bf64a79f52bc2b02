// The world-space error of an animated node hierarchy, bounded from the errors of its channels,
// and per-channel tolerances that keep it within a distance (--tolerance-distance). The proof
// of the bound is in docs/numerics.md ("World-space error").
#pragma once

#include <vector>

#include "rotkey/track.hpp"

namespace rotkey {

// One node over one clip: its parent, the largest length of its local translation and the
// extremes of its scale's components over the clip (its rest values where not animated), and
// the world radius of the points that move with it (its shell). A node with a matrix gives
// bounds of its linear part's singular values.
struct BoundNode {
  int parent = -1;  // -1 for a root; parents form a forest (callers refuse cycles)
  double translation = 0;
  double scale_max = 1;  // >= every |scale component| at every instant
  double scale_min = 1;  // <= every |scale component| at every instant, >= 0
  double shell = 0;      // world units
};

// A channel of a node. Its error: for rotations the angle (rad) by which the played rotation
// may differ from the intended one, for translation and scale the distance (channel units).
// `demand`: how many keys the channel needs per 1/sqrt(tolerance) (keyDemand), which decides
// how the distance is shared; `least`: the smallest tolerance it can meet (its storage's error).
struct BoundChannel {
  int node = 0;
  Path path = Path::kRotation;
  double demand = 1;
  double least = 0;
};

// How many keys a LINEAR playback of the track's curve needs within a tolerance e, times
// sqrt(e): the integral of sqrt(curvature / 8) over the keys' second differences (rotations in
// radians, from the sign-continuous quaternions; other paths in their units). 0 for a channel
// that moves in straight lines or not at all. Cost: O(keys).
double keyDemand(const Track& track);

// For every node, a bound on how far (world units) its origin and every point of its shell
// are, at any instant, from where the intended clip puts them, given that each channel plays
// within `errors[c]` of its intended curve. Translations and scales of the output's nodes
// count in their descendants'. Weights channels do not move nodes and are ignored. Cost:
// O(nodes × depth).
std::vector<double> worldErrorBounds(const std::vector<BoundNode>& nodes, const std::vector<BoundChannel>& channels,
                                     const std::vector<double>& errors);

// Tolerances for the channels (rad for rotations, channel units otherwise) whose errors keep
// worldErrorBounds within `distance` (> 0) for every node. Each node's distance is shared among
// the channels above it in proportion to (demand² × coefficient)^(1/3), which minimises the
// keys of one chain when each channel needs demand / sqrt(tolerance) of them; then each
// channel's share grows by the least slack of the nodes below it, until none is left; a
// channel whose tolerance falls below its `least` gets a larger share, as far as the others
// allow. A channel
// whose lever is unbounded gets 0. Weights channels get 0 and are to be left as they are.
// Cost: O(nodes × depth).
std::vector<double> worldTolerances(const std::vector<BoundNode>& nodes, const std::vector<BoundChannel>& channels, double distance);

}  // namespace rotkey
