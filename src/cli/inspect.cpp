#include "inspect.hpp"

#include <cmath>
#include <iostream>
#include <map>

#include "rotkey/number_format.hpp"
#include "rotkey/track_stats.hpp"
#include "text.hpp"

namespace rotkey::cli {
namespace {

std::string deg(double rad) { return formatNumberRounded(rad * 180.0 / kPi); }

struct ChannelFacts {
  const Track* track;
  TrackStats stats;
};

// Animations in input order: glTF animation index, else first appearance of the name.
std::vector<std::pair<std::string, std::vector<ChannelFacts>>> byAnimation(const Clip& clip) {
  std::vector<std::pair<std::string, std::vector<ChannelFacts>>> out;
  std::map<std::string, size_t> index;
  for (const Track& t : clip.tracks) {
    const std::string key = t.source_animation >= 0 ? "#" + std::to_string(t.source_animation) : t.animation;
    auto [it, inserted] = index.emplace(key, out.size());
    if (inserted) out.push_back({t.animation, {}});
    out[it->second].second.push_back({&t, trackStats(t)});
  }
  return out;
}

std::string notes(const ChannelFacts& c) {
  std::vector<std::string> parts;
  if (c.stats.sign_flips) parts.push_back(std::to_string(c.stats.sign_flips) + " sign flips");
  if (c.stats.half_turns) parts.push_back(std::to_string(c.stats.half_turns) + " keys 180 deg apart");
  if (c.track->non_unit_keys) parts.push_back(std::to_string(c.track->non_unit_keys) + " non-unit");
  if (std::isfinite(c.stats.min_gimbal_distance_rad)) parts.push_back(deg(c.stats.min_gimbal_distance_rad) + " deg from gimbal lock");
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

}  // namespace

void setupInspect(CLI::App& app, InspectOptions& options) {
  CLI::App* inspect = app.add_subcommand("inspect",
                                         "List animations and channels: interpolation, keys, time range, storage, sign flips,\n"
                                         "non-unit quaternions, keys 180 deg apart, Euler gimbal-lock proximity.");
  setExamples(*inspect, {"rotkey inspect model.glb", "rotkey inspect mocap.bvh --json", "rotkey convert clip.json -o - --to glb | rotkey inspect - --from glb"},
              std::string(kReadsFormats) + ".");
  inspect->add_option("input", options.input, "Input file (.json, .gltf, .glb, .bvh, .fbx), or - for standard input")->required();
  inspect->add_option("--from", options.from, "Input format when reading standard input");
  inspect->add_flag("--json", options.json, "Print stable JSON instead of a table");
  inspect->add_flag("--allow-outside-paths", options.allow_outside_paths, "Read buffers outside the input's folder");
}

int runInspect(const InspectOptions& options, const CommonOptions& common) {
  const std::string name = displayName(options.input);
  Result<LoadedInput> loaded = loadInput(options.input, {options.from, options.allow_outside_paths, std::nullopt, false});
  if (!loaded.ok()) return reportError(loaded.status().code == Code::kUsage ? "" : name, loaded.status());
  for (const std::string& warning : loaded.value().warnings) reportWarning(common, name, warning);
  for (const std::string& note : loaded.value().notes) reportNote(common, note);
  const auto animations = byAnimation(loaded.value().clip);
  const std::vector<io::PassThroughChannel> kept =
      loaded.value().asset ? io::passThroughChannels(*loaded.value().asset) : std::vector<io::PassThroughChannel>{};
  std::string out;
  if (options.json) {
    out = "{\"file\": " + jsonString(options.input) + ", \"format\": \"" + io::formatName(loaded.value().format) + "\", \"animations\": [";
    for (size_t a = 0; a < animations.size(); ++a) {
      out += (a ? ",\n  " : "\n  ") + std::string("{\"name\": ") + jsonString(animations[a].first) + ", \"channels\": [";
      const auto& channels = animations[a].second;
      for (size_t c = 0; c < channels.size(); ++c) {
        const Track& t = *channels[c].track;
        const TrackStats& s = channels[c].stats;
        out += (c ? ",\n    " : "\n    ") + std::string("{\"target\": ") + (t.target.empty() ? "null" : jsonString(t.target));
        out += ", \"node\": " + (t.node >= 0 ? std::to_string(t.node) : "null");
        out += std::string(", \"path\": \"") + pathName(t.path) + "\", \"interpolation\": \"" + interpolationName(t.interpolation) + "\"";
        out += ", \"keys\": " + std::to_string(t.keyCount()) + ", \"start\": " + formatNumber(t.times.front()) + ", \"end\": " + formatNumber(t.times.back());
        out += ", \"storage\": " + jsonString(t.storage);
        if (t.path == Path::kRotation) {
          out += ", \"sign_flips\": " + std::to_string(s.sign_flips) + ", \"half_turns\": " + std::to_string(s.half_turns) +
                 ", \"non_unit_keys\": " + std::to_string(t.non_unit_keys);
          out += ", \"min_gimbal_distance_deg\": " + (std::isfinite(s.min_gimbal_distance_rad) ? deg(s.min_gimbal_distance_rad) : std::string("null"));
        }
        out += "}";
      }
      out += channels.empty() ? "]}" : "\n  ]}";
    }
    out += animations.empty() ? "]" : "\n]";
    // Channels that are not tracks: glTF output keeps them, JSON output leaves them out.
    out += ", \"kept_channels\": [";
    for (size_t k = 0; k < kept.size(); ++k) {
      out += (k ? ",\n  " : "\n  ") + std::string("{\"animation\": ") + std::to_string(kept[k].animation) + ", \"animation_name\": " +
             jsonString(kept[k].animation_name) + ", \"channel\": " + std::to_string(kept[k].channel) + ", \"target\": " + jsonString(kept[k].target) + "}";
    }
    out += kept.empty() ? "]}\n" : "\n]}\n";
  } else {
    out = name + " (" + io::formatName(loaded.value().format) + "): " + std::to_string(animations.size()) + " animation" +
          (animations.size() == 1 ? "" : "s") + "\n";
    for (const auto& [animation, channels] : animations) {
      double start = channels.front().track->times.front(), end = channels.front().track->times.back();
      for (const auto& c : channels) start = std::min(start, c.track->times.front()), end = std::max(end, c.track->times.back());
      out += "\nanimation " + (animation.empty() ? std::string("(unnamed)") : "\"" + animation + "\"") + ": " + std::to_string(channels.size()) +
             " channels, " + formatNumberRounded(start) + " to " + formatNumberRounded(end) + " s\n";
      std::vector<std::vector<std::string>> rows = {{"node", "target", "path", "interpolation", "keys", "start", "end", "storage", "notes"}};
      for (const auto& c : channels) {
        const Track& t = *c.track;
        rows.push_back({t.node >= 0 ? std::to_string(t.node) : "-", t.target.empty() ? "-" : t.target, pathName(t.path), interpolationName(t.interpolation),
                        std::to_string(t.keyCount()), formatNumberRounded(t.times.front()), formatNumberRounded(t.times.back()), t.storage, notes(c)});
      }
      out += formatTable(rows);
    }
    if (!kept.empty()) {
      out += "\n" + std::to_string(kept.size()) + " channel" + (kept.size() == 1 ? "" : "s") +
             " animating no node's rotation, translation, scale or weights (glTF output keeps them, JSON output cannot):\n";
      std::vector<std::vector<std::string>> rows = {{"animation", "channel", "target"}};
      for (const io::PassThroughChannel& k : kept) {
        rows.push_back({std::to_string(k.animation) + (k.animation_name.empty() ? "" : " \"" + k.animation_name + "\""), std::to_string(k.channel), k.target});
      }
      out += formatTable(rows);
    }
  }
  std::cout << out;
  return 0;
}

}  // namespace rotkey::cli
