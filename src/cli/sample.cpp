#include "sample.hpp"

#include <iostream>

#include "number_list.hpp"
#include "rotation_options.hpp"
#include "rotkey/number_format.hpp"
#include "rotkey/playback.hpp"
#include "text.hpp"

namespace rotkey::cli {
namespace {

std::string numbers(const std::vector<double>& v) {
  std::string out = "[";
  for (size_t n = 0; n < v.size(); ++n) out += (n ? ", " : "") + formatNumberRounded(v[n]);
  return out + "]";
}

}  // namespace

void setupSample(CLI::App& app, SampleOptions& options) {
  CLI::App* sample = app.add_subcommand("sample",
                                        "Print the orientation (and translation, scale, weights) of every channel at given times,\n"
                                        "exactly as the glTF specification plays it.");
  setExamples(*sample,
              {"rotkey sample model.glb --at 0,0.5,1 --node Hips --rotation euler --order ZXY --unit deg",
               "rotkey sample mocap.bvh --at 1.5 --json"},
              std::string(kReadsFormats) + ".");
  sample->add_option("input", options.input, "Input file (.json, .gltf, .glb, .bvh, .fbx), or - for standard input")->required();
  sample->add_option("--at", options.at, "Times in seconds: T0,T1,...")->required();
  sample->add_option("--from", options.from, "Input format when reading standard input");
  sample->add_option("--node", options.node, "Only channels of the node with this name");
  sample->add_option("--animation", options.animation, "Only channels of the animation with this name");
  sample->add_flag("--json", options.json, "Print JSON: {\"tracks\": [{\"target\", \"path\", \"times\", \"values\"}]}");
  sample->add_option("--rotation", options.rotation, "Representation of rotations (default quaternion xyzw)");
  sample->add_option("--order", options.order, "Axis order for euler/fixed, or xyzw/wxyz");
  sample->add_option("--frame", options.frame, "intrinsic or extrinsic, with --rotation euler");
  sample->add_option("--unit", options.unit, "deg or rad (default rad)");
  sample->add_flag("--allow-outside-paths", options.allow_outside_paths, "Read buffers outside the input's folder");
}

int runSample(const SampleOptions& options, const CommonOptions& common) {
  Result<std::vector<double>> at = parseTimeList(options.at, "--at");
  if (!at.ok()) return reportError("", at.status());
  Result<RotationChoice> choice = parseRotationOptions(options.rotation, options.order, options.frame, options.unit);
  if (!choice.ok()) return reportError("", choice.status());
  const RotationFormat format = choice.value().format.value_or(RotationFormat{});
  const bool degrees = choice.value().json.unit == io::AngleUnit::kDegrees;
  const std::string name = displayName(options.input);
  Result<LoadedInput> loaded = loadInput(options.input, {options.from, options.allow_outside_paths, std::nullopt, false});
  if (!loaded.ok()) return reportError(loaded.status().code == Code::kUsage ? "" : name, loaded.status());
  for (const std::string& warning : loaded.value().warnings) reportWarning(common, name, warning);

  std::vector<std::vector<std::string>> rows = {{"animation", "target", "path", "time", "value"}};
  std::string json = "{\"tracks\": [";
  size_t matched = 0;
  for (const Track& track : loaded.value().clip.tracks) {
    if (!options.node.empty() && track.target != options.node) continue;
    if (!options.animation.empty() && track.animation != options.animation) continue;
    std::vector<std::vector<double>> values;
    if (track.path == Path::kRotation) {
      const RotationCurve played(track);
      CurveSampler curve(played);
      const int width = parameterCount(format.representation);
      std::vector<double> previous;
      for (double t : at.value()) {
        std::vector<double> p(width);
        parametersFromQuat(format, curve.at(t), previous.empty() ? nullptr : previous.data(), p.data());
        previous = p;
        std::vector<double> shown;
        switch (format.representation) {
          case Representation::kQuaternion:
            shown = choice.value().json.quaternion_wxyz ? p : std::vector<double>{p[1], p[2], p[3], p[0]};
            break;
          case Representation::kAxisAngle:
            shown = {p[0], p[1], p[2], degrees ? p[3] * 180 / kPi : p[3]};
            break;
          case Representation::kMatrix:
            shown = p;
            break;
          default:
            for (double v : p) shown.push_back(degrees ? v * 180 / kPi : v);
        }
        values.push_back(shown);
      }
    } else {
      for (double t : at.value()) {
        std::vector<double> v(track.width);
        sampleValues(track, t, v.data());
        values.push_back(v);
      }
    }
    json += matched++ ? ",\n  " : "\n  ";
    json += "{\"target\": " + (track.target.empty() ? std::to_string(track.node) : jsonString(track.target));
    if (!track.animation.empty()) json += ", \"animation\": " + jsonString(track.animation);
    json += std::string(", \"path\": \"") + pathName(track.path) + "\"";
    if (track.path == Path::kRotation && choice.value().format) json += ", \"rotation\": " + jsonString(io::representationName(format));
    json += ", \"times\": " + numbers(at.value()) + ", \"values\": [";
    for (size_t k = 0; k < values.size(); ++k) {
      json += (k ? ", " : "") + numbers(values[k]);
      rows.push_back({track.animation, track.target.empty() ? "#" + std::to_string(track.node) : track.target, pathName(track.path),
                      formatNumberRounded(at.value()[k]), numbers(values[k])});
    }
    json += "]}";
  }
  json += matched ? "\n]}\n" : "]}\n";
  if (matched == 0 && (!options.node.empty() || !options.animation.empty())) {
    return reportError(name, invalidInput("", "no channel of " + (options.node.empty() ? "animation \"" + options.animation + "\"" : "node \"" + options.node + "\"")));
  }
  std::cout << (options.json ? json : formatTable(rows));
  return 0;
}

}  // namespace rotkey::cli
