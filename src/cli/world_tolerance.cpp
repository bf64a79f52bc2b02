#include "world_tolerance.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

#include "rotkey/io/gltf_hierarchy.hpp"
#include "rotkey/number_format.hpp"

namespace rotkey::cli {
namespace {

// The largest a cubic Hermite segment strays beyond the segment between its keys, per unit of
// dt × |tangent|: the Hermite basis functions of the tangents peak at 4/27.
constexpr double kHermiteTangentPeak = 4.0 / 27.0;

double length3(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// How far component c (or, with c < 0, the vector) of segment k may stray beyond its keys.
double tangentSlack(const Track& t, size_t k, int c) {
  if (t.interpolation != Interpolation::kCubicSpline || k + 1 >= t.keyCount()) return 0;
  const double dt = t.times[k + 1] - t.times[k];
  const double* out = &t.out_tangents[3 * k];
  const double* in = &t.in_tangents[3 * (k + 1)];
  const double m0 = c < 0 ? length3(out) : std::fabs(out[c]), m1 = c < 0 ? length3(in) : std::fabs(in[c]);
  return kHermiteTangentPeak * dt * (m0 + m1);
}

// The largest translation length over the clip.
double largestTranslation(const Track& t) {
  double most = 0;
  for (size_t k = 0; k < t.keyCount(); ++k) {
    const double next = k + 1 < t.keyCount() ? length3(&t.values[3 * (k + 1)]) : 0;
    most = std::max({most, length3(&t.values[3 * k]), next + tangentSlack(t, k, -1)});
  }
  return most;
}

// The extremes of |scale component| over the clip: a segment whose ends differ in sign (or a
// cubic that may reach 0) passes through 0.
void scaleExtremes(const Track& t, double& most, double& least) {
  most = 0;
  least = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < t.keyCount(); ++k) {
    for (int c = 0; c < 3; ++c) {
      const double v = t.values[3 * k + c];
      double high = std::fabs(v), low = std::fabs(v);
      if (k + 1 < t.keyCount() && t.interpolation != Interpolation::kStep) {
        const double w = t.values[3 * (k + 1) + c], slack = tangentSlack(t, k, c);
        high = std::max(high, std::fabs(w)) + slack;
        low = (v > 0) != (w > 0) || v == 0 || w == 0 ? 0 : std::max(0.0, std::min(low, std::fabs(w)) - slack);
      }
      most = std::max(most, high);
      least = std::min(least, low);
    }
  }
}

BoundNode restBound(const io::RestNode& rest) {
  BoundNode node;
  node.parent = rest.parent;
  node.translation = length3(rest.translation.data());
  if (rest.has_matrix) {
    node.scale_max = rest.matrix_scale_max;
    node.scale_min = rest.matrix_scale_min;
  } else {
    node.scale_max = std::max({std::fabs(rest.scale[0]), std::fabs(rest.scale[1]), std::fabs(rest.scale[2])});
    node.scale_min = std::min({std::fabs(rest.scale[0]), std::fabs(rest.scale[1]), std::fabs(rest.scale[2])});
  }
  return node;
}

// Each node's default shell: its longest child offset in world units (through the largest
// scales above it), a leaf's own offset from its parent.
void deriveShells(std::vector<BoundNode>& nodes, const std::vector<io::RestNode>& rest) {
  std::vector<double> world_scale(nodes.size(), 1.0);
  for (size_t n = 0; n < nodes.size(); ++n) {
    for (int a = static_cast<int>(n); a >= 0; a = nodes[static_cast<size_t>(a)].parent) world_scale[n] *= nodes[static_cast<size_t>(a)].scale_max;
  }
  for (size_t n = 0; n < nodes.size(); ++n) {
    double longest = 0;
    for (const size_t c : rest[n].children) longest = std::max(longest, nodes[c].translation);
    if (!rest[n].children.empty()) {
      nodes[n].shell = world_scale[n] * longest;
    } else if (nodes[n].parent >= 0) {
      nodes[n].shell = world_scale[static_cast<size_t>(nodes[n].parent)] * nodes[n].translation;
    }
  }
}

// How many keys of a deferred rotation track are read to estimate its demand: enough for a
// minute of 120 Hz mocap, and a pre-pass over ten million keys that costs little beside theirs.
constexpr size_t kDemandKeys = 8192;

// What the plan needs of a track's keys: the keys it needs (keyDemand) and the extremes of
// its node's translation length or scale.
struct TrackSummary {
  Status read = Status::success();
  double demand = 0;
  double translation = 0;
  double scale_max = 0, scale_min = std::numeric_limits<double>::infinity();
};

TrackSummary summarize(const LoadedInput& input, bool deferred, const Track& track) {
  TrackSummary summary;
  if (track.path == Path::kWeights) return summary;
  Track read;
  size_t count = track.keyCount();
  if (deferred) {
    read = track;
    summary.read = io::readDeferredKeyPrefix(*input.asset, read, kDemandKeys, &count);
    if (!summary.read.ok()) return summary;
  }
  const Track& keys = deferred ? read : track;
  // A long rotation track's demand is estimated from its first kDemandKeys keys.
  const double sampled = static_cast<double>(keys.keyCount());
  summary.demand = keyDemand(keys) * (sampled > 2 ? (static_cast<double>(count) - 2) / (sampled - 2) : 1.0);
  if (track.path == Path::kTranslation) summary.translation = largestTranslation(keys);
  if (track.path == Path::kScale) scaleExtremes(keys, summary.scale_max, summary.scale_min);
  return summary;
}

// Every track summarized, deferred keys read in `threads` workers (and dropped once summarized).
std::vector<TrackSummary> summarizeAll(const LoadedInput& input, bool deferred) {
  const std::vector<Track>& tracks = input.clip.tracks;
  std::vector<TrackSummary> out(tracks.size());
  std::atomic<size_t> next{0};
  const auto work = [&]() {
    for (size_t t = next++; t < tracks.size(); t = next++) out[t] = summarize(input, deferred, tracks[t]);
  };
  std::vector<std::thread> workers;
  const size_t threads = std::min<size_t>(tracks.size(), std::max(1u, std::thread::hardware_concurrency()));
  for (size_t w = 1; w < threads; ++w) workers.emplace_back(work);
  work();
  for (std::thread& worker : workers) worker.join();
  return out;
}

Status applyTrack(const Track& track, const TrackSummary& summary, const std::vector<io::RestNode>& rest, BoundNode& node) {
  const size_t n = static_cast<size_t>(track.node);
  if (rest[n].has_matrix) {
    return invalidInput("nodes[" + std::to_string(n) + "]", "has a matrix and is animated (glTF animates only nodes with translation, rotation and scale)");
  }
  if (!summary.read.ok()) return summary.read;
  if (track.path == Path::kTranslation) node.translation = std::max(node.translation, summary.translation);
  if (track.path == Path::kScale) {
    node.scale_max = std::max(node.scale_max, summary.scale_max);
    node.scale_min = std::min(node.scale_min, summary.scale_min);
  }
  return Status::success();
}

// The largest angle by which the storage's finest precision moves a rotation, over a spread of
// unit quaternions: the error below which no reduction can go.
double finestStorageError(const RotationStorage& storage) {
  std::vector<Quat> units, decoded;
  for (int i = 0; i < 4096; ++i) {
    const double a = 0.37 * i, b = 0.61 * i, c = 0.89 * i;  // spread over the sphere
    units.push_back(quatNormalize(Quat(std::cos(a), std::sin(a) * std::cos(b), std::sin(a) * std::sin(b) * std::cos(c), std::sin(a) * std::sin(b) * std::sin(c))));
  }
  storage.decoded(units, storage.precisions.back(), decoded);
  double most = 0;
  for (size_t i = 0; i < units.size(); ++i) most = std::max(most, angularDistance(units[i], quatNormalize(decoded[i])));
  return most;
}

std::string nodeLabel(const WorldPlan& plan, size_t n) {
  return plan.node_names[n].empty() ? "node " + std::to_string(n) : "\"" + plan.node_names[n] + "\"";
}

}  // namespace

Result<WorldPlan> planWorldTolerance(const LoadedInput& input, bool deferred, const std::vector<std::string>& animation_of_track, double distance,
                                     std::optional<double> shell, const std::optional<RotationStorage>& storage) {
  const double least_rotation = storage ? 2 * finestStorageError(*storage) : 0;
  const std::vector<Track>& tracks = input.clip.tracks;
  if (input.asset == nullptr) return Status{Code::kUsage, "", "--tolerance-distance needs a node hierarchy: glTF or BVH input, or JSON with --into ASSET"};
  Result<std::vector<io::RestNode>> hierarchy = io::nodeHierarchy(*input.asset);
  if (!hierarchy.ok()) return hierarchy.status();
  const std::vector<io::RestNode>& rest = hierarchy.value();
  WorldPlan plan;
  for (const io::RestNode& node : rest) plan.node_names.push_back(node.name);
  std::map<std::string, size_t> animation_index;
  const std::vector<TrackSummary> summaries = summarizeAll(input, deferred);
  for (size_t t = 0; t < tracks.size(); ++t) {
    if (tracks[t].node < 0 || static_cast<size_t>(tracks[t].node) >= rest.size()) {
      return Status{Code::kUsage, "", "--tolerance-distance: track \"" + tracks[t].target + "\" names no node of the hierarchy"};
    }
    const auto [it, added] = animation_index.emplace(animation_of_track[t], plan.animations.size());
    if (added) {
      plan.animations.emplace_back();
      for (const io::RestNode& node : rest) plan.animations.back().nodes.push_back(restBound(node));
    }
    WorldPlan::Animation& animation = plan.animations[it->second];
    animation.tracks.push_back(t);
    animation.channels.push_back({tracks[t].node, tracks[t].path, summaries[t].demand, tracks[t].path == Path::kRotation ? least_rotation : 0});
    if (Status s = applyTrack(tracks[t], summaries[t], rest, animation.nodes[static_cast<size_t>(tracks[t].node)]); !s.ok()) return s;
  }
  plan.tolerances.assign(tracks.size(), std::nullopt);
  double least_shell = std::numeric_limits<double>::infinity(), most_shell = 0;
  for (WorldPlan::Animation& animation : plan.animations) {
    if (shell) {
      for (BoundNode& node : animation.nodes) node.shell = *shell;
    } else {
      deriveShells(animation.nodes, rest);
    }
    for (const BoundNode& node : animation.nodes) {
      least_shell = std::min(least_shell, node.shell);
      most_shell = std::max(most_shell, node.shell);
    }
    const std::vector<double> tolerances = worldTolerances(animation.nodes, animation.channels, distance);
    for (size_t c = 0; c < animation.tracks.size(); ++c) {
      if (animation.channels[c].path != Path::kWeights) plan.tolerances[animation.tracks[c]] = tolerances[c];
    }
  }
  plan.shell_note = shell ? "every node's points within " + formatNumberShort(*shell) + " of its origin count (--shell)"
                          : "each node's points within its longest child offset of its origin count (a leaf's: its own offset), from " +
                                formatNumberShort(plan.animations.empty() ? 0 : least_shell) + " to " + formatNumberShort(most_shell) +
                                " (--shell S sets one for all)";
  return plan;
}

WorldErrors worldErrors(const WorldPlan& plan, const std::vector<double>& channel_errors) {
  WorldErrors out;
  out.of_track.assign(channel_errors.size(), 0.0);
  for (const WorldPlan::Animation& animation : plan.animations) {
    std::vector<double> errors;
    for (const size_t t : animation.tracks) errors.push_back(channel_errors[t]);
    const std::vector<double> bounds = worldErrorBounds(animation.nodes, animation.channels, errors);
    for (size_t c = 0; c < animation.tracks.size(); ++c) {
      if (animation.channels[c].path != Path::kWeights) out.of_track[animation.tracks[c]] = bounds[static_cast<size_t>(animation.channels[c].node)];
    }
    for (size_t n = 0; n < bounds.size(); ++n) {
      if (bounds[n] > out.worst || out.worst_node.empty()) {
        out.worst = bounds[n];
        out.worst_node = nodeLabel(plan, n);
      }
    }
  }
  return out;
}

}  // namespace rotkey::cli
