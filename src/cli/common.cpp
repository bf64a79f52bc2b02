#include "common.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <cstdlib>
#include <iostream>
#include <limits>

#include "rotkey/io/bvh.hpp"
#include "rotkey/io/fbx.hpp"
#include "rotkey/io/json.hpp"
#include "rotkey/number_format.hpp"

namespace rotkey::cli {

void setExamples(CLI::App& sub, const std::vector<std::string>& examples, const std::string& formats) {
  std::string text = "Examples:\n";
  for (const std::string& example : examples) text += "  " + example + "\n";
  sub.footer(text + formats);
}

std::string displayName(const std::string& path) { return path == "-" ? "standard input" : path; }

int reportError(const std::string& file, const Status& status) {
  std::string line = "rotkey: error: ";
  if (!file.empty()) line += file + ": ";
  if (!status.where.empty()) line += status.where + ": ";
  line += status.message;
  std::cerr << line << '\n';
  return static_cast<int>(status.code);
}

void reportWarning(const CommonOptions& common, const std::string& file, const std::string& what) {
  if (common.quiet) return;
  std::cerr << "rotkey: warning: " << (file.empty() ? "" : file + ": ") << what << '\n';
}

void reportNote(const CommonOptions& common, const std::string& what) {
  if (common.verbose && !common.quiet) std::cerr << "rotkey: note: " << what << '\n';
}

void warnAboutGimbalLock(const CommonOptions& common, const std::string& file, const std::string& track_name, const ExpressedTrack& expressed) {
  constexpr double kGimbalWarningRad = kPi / 180.0;
  if (expressed.min_gimbal_distance_rad >= kGimbalWarningRad) return;
  reportWarning(common, file, track_name + ": a key is " + formatNumberShort(expressed.min_gimbal_distance_rad * 180 / kPi) + " deg from gimbal lock in this Euler order");
}

void reportVerbose(const CommonOptions& common, const std::string& what) {
  if (common.verbose && !common.quiet) std::cerr << "rotkey: " << what << '\n';
}

namespace {

// ROTKEY_MAX_BUFFER_MIB: the glTF buffer limit, for build servers that trust bigger assets (an
// environment variable, so that batch's workers and wrapper scripts carry it without flags).
Result<size_t> maxBufferBytes() {
  const char* text = std::getenv("ROTKEY_MAX_BUFFER_MIB");
  if (text == nullptr || *text == '\0') return io::kDefaultMaxBufferBytes;
  char* end = nullptr;
  errno = 0;
  const unsigned long long mib = std::strtoull(text, &end, 10);
  if (*end != '\0' || errno != 0 || mib == 0 || mib > (std::numeric_limits<size_t>::max() >> 20) || text[0] == '-') {
    return Status{Code::kUsage, "", std::string("ROTKEY_MAX_BUFFER_MIB=") + text + ": must be a whole number of MiB, at least 1"};
  }
  return static_cast<size_t>(mib) << 20;
}

}  // namespace

Result<LoadedInput> loadInput(const std::string& path, const LoadOptions& options) {
  Result<io::Format> format = io::resolveFormat(path, options.from, "--from");
  if (!format.ok()) return format.status();
  LoadedInput input{format.value(), {}, nullptr, {}, {}, {}};
  if (format.value() == io::Format::kGltf || format.value() == io::Format::kGlb) {
    Result<size_t> max_buffer_bytes = maxBufferBytes();
    if (!max_buffer_bytes.ok()) return max_buffer_bytes.status();
    Result<io::SharedBytes> bytes = io::readInputShared(path);
    if (!bytes.ok()) return bytes.status();
    // The bytes say which of the two it is, whatever the name: a GLB begins with "glTF", glTF
    // JSON with '{' (after white space); anything else is taken as the name says.
    const io::SharedBytes& data = bytes.value();
    size_t first = 0;
    while (first < data.size() && std::isspace(data.data()[first])) ++first;
    const bool glb = (data.size() >= 4 && std::memcmp(data.data(), "glTF", 4) == 0) ||
                     (format.value() == io::Format::kGlb && (first == data.size() || data.data()[first] != '{'));
    input.format = glb ? io::Format::kGlb : io::Format::kGltf;
    io::GltfReadOptions read{path, glb, options.allow_outside_paths, options.defer_gltf_values, max_buffer_bytes.value()};
    Result<io::GltfInput> gltf = io::readGltf(std::move(bytes).value(), read);
    if (!gltf.ok()) return gltf.status();
    input.clip = std::move(gltf.value().clip);
    input.asset = std::move(gltf.value().asset);
    input.warnings = std::move(gltf.value().warnings);
    input.time_spans = std::move(gltf.value().time_spans);
    return input;
  }
  Result<std::string> bytes = io::readInput(path);
  if (!bytes.ok()) return bytes.status();
  switch (format.value()) {
    case io::Format::kJson: {
      if (bytes.value().compare(0, 4, "glTF") == 0) {
        return Status{Code::kInvalidInput, "", "this is a GLB, not keyframe JSON: name it .glb or pass --from glb"};
      }
      Result<Clip> clip = io::readKeyframesJson(bytes.value(), &input.warnings);
      if (!clip.ok()) return clip.status();
      input.clip = std::move(clip).value();
      return input;
    }
    case io::Format::kGltf:
    case io::Format::kGlb: break;  // above
    case io::Format::kBvh: {
      Result<io::BvhClip> clip = io::readBvh(bytes.value(), {options.strict}, &input.warnings);
      if (!clip.ok()) return clip.status();
      input.clip = io::tracksFromBvh(clip.value(), options.scale.value_or(1.0));
      input.asset = io::bvhSkeleton(clip.value(), options.scale.value_or(1.0));
      return input;
    }
    case io::Format::kFbx: {
      Result<io::FbxScene> scene = io::readFbx(bytes.value(), &input.warnings);
      if (!scene.ok()) return scene.status();
      Result<io::FbxInput> fbx = io::tracksFromFbx(scene.value(), {options.scale, options.keep_axes}, &input.warnings);
      if (!fbx.ok()) return fbx.status();
      input.clip = std::move(fbx.value().clip);
      input.asset = std::move(fbx.value().asset);
      input.notes = std::move(fbx.value().notes);
      return input;
    }
  }
  return Status{Code::kInvalidInput, "", "unknown format"};
}

void warnAboutPassThrough(const CommonOptions& common, const std::string& file, const LoadedInput& input) {
  if (input.asset == nullptr) return;
  const std::vector<io::PassThroughChannel> channels = io::passThroughChannels(*input.asset);
  if (channels.empty()) return;
  const io::PassThroughChannel& first = channels.front();
  reportWarning(common, file,
                "JSON output leaves out " + std::to_string(channels.size()) + (channels.size() == 1 ? " channel that animates" : " channels that animate") +
                    " no node's rotation, translation, scale or weights (the first: animations[" + std::to_string(first.animation) +
                    "].channels[" + std::to_string(first.channel) + "], " + first.target + "); glTF output keeps them");
}

void addReads(std::vector<io::NamedPath>& reads, const std::string& path, const LoadedInput& input, const std::string& role) {
  const std::string owner = role + " " + displayName(path);
  reads.push_back({path, owner, owner});
  if (input.asset != nullptr && (input.format == io::Format::kGltf || input.format == io::Format::kGlb)) {
    for (io::NamedPath& file : io::externalFiles(*input.asset, owner)) reads.push_back(std::move(file));
  }
}

void addWrites(std::vector<io::NamedPath>& writes, const std::string& path, io::Format format, bool embed,
               const std::string& role, const std::vector<io::NamedPath>* replaceable) {
  std::string in_place;
  for (size_t n = 0; replaceable != nullptr && n < replaceable->size() && path != "-"; ++n) {
    const io::NamedPath& read = (*replaceable)[n];
    const bool an_input = read.what == read.in_place_of;  // not one of its buffers
    if (an_input && io::sameFile({path, ""}, true, read, false)) in_place = read.in_place_of;
  }
  writes.push_back({path, role + " " + path, in_place});
  if (format == io::Format::kGltf && !embed && path != "-") writes.push_back({io::gltfBinPath(path), "the buffer of " + role + " " + path, in_place});
}

}  // namespace rotkey::cli
