// --tolerance-distance: each channel's tolerance from the node hierarchy, and the world-space
// error that the resampled channels' errors bound (rotkey/world_error.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "rotkey/resample.hpp"
#include "rotkey/world_error.hpp"

namespace rotkey::cli {

struct WorldPlan {
  // Per track: its channel's tolerance (rad for rotations, the channel's units otherwise), or
  // none for weights, which move no node.
  std::vector<std::optional<double>> tolerances;
  // Each animation is bounded alone: its nodes' extremes over its own keys (rest values where
  // it does not animate them) and its channels.
  struct Animation {
    std::vector<BoundNode> nodes;
    std::vector<size_t> tracks;  // the tracks of its channels, in order
    std::vector<BoundChannel> channels;
  };
  std::vector<Animation> animations;
  std::vector<std::string> node_names;
  std::string shell_note;  // how the shells were chosen, for -v
};

// The plan for `distance` (scene units) and `shell` (none: each node's longest child offset in
// world units; a leaf's own offset). animation_of_track groups the tracks into animations.
// With `storage`, no rotation's share is left below what its finest precision can meet, where
// the others allow it.
// Reads the translation and scale keys of deferred glTF tracks, and the first keys of their
// rotations, whose demand decides the shares. Errors: kUsage when the input has no node hierarchy or a track names no
// node; kInvalidInput for a hierarchy that is not a forest (io::nodeHierarchy), an animated node
// with a matrix, and the reading of deferred keys.
Result<WorldPlan> planWorldTolerance(const LoadedInput& input, bool deferred, const std::vector<std::string>& animation_of_track, double distance,
                                     std::optional<double> shell, const std::optional<RotationStorage>& storage);

struct WorldErrors {
  std::vector<double> of_track;  // the bound for the track's node (0 for weights)
  double worst = 0;              // over every node of every animation
  std::string worst_node;        // its name, or "node N"
};

// The bound that the channels' errors give (per track: the angle for rotations, the distance
// otherwise, each never below the truth).
WorldErrors worldErrors(const WorldPlan& plan, const std::vector<double>& channel_errors);

}  // namespace rotkey::cli
