#include "resample.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

#include "number_list.hpp"
#include "output.hpp"
#include "report.hpp"
#include "rotkey/number_format.hpp"
#include "rotation_options.hpp"
#include "rotkey/express.hpp"
#include "rotkey/io/gltf_stream_writer.hpp"
#include "rotkey/resample.hpp"
#include "validators.hpp"
#include "into.hpp"
#include "world_tolerance.hpp"

namespace rotkey::cli {
namespace {

// --method: how to fill between the input keys; none (no --method) for each track's own.
// "source" is linear in the track's own representation (per-angle for Euler keys).
Result<std::optional<Interpolation>> parseMethod(const std::string& name) {
  static const std::map<std::string, std::optional<Interpolation>> kByName = {
      {"", std::nullopt},           {"step", Interpolation::kStep},     {"slerp", Interpolation::kSlerp},
      {"nlerp", Interpolation::kNlerp}, {"bezier", Interpolation::kBezier}, {"squad", Interpolation::kSquad},
      {"source", Interpolation::kLinear}};
  auto it = kByName.find(name);
  if (it == kByName.end()) return Status{Code::kUsage, "", "--method " + name + ": use step, slerp, nlerp, bezier, squad or source"};
  return it->second;
}

// Tracks of one animation share one grid, from the earliest first key to the latest last key,
// so they share one input accessor and the clip keeps its exact duration.
std::string animationKey(const Track& t) {
  return t.source_animation >= 0 ? "#" + std::to_string(t.source_animation) : "name:" + t.animation;
}

// A channel in messages: "\"Hips\" rotation", or "node 3 rotation" for an unnamed node.
std::string channelName(const Track& track) {
  return (track.target.empty() ? "node " + std::to_string(track.node) : "\"" + track.target + "\"") + " " + pathName(track.path);
}

// The grids of the tracks: each animation's, or in place (no --fps/--times) each track's own
// key times, once for tracks that read the same glTF input accessor.
struct Grids {
  std::map<std::string, std::vector<double>> by_key;
  std::vector<std::string> key_of_track;
  const std::vector<double>& of(size_t track) const { return by_key.at(key_of_track[track]); }
};

// In place: each track's own times, deferred glTF tracks' read here; tracks whose times are
// equal (a channel each of one clip, with an input accessor each) share one grid.
Result<Grids> ownTimes(const LoadedInput& input, bool deferred, std::map<std::string, std::string>* names) {
  Grids grids;
  std::map<size_t, std::string> by_accessor;
  std::multimap<std::pair<size_t, double>, std::string> by_size_and_end;  // where equal times may be
  for (size_t n = 0; n < input.clip.tracks.size(); ++n) {
    const Track& t = input.clip.tracks[n];
    const size_t accessor = deferred ? io::deferredInputAccessor(*input.asset, t) : 0;
    if (auto it = by_accessor.find(accessor); deferred && it != by_accessor.end()) {
      grids.key_of_track.push_back(it->second);
      continue;
    }
    Track times = t;  // deferred: without keys
    if (deferred) {
      if (Status read = io::readDeferredTimes(*input.asset, times); !read.ok()) return read;
    }
    std::string key = "#track " + std::to_string(n);
    const auto [first, last] = by_size_and_end.equal_range({times.times.size(), times.times.back()});
    const auto same = std::find_if(first, last, [&](const auto& entry) { return grids.by_key.at(entry.second) == times.times; });
    if (same != last) {
      key = same->second;
    } else {
      names->emplace(key, channelName(t));
      by_size_and_end.emplace(std::make_pair(times.times.size(), times.times.back()), key);
      grids.by_key[key] = std::move(times.times);
    }
    if (deferred) by_accessor.emplace(accessor, key);
    grids.key_of_track.push_back(key);
  }
  return grids;
}

// The grid of each animation: explicit_times, or every 1/fps from the first key of any of its
// channels through the last; in place, ownTimes. names[key] says "the clip", "animation X" or
// the channel, for messages. Errors: kUnmet for a grid of more than kMaxGridTimes times; in
// place, the input's.
Result<Grids> animationGrids(const LoadedInput& input, bool deferred, double fps, const std::vector<double>& explicit_times, bool in_place,
                             std::map<std::string, std::string>* names) {
  if (in_place) return ownTimes(input, deferred, names);
  Grids grids;
  std::map<std::string, std::pair<double, double>> spans;
  for (size_t n = 0; n < input.clip.tracks.size(); ++n) {
    const Track& t = input.clip.tracks[n];
    grids.key_of_track.push_back(animationKey(t));
    names->emplace(animationKey(t), t.animation.empty() ? std::string("the clip") : "animation \"" + t.animation + "\"");
    const std::pair<double, double> span = deferred ? input.time_spans[n] : std::make_pair(t.times.front(), t.times.back());
    auto [it, inserted] = spans.emplace(animationKey(t), span);
    if (!inserted) {
      it->second.first = std::min(it->second.first, span.first);
      it->second.second = std::max(it->second.second, span.second);
    }
  }
  for (const auto& [key, span] : spans) {
    const double size = explicit_times.empty() ? uniformGridSize(span.first, span.second, fps) : 0;
    if (size > kMaxGridTimes) {
      return Status{Code::kUnmet, "", (*names)[key] + " from " + formatNumberShort(span.first) + " to " + formatNumberShort(span.second) + " s at " +
                                          formatNumberShort(fps) + " fps is " + formatNumberShort(size) + " times, more than the " +
                                          std::to_string(static_cast<size_t>(kMaxGridTimes)) + " rotkey samples (lower --fps)"};
    }
    grids.by_key[key] = explicit_times.empty() ? uniformGrid(span.first, span.second, fps) : explicit_times;
  }
  return grids;
}

// What every channel's work shares (resampleChannels).
struct ChannelWork {
  const io::GltfAsset* asset;  // where deferred keys are read from
  bool deferred;               // glTF input: keys are read in the workers
  const Grids& grids;
  const std::vector<ResampleOptions>& options;  // one for every track, or one for all
  const ResampleOptions& of(size_t track) const { return options.size() == 1 ? options[0] : options[track]; }
  const std::map<std::string, io::SharedGltfTimes>& shared_times;  // glTF output: the grids in float32
  io::GltfStreamWriter* writer;  // glTF output, else null
};

// Resamples every track on its animation's grid in `threads` workers: reads its keys where
// they are deferred, and for glTF output gives them to the writer, which encodes them to
// float32 (the doubles are dropped). Each track's keys are dropped once done, so input and
// output are not both held. Returns the first channel's error, whatever the threads did;
// results[n] holds track n's report (and keys, for JSON output).
Status resampleChannels(const ChannelWork& work, size_t threads, std::vector<Track>& tracks, std::vector<ResampledTrack>& results) {
  std::vector<Status> read_errors(tracks.size(), Status::success());
  std::vector<Status> encode_errors(tracks.size(), Status::success());
  std::atomic<size_t> next{0};
  auto worker_loop = [&]() {
    for (size_t i = next++; i < tracks.size(); i = next++) {
      // In the order the output is written in, where it is written while they are done.
      const size_t n = work.writer != nullptr ? work.writer->order()[i] : i;
      Track& track = tracks[n];
      // Rotation keys are made sign-continuous as they are read, while they are in cache.
      std::optional<SignReport> continuous_signs;
      if (work.deferred) {
        read_errors[n] = io::readDeferredKeys(*work.asset, track, &continuous_signs);
        if (!read_errors[n].ok()) continue;
      }
      // Its rotations become the curve's keys; the rest of the track stays for what follows.
      results[n] = resampleTrack(std::move(track), work.grids.of(n), work.of(n), std::move(continuous_signs));
      if (work.writer != nullptr) {
        encode_errors[n] = work.writer->put(n, results[n].track, &work.shared_times.at(work.grids.key_of_track[n]), results[n].report.storage_precision);
        results[n].track = emptyLike(results[n].track);  // its doubles are done with
      }
      track = emptyLike(track);  // the input's keys are done with: input and output are not both held
    }
  };
  std::vector<std::thread> workers;
  for (size_t t = 1; t < threads; ++t) workers.emplace_back(worker_loop);
  worker_loop();
  for (std::thread& worker : workers) worker.join();
  for (const std::vector<Status>* errors : {&read_errors, &encode_errors}) {
    for (const Status& error : *errors) {
      if (!error.ok()) return error;
    }
  }
  return Status::success();
}

// How the glTF output of `args` is written.
io::GltfWriteOptions gltfOutputOf(const ResampleArguments& args, io::Format format) {
  return gltfWriteOptions({args.output, format, nullptr, {}, args.embed, args.quantize, args.compress});
}

// The command line, checked before anything is read.
struct ResampleRequest {
  ResampleOptions options;
  std::vector<double> explicit_times;  // --times
  bool in_place = false;               // neither --fps nor --times: each track keeps its own times
  io::Format output_format;
  RotationChoice rotation;
};

Result<ResampleRequest> parseRequest(const ResampleArguments& args) {
  const auto usage = [](const std::string& message) { return Status{Code::kUsage, "", message}; };
  ResampleRequest request;
  request.in_place = args.fps == 0 && args.times.empty();
  if (request.in_place && args.tolerance_deg <= 0 && args.tolerance_distance <= 0) {
    return usage("resample needs --fps N, --times T0,T1,... or, to reduce keys in place, --tolerance DEG or --tolerance-distance D");
  }
  if (args.shell >= 0 && args.tolerance_distance <= 0) return usage("--shell is for --tolerance-distance");
  if (args.report == "-" && args.output == "-") return usage("--report - and -o - cannot both use standard output");
  Result<std::optional<Interpolation>> method = parseMethod(args.method);
  if (!method.ok()) return method.status();
  request.options.method = method.value();
  if (args.tolerance_deg > 0) request.options.tolerance_rad = args.tolerance_deg * kPi / 180.0;
  request.options.measure = !args.report.empty();
  if (!args.times.empty()) {
    Result<std::vector<double>> parsed = parseTimeList(args.times, "--times");
    if (!parsed.ok()) return parsed.status();
    request.explicit_times = std::move(parsed).value();
  }
  Result<io::Format> output_format = io::resolveOutputFormat(args.output, args.to, "--to");
  if (!output_format.ok()) return output_format.status();
  request.output_format = output_format.value();
  request.options.float32_times = request.output_format != io::Format::kJson;
  if (!args.into.empty() && !request.options.float32_times) return usage("--into writes a glTF asset; give a .gltf or .glb output");
  if ((args.quantize || args.compress) && !request.options.float32_times) {
    return usage(std::string(args.compress ? "--compress" : "--quantize") + " is for glTF output; JSON keeps every number");
  }
  if (args.output_interpolation != "linear" && args.output_interpolation != "cubicspline") {
    return usage("--output-interpolation " + args.output_interpolation + ": use linear or cubicspline");
  }
  request.options.cubic_spline = args.output_interpolation == "cubicspline";
  request.options.storage = io::rotationStorage(gltfOutputOf(args, request.output_format));
  request.options.vector_storage = io::vectorStorage(gltfOutputOf(args, request.output_format));
  Result<RotationChoice> choice = parseRotationOptions(args.rotation, args.order, args.frame, args.unit);
  if (!choice.ok()) return choice.status();
  request.rotation = std::move(choice).value();
  if (request.options.float32_times && request.rotation.format && request.rotation.format->representation != Representation::kQuaternion) {
    return usage("glTF stores quaternions; --rotation " + args.rotation + " is for JSON output");
  }
  const bool json_quaternions = request.rotation.format && request.rotation.format->representation == Representation::kQuaternion;
  if (request.options.cubic_spline && !request.options.float32_times && !json_quaternions) {
    return usage("--output-interpolation cubicspline with JSON output needs --rotation quaternion: its tangents are quaternions");
  }
  return request;
}

// glTF output: the grids rounded to float32, as a player will see them, and encoded once.
Result<std::map<std::string, io::SharedGltfTimes>> float32Grids(std::map<std::string, std::vector<double>>& grids, bool uniform,
                                                                const std::map<std::string, std::string>& names) {
  std::map<std::string, io::SharedGltfTimes> shared;
  for (auto& [key, grid] : grids) {
    roundToFloat32(grid);
    // A uniform grid ends on the last key's time, as uniformGrid merges a grid point closer
    // than kGridMergeSeconds into it; one that float32 rounds onto it is merged the same way
    // (float32 keys at the grid's own rate put the last two within a float32 step).
    if (uniform && grid.size() >= 2 && grid[grid.size() - 2] == grid.back()) grid.erase(grid.end() - 2);
    Result<std::shared_ptr<const std::vector<float>>> floats = io::encodeGltfTimes(grid, names.at(key));
    if (!floats.ok()) return floats.status();
    shared[key] = {grid, std::move(floats).value()};
  }
  return shared;
}

// The glTF writer for the resampled tracks: planned from them as they would be with one key a
// grid time, so that a big output is written while the channels are done.
// `work_options`: one for every track, or one for all.
std::unique_ptr<io::GltfStreamWriter> gltfWriter(const ResampleArguments& args, const ResampleRequest& request, const std::vector<ResampleOptions>& work_options,
                                                 LoadedInput& input, const Grids& grids, const std::map<std::string, io::SharedGltfTimes>& shared_times) {
  const io::GltfWriteOptions options = gltfOutputOf(args, request.output_format);
  const std::vector<Track>& tracks = input.clip.tracks;
  // --method source is written after the channels, as when writing ahead was first measured.
  if (request.options.method == Interpolation::kLinear) return std::make_unique<io::GltfStreamWriter>(std::move(input.asset), options, tracks.size());
  Clip shapes;
  std::vector<std::shared_ptr<const std::vector<float>>> times;
  for (size_t n = 0; n < tracks.size(); ++n) {
    shapes.tracks.push_back(resampledTrackWithoutKeys(tracks[n], work_options.size() == 1 ? work_options[0] : work_options[n]));
    times.push_back(shared_times.at(grids.key_of_track[n]).floats);
  }
  return std::make_unique<io::GltfStreamWriter>(std::move(input.asset), options, shapes, times);
}

// How close the refinement could put keys: kMinRefineSeconds, or for glTF output the spacing of
// float32 times at the end of the grid, where it is coarser (30 us at 400 s).
double closestKeys(const std::vector<double>& grid, bool float32) {
  if (!float32 || grid.empty()) return kMinRefineSeconds;
  const float end = static_cast<float>(std::fabs(grid.back()));
  return std::max(kMinRefineSeconds, static_cast<double>(std::nextafter(end, std::numeric_limits<float>::infinity()) - end));
}

// A tolerance the refinement could not meet fails the run, and nothing is written.
// `given`: --tolerance, which a track's tolerance below it was not (its --tolerance-distance share was).
Status checkTolerancesMet(const std::vector<Track>& tracks, const std::vector<ResampledTrack>& results, const ChannelWork& work,
                          std::optional<double> given) {
  for (size_t n = 0; n < tracks.size(); ++n) {
    if (results[n].report.unmet_distance > 0) {
      return {Code::kUnmet, channelName(tracks[n]),
              "its share of --tolerance-distance, " + formatNumberShort(*work.of(n).tolerance_distance) + ", cannot be met: the error reaches " +
                  formatNumberShort(results[n].report.unmet_distance)};
    }
    const double tolerance = work.of(n).tolerance_rad.value_or(0);
    if (results[n].report.unmet_error_rad > 0) {
      const bool share = !given || tolerance < *given;
      const double closest = closestKeys(work.grids.of(n), work.of(n).float32_times);
      return {Code::kUnmet, channelName(tracks[n]),
              (share ? "its share of --tolerance-distance, " + formatNumberShort(tolerance * 180 / kPi) + " deg," : "the tolerance of " + formatNumberShort(tolerance * 180 / kPi) + " deg") +
                  " cannot be met: the error reaches " + formatNumberShort(results[n].report.unmet_error_rad * 180 / kPi) + " deg with keys " +
                  formatNumberShort(closest * 1e6) + " us apart" +
                  (closest > kMinRefineSeconds ? " (float32 times are no closer at " + formatNumberShort(work.grids.of(n).back()) + " s)" : "")};
    }
  }
  return Status::success();
}

// --tolerance-distance: the plan, and each track's options with its share (a rotation's
// within --tolerance too).
Result<WorldPlan> worldPlan(const ResampleArguments& args, const LoadedInput& input, bool deferred, std::vector<ResampleOptions>& options) {
  const std::vector<Track>& tracks = input.clip.tracks;
  std::vector<std::string> animations;
  for (const Track& t : tracks) animations.push_back(animationKey(t));
  const std::optional<double> shell = args.shell >= 0 ? std::optional<double>(args.shell) : std::nullopt;
  Result<WorldPlan> plan = planWorldTolerance(input, deferred, animations, args.tolerance_distance, shell, options.front().storage);
  if (!plan.ok()) return plan;
  const ResampleOptions shared = options.front();
  options.assign(tracks.size(), shared);
  for (size_t n = 0; n < tracks.size(); ++n) {
    const std::optional<double> share = plan.value().tolerances[n];
    if (!share) continue;
    if (tracks[n].path == Path::kRotation) {
      options[n].tolerance_rad = std::min(shared.tolerance_rad.value_or(*share), *share);
    } else {
      options[n].tolerance_distance = *share;
    }
  }
  return plan;
}

// The world error the channels' errors bound: each rotation's measured error (or, unmeasured,
// its tolerance, which the resampling kept), each translation's and scale's measured distance.
// Errors: kUnmet when it exceeds the distance.
Result<WorldErrors> worldErrorsMet(const WorldPlan& plan, const ChannelWork& work, const std::vector<ResampledTrack>& results, double distance) {
  std::vector<double> errors(results.size(), 0.0);
  for (size_t n = 0; n < results.size(); ++n) {
    const ResampleOptions& options = work.of(n);
    const ResampleReport& report = results[n].report;
    const bool rotation = results[n].track.path == Path::kRotation;
    errors[n] = rotation ? (options.measure ? report.max_error_rad : options.tolerance_rad.value_or(kPi)) : report.max_distance;
  }
  WorldErrors world = worldErrors(plan, errors);
  if (world.worst > distance) {
    return Status{Code::kUnmet, "", "--tolerance-distance " + formatNumberShort(distance) + " cannot be met: " + world.worst_node + " may stray by " +
                                        formatNumberShort(world.worst)};
  }
  return world;
}

// Reads the input (with --into, merged into the asset) and refuses a path written that is read.
// On an error, prints it and returns its exit code; else 0, with `out` set.
int loadResampleInput(const ResampleArguments& args, const ResampleRequest& request, const CommonOptions& common, std::optional<LoadedInput>& out) {
  const std::string input_name = displayName(args.input);
  // glTF keys are read channel by channel later, so that all of them are never decoded at once.
  // --into reads the asset's channels at once, beside the input's tracks.
  const LoadOptions load{args.from, args.allow_outside_paths, args.scale, args.strict, args.into.empty(), args.keep_axes};
  Result<LoadedInput> loaded = loadInput(args.input, load);
  if (!loaded.ok()) return reportError(loaded.status().code == Code::kUsage ? "" : input_name, loaded.status());
  for (const std::string& warning : loaded.value().warnings) reportWarning(common, input_name, warning);
  for (const std::string& note : loaded.value().notes) reportNote(common, note);
  if (request.output_format == io::Format::kJson) warnAboutPassThrough(common, input_name, loaded.value());
  std::vector<io::NamedPath> reads, writes;
  addReads(reads, args.input, loaded.value(), "the input");
  if (!args.into.empty()) {
    loaded = mergeInto(std::move(loaded).value(), args.into, load, common);
    if (!loaded.ok()) return reportError(loaded.status().code == Code::kUsage ? "" : args.into, loaded.status());
    addReads(reads, args.into, loaded.value(), "the --into asset");
  }
  addWrites(writes, args.output, request.output_format, args.embed, "-o", &reads);
  if (!args.report.empty()) addWrites(writes, args.report, io::Format::kJson, false, "--report", nullptr);
  if (Status aliased = io::checkNothingWrittenIsRead(reads, writes); !aliased.ok()) return reportError("", aliased);
  out = std::move(loaded).value();
  return 0;
}

// -v: what the glTF writer saved and when it wrote.
void reportWriting(const ResampleArguments& args, const CommonOptions& common, const io::GltfStreamWriter& writer, io::GltfStreamWriter::Written written) {
  if (args.compress) {
    const auto [from, to] = writer.compressed();
    reportVerbose(common, args.output + ": animation data compressed from " + std::to_string(from) + " to " + std::to_string(to) + " bytes (" +
                              formatNumberShort(std::round(from > 0 ? 1000.0 * static_cast<double>(to) / static_cast<double>(from) : 1000.0) / 10) + "%)");
  }
  if (written == io::GltfStreamWriter::Written::kWhileTheChannelsCame) {
    reportVerbose(common, args.output + ": written while the channels were resampled");
  } else if (written == io::GltfStreamWriter::Written::kAfterItsJsonOutgrewItsReserve) {
    reportVerbose(common, args.output + ": its JSON outgrew the room planned for it: written after the channels");
  }
}

// -v with CUBICSPLINE output: a key stores three values, so where the fit keeps more than a
// third of the keys it chose from (which LINEAR playback of all of them already meets), LINEAR
// would likely store less: noisy motion (120 Hz mocap) and chains of arcs pay least. Quantized,
// LINEAR's keys take 16 bits a component against CUBICSPLINE's 32: a sixth.
void adviseOnCubicSpline(const CommonOptions& common, const std::string& input_name, const std::vector<ResampledTrack>& results, bool quantized) {
  size_t kept = 0, candidates = 0;
  for (const ResampledTrack& r : results) kept += r.report.candidate_keys > 0 ? r.report.keys_out : 0, candidates += r.report.candidate_keys;
  if (candidates == 0) return;
  const double share = static_cast<double>(kept) / static_cast<double>(candidates);
  reportVerbose(common, input_name + ": CUBICSPLINE keeps " + std::to_string(kept) + " rotation keys of " + std::to_string(candidates) + " (" +
                            formatNumberShort(std::round(share * 1000) / 10) + "%)" +
                            (share > (quantized ? 1.0 / 6 : 1.0 / 3) ? "; a key stores three values" + std::string(quantized ? " in float32" : "") +
                                                                            ", so LINEAR likely stores less here: compare --output-interpolation linear"
                                                                      : ""));
}

}  // namespace

void setupResample(CLI::App& app, ResampleArguments& options) {
  CLI::App* resample = app.add_subcommand(
      "resample",
      "Resample every channel onto a grid of times, optionally reducing keys within a tolerance; without\n"
      "a grid, reduce each channel's own keys in place.");
  setExamples(*resample,
              {"rotkey resample mocap.glb -o clip.glb --fps 30 --method bezier --tolerance 0.1 --report -",
               "rotkey resample walk.glb -o small.glb --tolerance 0.05 --compress",
               "rotkey resample walk.glb -o small.glb --tolerance-distance 0.002"},
              std::string(kReadsFormats) + "; writes JSON, .gltf and .glb.");
  resample->add_option("input", options.input, "Input file (.json, .gltf, .glb, .bvh, .fbx), or - for standard input")->required();
  resample->add_option("-o,--output", options.output, "Output file (.json, .gltf, .glb), or - for standard output")->required();
  resample->add_option("--from", options.from, "Input format when reading standard input: json, gltf, glb, bvh, fbx");
  resample->add_option("--to", options.to, "Output format when writing standard output: json, gltf, glb");
  auto* fps = resample->add_option("--fps", options.fps,
                                   "Grid rate: t_k = t_first + k / fps, through the last key (without --fps or --times: each channel's own key times)")
                  ->check(positiveNumber());
  auto* times = resample->add_option("--times", options.times, "Explicit grid: T0,T1,... (seconds, increasing)");
  fps->excludes(times);
  resample->add_option("--method", options.method,
                       "How to fill between input keys: step, slerp, nlerp, bezier, squad, source "
                       "(default: what the input means)");
  resample->add_option("--tolerance", options.tolerance_deg,
                       "Remove keys while glTF playback stays within this many degrees of the curve")
      ->check(positiveNumber());
  resample->add_option("--tolerance-distance", options.tolerance_distance,
                       "Remove keys while every node, and every point within --shell of it, stays within this distance (scene units) of "
                       "where the input puts it; translations and scales included")
      ->check(positiveNumber());
  resample->add_option("--shell", options.shell,
                       "With --tolerance-distance: the radius of the points around each node that count (default: each node's longest child offset)")
      ->check(CLI::NonNegativeNumber);
  resample->add_option("--into", options.into, "JSON input: apply the tracks to the nodes of this .gltf/.glb, matched by name (its hierarchy bounds "
                                               "--tolerance-distance)");
  resample->add_option("--report", options.report, "Write the per-channel error report (JSON) to FILE, or - for standard output");
  resample->add_option("--rotation", options.rotation, "JSON output representation (as in convert)");
  resample->add_option("--order", options.order, "Axis order for --rotation euler/fixed");
  resample->add_option("--frame", options.frame, "intrinsic or extrinsic, with --rotation euler");
  resample->add_option("--unit", options.unit, "Angle unit of JSON output: deg or rad");
  resample->add_option("--threads", options.threads, "Channels resampled in parallel (default: one per core; output is the same for any)")
      ->check(CLI::PositiveNumber);
  resample->add_option("--output-interpolation", options.output_interpolation,
                       "glTF sampler to write: linear, or cubicspline (keys with tangents, fitted within the tolerances; step stays step)");
  resample->add_flag("--embed", options.embed, "For .gltf output: buffers as data: URIs instead of a .bin file");
  resample->add_flag("--quantize", options.quantize,
                     "glTF output: rotations (and weights in [-1, 1]) as normalised 16-bit integers; --tolerance and the report include the rounding");
  resample->add_flag("--compress", options.compress, "glTF output: animation data compressed with EXT_meshopt_compression (implies --quantize)");
  resample->add_option("--scale", options.scale, "BVH and FBX input: multiply lengths by this (BVH has no units, default 1; FBX default: its unit in metres, so centimetres × 0.01)")
      ->check(positiveNumber());
  resample->add_flag("--keep-axes", options.keep_axes, "FBX input: keep the file's axes (default: turned to glTF's +Y up at the root nodes)");
  resample->add_flag("--strict", options.strict, "BVH input: refuse a Frames: count that disagrees with the frame lines");
  resample->add_flag("--allow-outside-paths", options.allow_outside_paths, "Read buffers outside the input's folder");
}

int runResample(const ResampleArguments& args, const CommonOptions& common) {
  Result<ResampleRequest> parsed = parseRequest(args);
  if (!parsed.ok()) return reportError("", parsed.status());
  const ResampleRequest& request = parsed.value();
  const bool json_output = request.output_format == io::Format::kJson;

  Status spared = io::checkStandardOutputIsNotAnInput({args.input}, {args.output, args.report});
  if (!spared.ok()) return reportError("", spared);
  const std::string input_name = displayName(args.input);
  std::optional<LoadedInput> loaded;
  if (const int code = loadResampleInput(args, request, common, loaded); code != 0) return code;
  LoadedInput& input = *loaded;

  std::map<std::string, std::string> names;  // for messages
  const bool deferred = (input.format == io::Format::kGltf || input.format == io::Format::kGlb) && args.into.empty();
  std::vector<ResampleOptions> options{request.options};
  std::optional<WorldPlan> world_plan;
  if (args.tolerance_distance > 0) {
    Result<WorldPlan> planned = worldPlan(args, input, deferred, options);
    if (!planned.ok()) return reportError(planned.status().code == Code::kUsage ? "" : input_name, planned.status());
    world_plan = std::move(planned).value();
    reportVerbose(common, input_name + ": --tolerance-distance: " + world_plan->shell_note);
  }
  Result<Grids> made = animationGrids(input, deferred, args.fps, request.explicit_times, request.in_place, &names);
  if (!made.ok()) return reportError(input_name, made.status());
  Grids& grids = made.value();
  std::map<std::string, io::SharedGltfTimes> shared_times;
  std::unique_ptr<io::GltfStreamWriter> writer;
  const io::GltfAsset* asset = input.asset.get();  // the writer holds it from here on
  if (!json_output) {
    const bool uniform = !request.in_place && request.explicit_times.empty();
    Result<std::map<std::string, io::SharedGltfTimes>> encoded = float32Grids(grids.by_key, uniform, names);
    if (!encoded.ok()) return reportError(input_name, encoded.status());
    shared_times = std::move(encoded).value();
    writer = gltfWriter(args, request, options, input, grids, shared_times);
  }

  // Channels are independent: workers take them in turn, results land by index, so the output
  // does not depend on the number of threads.
  std::vector<Track>& tracks = input.clip.tracks;
  std::vector<ResampledTrack> results(tracks.size());
  const size_t threads = std::min<size_t>(tracks.size(), args.threads > 0 ? static_cast<size_t>(args.threads)
                                                                           : std::max(1u, std::thread::hardware_concurrency()));
  const ChannelWork work{asset, deferred, grids, options, shared_times, writer.get()};
  if (Status failed = resampleChannels(work, threads, tracks, results); !failed.ok()) return reportError(input_name, failed);
  if (Status met = checkTolerancesMet(tracks, results, work, request.options.tolerance_rad); !met.ok()) return reportError(input_name, met);
  std::optional<WorldErrors> world;
  if (world_plan) {
    Result<WorldErrors> bounded = worldErrorsMet(*world_plan, work, results, args.tolerance_distance);
    if (!bounded.ok()) return reportError(input_name, bounded.status());
    world = std::move(bounded).value();
    reportVerbose(common, input_name + ": the node that may stray most is " + world->worst_node + ", by at most " + formatNumberShort(world->worst) +
                              " (--tolerance-distance " + formatNumberShort(args.tolerance_distance) + ")");
  }

  if (request.options.cubic_spline) adviseOnCubicSpline(common, input_name, results, args.quantize || args.compress);

  Clip output;
  std::vector<ChannelReport> reports;
  for (size_t n = 0; n < tracks.size(); ++n) {
    const Track& track = tracks[n];
    ResampledTrack& resampled = results[n];
    for (const std::string& warning : resampled.report.warnings) reportWarning(common, input_name, channelName(track) + ": " + warning);
    for (const std::string& note : resampled.report.notes) reportNote(common, input_name + ": " + channelName(track) + ": " + note);
    if (!json_output) {
      output.tracks.push_back(std::move(resampled.track));  // keys given to the writer
    } else {
      const RotationFormat format = request.rotation.format.value_or(track.format);
      ExpressedTrack expressed = expressTrack(resampled.track, format, OutputKind::kKeyframes, 1e-6);
      warnAboutGimbalLock(common, input_name, channelName(track), expressed);
      output.tracks.push_back(std::move(expressed.track));
    }
    reports.push_back({&track, std::move(resampled.report), world ? std::optional<double>(world->of_track[n]) : std::nullopt});
  }

  // The report is written with the output, so that on any error neither is.
  std::vector<io::OutputFile> report;
  if (!args.report.empty()) report.push_back({args.report, reportJson(reports, world ? std::optional<double>(world->worst) : std::nullopt)});
  if (json_output) {
    Result<std::vector<io::OutputFile>> files = clipFiles(output, {args.output, request.output_format, nullptr, request.rotation.json}, nullptr);
    if (!files.ok()) return reportError(input_name, files.status());
    files.value().insert(files.value().end(), report.begin(), report.end());
    Status written = io::writeOutputs(files.value());
    return written.ok() ? 0 : reportError("", written);
  }
  Warnings warnings;
  Result<io::GltfStreamWriter::Written> written = writer->finish(output, report, &warnings);
  for (const std::string& warning : warnings) reportWarning(common, args.output, warning);
  if (!written.ok()) return reportError(written.status().code == Code::kOutputFailed ? "" : input_name, written.status());
  reportWriting(args, common, *writer, written.value());
  return 0;
}

}  // namespace rotkey::cli
