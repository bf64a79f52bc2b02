#include "resample.hpp"

#include <algorithm>
#include <atomic>
#include <map>
#include <thread>

#include "number_list.hpp"
#include "output.hpp"
#include "report.hpp"
#include "rotkey/number_format.hpp"
#include "rotation_options.hpp"
#include "rotkey/express.hpp"
#include "rotkey/resample.hpp"
#include "validators.hpp"
#include "write_ahead.hpp"

namespace rotkey::cli {
namespace {

Result<Method> parseMethod(const std::string& name) {
  static const std::map<std::string, Method> kByName = {
      {"", Method::kOwn},           {"step", Method::kStep},   {"slerp", Method::kSlerp},
      {"nlerp", Method::kNlerp},    {"bezier", Method::kBezier}, {"squad", Method::kSquad},
      {"source", Method::kSource}};
  auto it = kByName.find(name);
  if (it == kByName.end()) return Status{Code::kUsage, "", "--method " + name + ": use step, slerp, nlerp, bezier, squad or source"};
  return it->second;
}

// Tracks of one animation share one grid, from the earliest first key to the latest last key,
// so they share one input accessor and the clip keeps its exact duration.
std::string animationKey(const Track& t) {
  return t.source_animation >= 0 ? "#" + std::to_string(t.source_animation) : "name:" + t.animation;
}

// The grid of each animation (by animationKey): explicit_times, or every 1/fps from the first
// key of any of its channels through the last; names[key] says "the clip" or "animation X" for
// messages. Errors: kUnmet for a grid of more than kMaxGridTimes times.
Result<std::map<std::string, std::vector<double>>> animationGrids(const LoadedInput& input, double fps, const std::vector<double>& explicit_times,
                                                                  std::map<std::string, std::string>* names) {
  std::map<std::string, std::pair<double, double>> spans;
  const bool deferred = input.format == io::Format::kGltf || input.format == io::Format::kGlb;
  for (size_t n = 0; n < input.clip.tracks.size(); ++n) {
    const Track& t = input.clip.tracks[n];
    names->emplace(animationKey(t), t.animation.empty() ? std::string("the clip") : "animation \"" + t.animation + "\"");
    const std::pair<double, double> span = deferred ? input.time_spans[n] : std::make_pair(t.times.front(), t.times.back());
    auto [it, inserted] = spans.emplace(animationKey(t), span);
    if (!inserted) {
      it->second.first = std::min(it->second.first, span.first);
      it->second.second = std::max(it->second.second, span.second);
    }
  }
  std::map<std::string, std::vector<double>> grids;
  for (const auto& [key, span] : spans) {
    const double size = explicit_times.empty() ? uniformGridSize(span.first, span.second, fps) : 0;
    if (size > kMaxGridTimes) {
      return Status{Code::kUnmet, "", (*names)[key] + " from " + formatNumberShort(span.first) + " to " + formatNumberShort(span.second) + " s at " +
                                          formatNumberShort(fps) + " fps is " + formatNumberShort(size) + " times, more than the " +
                                          std::to_string(static_cast<size_t>(kMaxGridTimes)) + " rotkey samples (lower --fps)"};
    }
    grids[key] = explicit_times.empty() ? uniformGrid(span.first, span.second, fps) : explicit_times;
  }
  return grids;
}

// A channel in messages: "\"Hips\" rotation", or "node 3 rotation" for an unnamed node.
std::string channelName(const Track& track) {
  return (track.target.empty() ? "node " + std::to_string(track.node) : "\"" + track.target + "\"") + " " + pathName(track.path);
}

// What every channel's work shares (resampleChannels).
struct ChannelWork {
  const io::GltfAsset* asset;  // where deferred keys are read from
  bool deferred;               // glTF input: keys are read in the workers
  const std::map<std::string, std::vector<double>>& grids;
  const rotkey::ResampleOptions& options;
  const std::map<std::string, io::SharedGltfTimes>& shared_times;  // glTF output: the grids in float32
  WriteAhead* ahead;                  // the output written while the channels are done, or null
  const std::vector<size_t>* order;   // its channel order, with `ahead`
};

// Resamples every track on its animation's grid in `threads` workers: reads its keys where
// they are deferred, and for glTF output (`encoded` sized to the tracks) encodes them to
// float32 and drops the doubles, into `ahead` where there is one. Each track's keys are
// dropped once done, so input and output are not both held. Returns the first channel's
// error, whatever the threads did; results[n] holds track n's report (and keys, for JSON).
Status resampleChannels(const ChannelWork& work, size_t threads, std::vector<Track>& tracks, std::vector<ResampledTrack>& results,
                        std::vector<io::GltfKeys>& encoded) {
  std::vector<Status> read_errors(tracks.size(), Status::success());
  std::vector<Status> encode_errors(tracks.size(), Status::success());
  std::atomic<size_t> next{0};
  auto worker_loop = [&]() {
    for (size_t i = next++; i < tracks.size(); i = next++) {
      // In the order the output is written in, where it is written while they are done.
      const size_t n = work.ahead != nullptr ? (*work.order)[i] : i;
      Track& track = tracks[n];
      // Rotation keys are made sign-continuous as they are read, while they are in cache.
      std::optional<SignReport> continuous_signs;
      if (work.deferred) {
        read_errors[n] = io::readDeferredKeys(*work.asset, track, &continuous_signs);
        if (!read_errors[n].ok()) continue;
      }
      // Its rotations become the curve's keys; the rest of the track stays for what follows.
      results[n] = resampleTrack(std::move(track), work.grids.at(animationKey(track)), work.options, std::move(continuous_signs));
      if (!encoded.empty()) {
        Result<io::GltfKeys> keys = io::encodeGltfKeys(results[n].track, &work.shared_times.at(animationKey(track)));
        if (!keys.ok()) encode_errors[n] = keys.status();
        else if (work.ahead != nullptr) work.ahead->put(n, results[n].track, std::move(keys).value());
        else encoded[n] = std::move(keys).value();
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

}  // namespace

void setupResample(CLI::App& app, ResampleOptions& options) {
  CLI::App* resample = app.add_subcommand(
      "resample",
      "Resample every channel onto a grid of times, optionally reducing keys within a tolerance.\n"
      "Example: rotkey resample mocap.glb -o clip.glb --fps 30 --method bezier --tolerance 0.1 --report -");
  resample->add_option("input", options.input, "Input file (.json, .gltf, .glb, .bvh), or - for standard input")->required();
  resample->add_option("-o,--output", options.output, "Output file (.json, .gltf, .glb), or - for standard output")->required();
  resample->add_option("--from", options.from, "Input format when reading standard input: json, gltf, glb, bvh");
  resample->add_option("--to", options.to, "Output format when writing standard output: json, gltf, glb");
  auto* fps = resample->add_option("--fps", options.fps, "Grid rate: t_k = t_first + k / fps, through the last key")->check(positiveNumber());
  auto* times = resample->add_option("--times", options.times, "Explicit grid: T0,T1,... (seconds, increasing)");
  fps->excludes(times);
  resample->add_option("--method", options.method,
                       "How to fill between input keys: step, slerp, nlerp, bezier, squad, source "
                       "(default: what the input means)");
  resample->add_option("--tolerance", options.tolerance_deg,
                       "Remove keys while glTF playback stays within this many degrees of the curve")
      ->check(positiveNumber());
  resample->add_option("--report", options.report, "Write the per-channel error report (JSON) to FILE, or - for standard output");
  resample->add_option("--rotation", options.rotation, "JSON output representation (as in convert)");
  resample->add_option("--order", options.order, "Axis order for --rotation euler/fixed");
  resample->add_option("--frame", options.frame, "intrinsic or extrinsic, with --rotation euler");
  resample->add_option("--unit", options.unit, "Angle unit of JSON output: deg or rad");
  resample->add_option("--threads", options.threads, "Channels resampled in parallel (default: one per core; output is the same for any)")
      ->check(CLI::PositiveNumber);
  resample->add_flag("--embed", options.embed, "For .gltf output: buffers as data: URIs instead of a .bin file");
  resample->add_option("--scale", options.scale, "BVH input: multiply lengths by this (BVH has no units; 0.01 turns centimetres into metres; default 1)")
      ->check(positiveNumber());
  resample->add_flag("--strict", options.strict, "BVH input: refuse a Frames: count that disagrees with the frame lines");
  resample->add_flag("--allow-outside-paths", options.allow_outside_paths, "Read buffers outside the input's folder");
}

int runResample(const ResampleOptions& options, const CommonOptions& common) {
  const auto usage = [](const std::string& message) { return reportError("", {Code::kUsage, "", message}); };
  if (options.fps == 0 && options.times.empty()) return usage("resample needs --fps N or --times T0,T1,...");
  if (options.report == "-" && options.output == "-") return usage("--report - and -o - cannot both use standard output");
  Result<Method> method = parseMethod(options.method);
  if (!method.ok()) return reportError("", method.status());
  std::vector<double> explicit_times;
  if (!options.times.empty()) {
    Result<std::vector<double>> parsed = parseTimeList(options.times, "--times");
    if (!parsed.ok()) return reportError("", parsed.status());
    explicit_times = std::move(parsed).value();
  }
  Result<io::Format> output_format = io::resolveOutputFormat(options.output, options.to, "--to");
  if (!output_format.ok()) return reportError("", output_format.status());
  const bool json_output = output_format.value() == io::Format::kJson;
  Result<RotationChoice> choice = parseRotationOptions(options.rotation, options.order, options.frame, options.unit);
  if (!choice.ok()) return reportError("", choice.status());
  if (!json_output && choice.value().format && choice.value().format->representation != Representation::kQuaternion) {
    return usage("glTF stores quaternions; --rotation " + options.rotation + " is for JSON output");
  }

  Status spared = io::checkStandardOutputIsNotAnInput({options.input}, {options.output, options.report});
  if (!spared.ok()) return reportError("", spared);
  const std::string input_name = displayName(options.input);
  // glTF keys are read channel by channel below, so that all of them are never decoded at once.
  Result<LoadedInput> loaded = loadInput(options.input, {options.from, options.allow_outside_paths, options.scale, options.strict, true});
  if (!loaded.ok()) return reportError(loaded.status().code == Code::kUsage ? "" : input_name, loaded.status());
  for (const std::string& warning : loaded.value().warnings) reportWarning(common, input_name, warning);
  if (json_output) warnAboutPassThrough(common, input_name, loaded.value());
  LoadedInput& input = loaded.value();
  std::vector<io::NamedPath> reads, writes;
  addReads(reads, options.input, input, "the input");
  addWrites(writes, options.output, output_format.value(), options.embed, "-o", &reads);
  if (!options.report.empty()) addWrites(writes, options.report, io::Format::kJson, false, "--report", nullptr);
  if (Status aliased = io::checkNothingWrittenIsRead(reads, writes); !aliased.ok()) return reportError("", aliased);

  const bool deferred = input.format == io::Format::kGltf || input.format == io::Format::kGlb;
  std::map<std::string, std::string> names;  // for messages
  Result<std::map<std::string, std::vector<double>>> made = animationGrids(input, options.fps, explicit_times, &names);
  if (!made.ok()) return reportError(input_name, made.status());
  std::map<std::string, std::vector<double>>& grids = made.value();

  rotkey::ResampleOptions resample_options;
  resample_options.method = method.value();
  if (options.tolerance_deg > 0) resample_options.tolerance_rad = options.tolerance_deg * kPi / 180.0;
  resample_options.measure = !options.report.empty();
  const OutputKind kind = json_output ? OutputKind::kKeyframes : OutputKind::kGltf;
  resample_options.float32_times = kind == OutputKind::kGltf;
  if (resample_options.float32_times) {
    for (auto& [key, grid] : grids) {
      roundToFloat32(grid);
      // A uniform grid ends on the last key's time, as uniformGrid merges a grid point closer
      // than kGridMergeSeconds into it; one that float32 rounds onto it is merged the same way
      // (float32 keys at the grid's own rate put the last two within a float32 step).
      if (explicit_times.empty() && grid.size() >= 2 && grid[grid.size() - 2] == grid.back()) grid.erase(grid.end() - 2);
    }
  }
  // Channels are independent: workers take them in turn, results land by index, so the output
  // does not depend on the number of threads.
  std::vector<Track>& tracks = input.clip.tracks;
  std::vector<ResampledTrack> results(tracks.size());
  // glTF output: each channel is encoded to float32 where it is resampled, and its doubles
  // dropped, so that the output is never held in double precision all at once.
  std::vector<io::GltfKeys> encoded(kind == OutputKind::kGltf ? tracks.size() : 0);
  // Each grid in float32 once: the channels that keep it exactly share it, and one accessor.
  std::map<std::string, io::SharedGltfTimes> shared_times;
  if (!encoded.empty()) {
    for (const auto& [key, grid] : grids) {
      Result<std::shared_ptr<const std::vector<float>>> floats = io::encodeGltfTimes(grid, names[key]);
      if (!floats.ok()) return reportError(input_name, floats.status());
      shared_times[key] = {grid, std::move(floats).value()};
    }
  }
  // A big glTF file is written while the channels are resampled, each once those before it
  // are done (WriteAhead); a GLB's JSON, written last, gets a reserve planned from the channels
  // as they would be with grid times, one key each. Standard output gets the same reserve.
  std::optional<WriteAhead::Plan> plan;
  std::unique_ptr<WriteAhead> ahead;
  if (!encoded.empty() && method.value() != Method::kSource) {
    Clip shapes;
    std::vector<std::shared_ptr<const std::vector<float>>> times;
    for (const Track& track : tracks) {
      shapes.tracks.push_back(resampledShape(track, method.value()));
      times.push_back(shared_times.at(animationKey(track)).floats);
    }
    const OutputRequest request{options.output, output_format.value(), input.asset, choice.value().json, options.embed};
    plan = WriteAhead::plan(shapes, times, request);
    if (plan) ahead = WriteAhead::open(*plan, request);
  }
  const size_t threads = std::min<size_t>(tracks.size(), options.threads > 0 ? static_cast<size_t>(options.threads)
                                                                              : std::max(1u, std::thread::hardware_concurrency()));
  const ChannelWork work{input.asset.get(), deferred, grids, resample_options, shared_times, ahead.get(), plan ? &plan->order : nullptr};
  if (Status failed = resampleChannels(work, threads, tracks, results, encoded); !failed.ok()) return reportError(input_name, failed);

  // A tolerance the refinement could not meet fails the run, and nothing is written.
  for (size_t n = 0; n < tracks.size(); ++n) {
    if (results[n].report.unmet_error_rad > 0) {
      return reportError(input_name, {Code::kUnmet, channelName(tracks[n]),
                                      "the tolerance of " + formatNumberShort(options.tolerance_deg) + " deg cannot be met: the error reaches " +
                                          formatNumberShort(results[n].report.unmet_error_rad * 180 / kPi) + " deg with keys " +
                                          formatNumberShort(kMinRefineSeconds * 1e6) + " us apart"});
    }
  }
  Clip output;
  std::vector<ChannelReport> reports;
  for (size_t n = 0; n < tracks.size(); ++n) {
    const Track& track = tracks[n];
    ResampledTrack& resampled = results[n];
    for (const std::string& warning : resampled.report.warnings) reportWarning(common, input_name, channelName(track) + ": " + warning);
    for (const std::string& note : resampled.report.notes) reportNote(common, input_name + ": " + channelName(track) + ": " + note);
    if (kind == OutputKind::kGltf) {
      output.tracks.push_back(std::move(resampled.track));  // already sign-continuous quaternions
    } else {
      const RotationFormat format = choice.value().format.value_or(track.format);
      ExpressedTrack expressed = expressTrack(resampled.track, format, kind, 1e-6);
      warnAboutGimbalLock(common, input_name, channelName(track), expressed);
      output.tracks.push_back(std::move(expressed.track));
    }
    reports.push_back({&track, std::move(resampled.report)});
  }

  // The report is written with the output, so that on any error neither is.
  std::vector<io::OutputFile> report;
  if (!options.report.empty()) report.push_back({options.report, reportJson(reports)});
  const size_t glb_json_bytes = plan ? plan->glb_json_bytes : 0;
  if (ahead != nullptr) {
    // Laid out as written, unless a JSON outgrew its reserve: then the usual way, with the
    // values read back. The asset is shared, not handed over, so that the writer can take it twice.
    Warnings warnings = ahead->plannedWarnings();
    Result<std::vector<io::OutputFile>> files = ahead->plannedFiles();
    if (!ahead->asPlanned()) {
      warnings.clear();
      std::vector<std::optional<io::GltfPlace>> places;
      files = clipFiles(output, {options.output, output_format.value(), input.asset, choice.value().json, options.embed, glb_json_bytes},
                        &warnings, ahead->laterKeys(), &places);
    }
    if (!files.ok()) return reportError(input_name, files.status());
    Result<bool> committed = ahead->commit(files.value(), report);
    if (!committed.ok()) return reportError("", committed.status());
    if (committed.value()) {
      for (const std::string& warning : warnings) reportWarning(common, options.output, warning);
      reportVerbose(common, options.output + ": written while the channels were resampled");
      return 0;
    }
    reportVerbose(common, options.output + ": its JSON outgrew the room planned for it: written after the channels");
    Result<std::vector<io::GltfKeys>> taken = ahead->takeBack();
    if (!taken.ok()) return reportError("", taken.status());
    encoded = std::move(taken).value();
    ahead.reset();  // and its temporary
  }
  OutputRequest request{options.output, output_format.value(), json_output ? nullptr : std::move(input.asset),
                        choice.value().json, options.embed, glb_json_bytes};  // moved: the writer may release the input's buffers
  Warnings warnings;
  Result<std::vector<io::OutputFile>> files = clipFiles(output, std::move(request), &warnings, std::move(encoded));
  for (const std::string& warning : warnings) reportWarning(common, options.output, warning);
  if (!files.ok()) return reportError(input_name, files.status());
  files.value().insert(files.value().end(), report.begin(), report.end());
  Status written = io::writeOutputs(files.value());
  if (!written.ok()) return reportError("", written);
  return 0;
}

}  // namespace rotkey::cli
