#include "diff.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "rotkey/number_format.hpp"
#include "rotkey/playback.hpp"
#include "rotkey/resample.hpp"
#include "text.hpp"
#include "validators.hpp"

namespace rotkey::cli {
namespace {

struct ChannelDiff {
  const Track* a;
  const Track* b;
  double max = 0, rms = 0;  // degrees for rotations, units otherwise
  size_t samples = 0;
};

// Both key sets and a grid at `fps` over the union of both time ranges.
std::vector<double> compareTimes(const Track& a, const Track& b, double fps) {
  std::vector<double> times = a.times;
  times.insert(times.end(), b.times.begin(), b.times.end());
  const std::vector<double> grid = uniformGrid(std::min(a.times.front(), b.times.front()), std::max(a.times.back(), b.times.back()), fps);
  times.insert(times.end(), grid.begin(), grid.end());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

ChannelDiff compare(const Track& a, const Track& b, double fps) {
  ChannelDiff d{&a, &b};
  double sum = 0;
  const std::vector<double> times = compareTimes(a, b, fps);
  if (a.path == Path::kRotation) {
    const RotationCurve played_a(a), played_b(b);
    CurveSampler ca(played_a), cb(played_b);
    for (double t : times) {
      const double e = angularDistance(ca.at(t), cb.at(t)) * 180.0 / kPi;
      d.max = std::max(d.max, e);
      sum += e * e;
    }
  } else {
    std::vector<double> va(a.width), vb(b.width);
    for (double t : times) {
      sampleValues(a, t, va.data());
      sampleValues(b, t, vb.data());
      double e = 0;
      for (int c = 0; c < a.width; ++c) e = std::max(e, std::fabs(va[c] - vb[c]));
      d.max = std::max(d.max, e);
      sum += e * e;
    }
  }
  d.samples = times.size();
  d.rms = std::sqrt(sum / static_cast<double>(times.size()));
  return d;
}

}  // namespace

void setupDiff(CLI::App& app, DiffOptions& options) {
  CLI::App* diff = app.add_subcommand("diff",
                                      "Compare the animations of two files channel by channel (matched by animation, node and path):\n"
                                      "max and RMS error over both key sets and a dense grid. Exit 3 when a limit is exceeded or a\n"
                                      "channel is missing on one side.");
  setExamples(*diff, {"rotkey diff reference.glb candidate.glb --max-error 0.1", "rotkey diff mocap.bvh mocap.glb"},
              std::string(kReadsFormats) + ", on either side.");
  diff->add_option("a", options.a, "First file")->required();
  diff->add_option("b", options.b, "Second file")->required();
  diff->add_flag("--json", options.json, "Print JSON instead of a table");
  diff->add_option("--max-error", options.max_error_deg, "Largest rotation difference allowed, degrees")->check(positiveNumber());
  diff->add_option("--max-distance", options.max_distance, "Largest translation/scale/weights difference allowed")->check(positiveNumber());
  diff->add_option("--fps", options.fps, "Rate of the dense comparison grid (default 60)")->check(positiveNumber());
  diff->add_flag("--allow-outside-paths", options.allow_outside_paths, "Read buffers outside the inputs' folders");
}

int runDiff(const DiffOptions& options, const CommonOptions& common) {
  const LoadOptions load{"", options.allow_outside_paths, std::nullopt, false};
  Result<LoadedInput> a = loadInput(options.a, load);
  if (!a.ok()) return reportError(a.status().code == Code::kUsage ? "" : options.a, a.status());
  Result<LoadedInput> b = loadInput(options.b, load);
  if (!b.ok()) return reportError(b.status().code == Code::kUsage ? "" : options.b, b.status());
  for (const std::string& w : a.value().warnings) reportWarning(common, options.a, w);
  for (const std::string& w : b.value().warnings) reportWarning(common, options.b, w);

  std::map<std::string, const Track*> in_b;
  for (const Track& t : b.value().clip.tracks) in_b.emplace(trackKey(t), &t);
  std::vector<ChannelDiff> diffs;
  std::vector<const Track*> only_a, only_b;
  for (const Track& t : a.value().clip.tracks) {
    auto it = in_b.find(trackKey(t));
    if (it == in_b.end()) {
      only_a.push_back(&t);
      continue;
    }
    if (t.path == Path::kWeights && t.width != it->second->width) {
      only_a.push_back(&t);
      only_b.push_back(it->second);
    } else {
      const Track& other = *it->second;
      const double first = std::min(t.times.front(), other.times.front()), last = std::max(t.times.back(), other.times.back());
      if (uniformGridSize(first, last, options.fps) > kMaxGridTimes) {
        return reportError("", {Code::kUnmet, "", trackName(t) + ": comparing from " + formatNumberShort(first) + " to " + formatNumberShort(last) +
                                                      " s at " + formatNumberShort(options.fps) + " fps is more than the " +
                                                      std::to_string(static_cast<size_t>(kMaxGridTimes)) + " times rotkey samples (lower --fps)"});
      }
      diffs.push_back(compare(t, other, options.fps));
    }
    in_b.erase(it);
  }
  for (const Track& t : b.value().clip.tracks) {
    if (in_b.count(trackKey(t))) only_b.push_back(&t);
  }

  bool exceeded = !only_a.empty() || !only_b.empty();
  auto over = [&](const ChannelDiff& d) {
    const double limit = d.a->path == Path::kRotation ? options.max_error_deg : options.max_distance;
    return limit >= 0 && d.max > limit;
  };
  for (const ChannelDiff& d : diffs) exceeded |= over(d);

  std::string out;
  if (options.json) {
    out = "{\"channels\": [";
    for (size_t n = 0; n < diffs.size(); ++n) {
      const ChannelDiff& d = diffs[n];
      const bool rotation = d.a->path == Path::kRotation;
      out += (n ? ",\n  " : "\n  ") + std::string("{\"target\": ") + (d.a->target.empty() ? std::to_string(d.a->node) : jsonString(d.a->target)) +
             ", \"animation\": " + jsonString(d.a->animation) + ", \"path\": \"" + pathName(d.a->path) + "\"" +
             (rotation ? ", \"max_error_deg\": " : ", \"max_distance\": ") + formatNumberRounded(d.max) +
             (rotation ? ", \"rms_error_deg\": " : ", \"rms_distance\": ") + formatNumberRounded(d.rms) +
             ", \"samples\": " + std::to_string(d.samples) + ", \"exceeded\": " + (over(d) ? "true" : "false") + "}";
    }
    out += diffs.empty() ? "]" : "\n]";
    for (const auto& [key, list] : {std::make_pair("only_in_a", &only_a), std::make_pair("only_in_b", &only_b)}) {
      out += std::string(", \"") + key + "\": [";
      for (size_t n = 0; n < list->size(); ++n) out += (n ? ", " : "") + jsonString(trackName(*(*list)[n]));
      out += "]";
    }
    out += std::string(", \"exceeded\": ") + (exceeded ? "true" : "false") + "}\n";
  } else {
    std::vector<std::vector<std::string>> rows = {{"animation", "target", "path", "max", "rms", "samples", ""}};
    for (const ChannelDiff& d : diffs) {
      const std::string unit = d.a->path == Path::kRotation ? " deg" : "";
      rows.push_back({d.a->animation, d.a->target.empty() ? "#" + std::to_string(d.a->node) : d.a->target, pathName(d.a->path),
                      formatNumberRounded(d.max) + unit, formatNumberRounded(d.rms) + unit, std::to_string(d.samples), over(d) ? "EXCEEDED" : ""});
    }
    out = formatTable(rows);
    for (const Track* t : only_a) out += "only in " + options.a + ": " + trackName(*t) + "\n";
    for (const Track* t : only_b) out += "only in " + options.b + ": " + trackName(*t) + "\n";
  }
  std::cout << out;
  return exceeded ? static_cast<int>(Code::kUnmet) : 0;
}

}  // namespace rotkey::cli
