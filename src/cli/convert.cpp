#include "convert.hpp"

#include <cmath>

#include "into.hpp"
#include "output.hpp"
#include "rotation_options.hpp"
#include "text.hpp"
#include "rotkey/express.hpp"
#include "rotkey/number_format.hpp"
#include "validators.hpp"

namespace rotkey::cli {
void setupConvert(CLI::App& app, ConvertOptions& options) {
  CLI::App* convert = app.add_subcommand(
      "convert",
      "Change file format and/or rotation representation without changing what plays.");
  setExamples(*convert,
              {"rotkey convert clip.json -o clip.glb",
               "rotkey convert model.glb -o clip.json --rotation euler --order ZXY --unit deg",
               "rotkey convert blender_keys.json -o walk.glb --into character.glb",
               "rotkey convert mocap.bvh -o mocap.glb --scale 0.01 --compress"},
              std::string(kReadsFormats) + "; writes JSON, .gltf and .glb.\n"
              "Which --rotation, --order and --frame match Blender, Maya, 3ds Max, MotionBuilder, Houdini, Unity, Unreal,\n"
              "Godot, three.js, BVH and FBX: docs/conventions.md (installed as share/doc/rotkey/docs/conventions.md).");
  convert->add_option("input", options.input, "Input file (.json, .gltf, .glb, .bvh, .fbx), or - for standard input")->required();
  convert->add_option("-o,--output", options.output, "Output file (.json, .gltf, .glb), or - for standard output")->required();
  convert->add_option("--from", options.from, "Input format when reading standard input: json, gltf, glb, bvh, fbx");
  convert->add_option("--to", options.to, "Output format when writing standard output: json, gltf, glb");
  convert->add_option("--rotation", options.rotation,
                      "JSON output representation: quaternion, matrix, euler, fixed, heading-pitch-roll, "
                      "axis-angle, rotation-vector (default: each track's own)");
  convert->add_option("--order", options.order, "Axis order for euler/fixed (XYZ ... ZYZ), or xyzw/wxyz for quaternions");
  convert->add_option("--frame", options.frame, "intrinsic or extrinsic, with --rotation euler");
  convert->add_option("--unit", options.unit, "Angle unit of JSON output: deg or rad (default rad)");
  convert->add_option("--tolerance", options.tolerance_deg,
                      "Largest error in degrees where keys must be inserted (default 0.01)")
      ->check(positiveNumber());
  convert->add_option("--into", options.into, "Write the tracks into a copy of this .gltf/.glb, matching targets to node names");
  convert->add_flag("--embed", options.embed, "For .gltf output: buffers as data: URIs instead of a .bin file");
  convert->add_flag("--quantize", options.quantize, "glTF output: rotations (and weights in [-1, 1]) as normalised 16-bit integers (at most 0.007 deg off each key)");
  convert->add_flag("--compress", options.compress, "glTF output: animation data compressed with EXT_meshopt_compression (implies --quantize)");
  convert->add_option("--scale", options.scale, "BVH and FBX input: multiply lengths by this (BVH has no units, default 1; FBX default: its unit in metres, so centimetres × 0.01)")
      ->check(positiveNumber());
  convert->add_flag("--keep-axes", options.keep_axes, "FBX input: keep the file's axes (default: turned to glTF's +Y up at the root nodes)");
  convert->add_flag("--strict", options.strict, "BVH input: refuse a Frames: count that disagrees with the frame lines");
  convert->add_flag("--allow-outside-paths", options.allow_outside_paths,
                    "Read buffers that lie outside the input's folder (absolute paths, '..')");
}

int runConvert(const ConvertOptions& options, const CommonOptions& common) {
  Result<io::Format> output_format = io::resolveOutputFormat(options.output, options.to, "--to");
  if (!output_format.ok()) return reportError("", output_format.status());
  const bool json_output = output_format.value() == io::Format::kJson;
  Result<RotationChoice> choice = parseRotationOptions(options.rotation, options.order, options.frame, options.unit);
  if (!choice.ok()) return reportError("", choice.status());
  if (!json_output && choice.value().format && choice.value().format->representation != Representation::kQuaternion) {
    return reportError("", {Code::kUsage, "", "glTF stores quaternions; --rotation " + options.rotation + " is for JSON output"});
  }
  if (!options.into.empty() && json_output) return reportError("", {Code::kUsage, "", "--into writes a glTF asset; give a .gltf or .glb output"});
  if ((options.quantize || options.compress) && json_output) {
    return reportError("", {Code::kUsage, "", std::string(options.compress ? "--compress" : "--quantize") + " is for glTF output; JSON keeps every number"});
  }

  Status spared = io::checkStandardOutputIsNotAnInput({options.input, options.into}, {options.output});
  if (!spared.ok()) return reportError("", spared);
  const LoadOptions load{options.from, options.allow_outside_paths, options.scale, options.strict, false, options.keep_axes};
  const std::string input_name = displayName(options.input);
  Result<LoadedInput> loaded = loadInput(options.input, load);
  if (!loaded.ok()) return reportError(loaded.status().code == Code::kUsage ? "" : input_name, loaded.status());
  for (const std::string& warning : loaded.value().warnings) reportWarning(common, input_name, warning);
  for (const std::string& note : loaded.value().notes) reportNote(common, note);
  if (json_output) warnAboutPassThrough(common, input_name, loaded.value());
  LoadedInput input = std::move(loaded).value();
  std::vector<io::NamedPath> reads, writes;
  addReads(reads, options.input, input, "the input");
  if (!options.into.empty()) {
    Result<LoadedInput> merged = mergeInto(std::move(input), options.into, load, common);
    if (!merged.ok()) return reportError(merged.status().code == Code::kUsage ? "" : options.into, merged.status());
    input = std::move(merged).value();
    addReads(reads, options.into, input, "the --into asset");
  }
  addWrites(writes, options.output, output_format.value(), options.embed, "-o", &reads);
  if (Status aliased = io::checkNothingWrittenIsRead(reads, writes); !aliased.ok()) return reportError("", aliased);

  const double tolerance_rad = options.tolerance_deg * kPi / 180.0;
  const OutputKind kind = json_output ? OutputKind::kKeyframes : OutputKind::kGltf;
  Clip output;
  for (const Track& track : input.clip.tracks) {
    const RotationFormat format = choice.value().format.value_or(track.format);
    ExpressedTrack expressed = expressTrack(track, format, kind, tolerance_rad);
    if (expressed.keys_inserted) {
      reportNote(common, trackName(track) + ": " + interpolationName(track.interpolation) +
                             " keys cannot be carried into this representation; " +
                             std::to_string(expressed.inserted) + " slerp keys inserted (max error " +
                             formatNumberShort(expressed.max_error_rad * 180 / kPi) + " deg)");
    }
    warnAboutGimbalLock(common, input_name, trackName(track), expressed);
    output.tracks.push_back(std::move(expressed.track));
  }

  OutputRequest request{options.output, output_format.value(), json_output ? nullptr : input.asset,
                        choice.value().json, options.embed, options.quantize, options.compress};
  Warnings warnings;
  Status written = writeClip(output, request, &warnings);
  for (const std::string& warning : warnings) reportWarning(common, options.output, warning);
  if (!written.ok()) return reportError(written.code == Code::kOutputFailed ? "" : input_name, written);
  if (options.output != "-") reportVerbose(common, "wrote " + options.output);
  return 0;
}

}  // namespace rotkey::cli
