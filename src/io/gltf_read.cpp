#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <fstream>
#include <limits>
#include <map>
#include <tiny_gltf.h>

#include "gltf_asset.hpp"
#include "gltf_meshopt.hpp"
#include "rotkey/io/glb.hpp"
#include "rotkey/io/gltf_hierarchy.hpp"
#include "json_text.hpp"
#include "rotkey/io/xyzw.hpp"
#include "rotkey/number_format.hpp"

namespace rotkey::io {
namespace {

// Whether a stored quaternion of this length is a rotation key: not zero, finite. Without a
// branch: the LINEAR reader counts these over a block.
inline bool isRotationLength(double length) { return (length > 1e-6) & (length <= std::numeric_limits<double>::max()); }

using json = nlohmann::ordered_json;

// What the file-system callbacks given to tinygltf may read: files of the input's folder (or
// anywhere, when allowed), at most max_bytes in total.
struct FileAccess {
  std::filesystem::path folder;
  bool allow_outside = false;
  size_t max_bytes = 0;
  size_t bytes_read = 0;
  std::string refused;
  // What tinygltf is given for a GLB's BIN chunk, as the file kGlbBinName (see readGltf).
  Bytes* glb_bin = nullptr;
  // External images, as tinygltf names them (folder/uri, normalised): rotkey passes them
  // through unread, so tinygltf is served a byte for each instead of the file. One outside
  // the folder is read only where the writer embeds it, if allowed then.
  std::set<std::string> images = {};
};

constexpr const char* kGlbBinName = "rotkey-glb-bin-chunk";

bool isGlbBin(const FileAccess& access, const std::string& path) {
  const std::string suffix = std::string("/") + kGlbBinName;
  return access.glb_bin != nullptr && (path == kGlbBinName || (path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0));
}

bool insideFolder(const FileAccess& access, const std::string& path) {
  if (access.allow_outside) return true;
  const std::filesystem::path relative = std::filesystem::path(path).lexically_normal().lexically_relative(access.folder.lexically_normal());
  return !relative.empty() && *relative.begin() != "..";
}

bool isImage(const FileAccess& access, const std::string& path) {
  return access.images.count(std::filesystem::path(path).lexically_normal().string()) > 0;
}

bool fileExists(const std::string& path, void* user) {
  auto* access = static_cast<FileAccess*>(user);
  if (isGlbBin(*access, path) || isImage(*access, path)) return true;
  struct stat info {};
  return insideFolder(*access, path) && ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

// tinygltf's own expands "~" and "$VAR" (wordexp) in URIs taken from the file; a URI is a
// file name and nothing more.
std::string expandNothing(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* access = static_cast<FileAccess*>(user);
  if (isGlbBin(*access, path)) {
    out->swap(*access->glb_bin);
    access->glb_bin = nullptr;  // served once, to the buffer it stands for
    return true;
  }
  if (isImage(*access, path)) {
    out->assign(1, 0);
    return true;
  }
  if (!insideFolder(*access, path)) {
    access->refused = path;
    if (err) *err += "refused to read " + path + " outside the input's folder\n";
    return false;
  }
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) {
    if (err) *err += "cannot open " + path + "\n";
    return false;
  }
  const std::streamoff size = file.tellg();
  if (size < 0 || static_cast<size_t>(size) > access->max_bytes - access->bytes_read) {
    if (err) *err += path + ": the files add up to more than the " + std::to_string(access->max_bytes >> 20) + " MiB rotkey reads\n";
    return false;
  }
  access->bytes_read += static_cast<size_t>(size);
  out->resize(static_cast<size_t>(size));
  file.seekg(0);
  file.read(reinterpret_cast<char*>(out->data()), size);
  return static_cast<bool>(file);
}

bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "rotkey does not let tinygltf write files\n";
  return false;
}

// Images pass through untouched: their bytes are never decoded.
bool keepImageUndecoded(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                        const unsigned char*, int, void*) {
  return true;
}

std::string firstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == ' ' || line.back() == '.')) line.pop_back();
  return line;
}

// tinygltf's first complaint, but for a channel without a node (KHR_animation_pointer's): it
// notes that in two lines, drops the channel from its model (which rotkey does not read
// animations from) and reads on, so what stopped it comes later.
std::string firstComplaint(const std::string& text) {
  static const std::string kNodeless =
      "'node' property is missing.\n`node` field is missing in animation.channels.target\n";
  std::string rest = text;
  for (size_t at = rest.find(kNodeless); at != std::string::npos; at = rest.find(kNodeless)) {
    rest.erase(at, kNodeless.size());
  }
  return firstLine(rest.empty() ? text : rest);
}

std::string at(const std::string& base, const char* key, size_t index) {
  return base + "." + key + "[" + std::to_string(index) + "]";
}

Interpolation interpolationFor(const std::string& name, Path path, bool* known) {
  *known = true;
  if (name == "STEP") return Interpolation::kStep;
  if (name == "CUBICSPLINE") return Interpolation::kCubicSpline;
  if (name != "LINEAR") *known = false;
  return path == Path::kRotation ? Interpolation::kSlerp : Interpolation::kLinear;
}

int morphTargetCount(const json& document, size_t node) {
  const json& n = document["nodes"][node];
  if (!n.contains("mesh") || !n["mesh"].is_number_unsigned()) return -1;
  const size_t mesh = n["mesh"].get<size_t>();
  if (!document.contains("meshes") || mesh >= document["meshes"].size()) return -1;
  const json& primitives = document["meshes"][mesh]["primitives"];
  if (primitives.empty()) return -1;
  return static_cast<int>(primitives[0].value("targets", json::array()).size());
}

class AnimationReader {
 public:
  AnimationReader(const GltfAsset& asset, Clip& clip, std::vector<GltfAsset::PassThrough>& pass_through, bool defer_values)
      : document_(asset.document), buffers_(asset.buffers), clip_(clip), pass_through_(pass_through), defer_values_(defer_values) {}

  // checkPropertyTypes gave every member read here the type the glTF schema gives it, and
  // made sure of the members it requires.
  Status read() {
    auto animations = document_.find("animations");
    if (animations == document_.end()) return Status::success();
    const size_t node_count = document_.contains("nodes") ? document_["nodes"].size() : 0;
    for (size_t a = 0; a < animations->size(); ++a) {
      const json& animation = (*animations)[a];
      const std::string where = "animations[" + std::to_string(a) + "]";
      const json& channels = animation["channels"];
      const json& samplers = animation["samplers"];
      std::string name = animation.value("name", "");
      if (name.empty() && animations->size() > 1) name = "animation " + std::to_string(a);
      std::map<std::pair<size_t, Path>, size_t> channel_of_target;  // the first channel of each
      for (size_t c = 0; c < channels.size(); ++c) {
        const json& channel = channels[c];
        const std::string channel_where = at(where, "channels", c);
        const json& sampler_index = channel["sampler"];
        if (!sampler_index.is_number_unsigned() || sampler_index.get<uint64_t>() >= samplers.size()) {
          return invalidInput(channel_where + ".sampler", "sampler " + sampler_index.dump() + " does not exist (the animation has " + std::to_string(samplers.size()) + ")");
        }
        const size_t s = sampler_index.get<size_t>();
        const json& target = channel["target"];
        const std::string path_name = target["path"].get<std::string>();
        Path path;
        if (path_name == "rotation") path = Path::kRotation;
        else if (path_name == "translation") path = Path::kTranslation;
        else if (path_name == "scale") path = Path::kScale;
        else if (path_name == "weights") path = Path::kWeights;
        else {
          pass_through_.push_back({static_cast<int>(a), static_cast<int>(c)});
          continue;
        }
        if (!target.contains("node")) {
          pass_through_.push_back({static_cast<int>(a), static_cast<int>(c)});
          continue;
        }
        if (!target["node"].is_number_unsigned() || target["node"].get<uint64_t>() >= node_count) {
          return invalidInput(channel_where + ".target.node", "node " + target["node"].dump() + " does not exist (the asset has " + std::to_string(node_count) + ")");
        }
        // Two channels of one animation animating one property would play as either: glTF
        // forbids it, and tracks could not tell them apart.
        const size_t node = target["node"].get<size_t>();
        if (auto [first, added] = channel_of_target.emplace(std::make_pair(node, path), c); !added) {
          return invalidInput(channel_where + ".target", "node " + std::to_string(node) + " " + path_name + " is the target of channels[" + std::to_string(first->second) +
                                                            "] already (glTF allows one channel a target in an animation)");
        }
        Track track;
        track.node = static_cast<int>(node);
        // A name that several nodes share cannot identify one: such tracks go by index.
        track.target = document_["nodes"][track.node].value("name", "");
        if (nameCount(track.target) != 1) track.target.clear();
        track.animation = name;
        track.path = path;
        track.source_animation = static_cast<int>(a);
        track.source_channel = static_cast<int>(c);
        Status status = readSampler(samplers[s], at(where, "samplers", s), track);
        if (!status.ok()) return status;
        clip_.tracks.push_back(std::move(track));
      }
    }
    return Status::success();
  }

 private:
  const json& document_;
  const std::vector<SharedBytes>& buffers_;
  Clip& clip_;
  std::vector<GltfAsset::PassThrough>& pass_through_;
  const bool defer_values_;

  size_t nameCount(const std::string& name) {
    if (name_counts_.empty()) {
      for (const json& node : document_["nodes"]) name_counts_[node.value("name", "")]++;
    }
    auto it = name_counts_.find(name);
    return name.empty() || it == name_counts_.end() ? 0 : it->second;
  }
  std::map<std::string, size_t> name_counts_;

  // Numbers per key of a channel's values: 4 for rotations, 3 for translation and scale, and
  // for weights the morph target count of the node's mesh (0 if it has none).
  size_t widthOf(const Track& track) const {
    if (track.path == Path::kRotation) return 4;
    if (track.path != Path::kWeights) return 3;
    return static_cast<size_t>(std::max(0, morphTargetCount(document_, static_cast<size_t>(track.node))));
  }

  Status readSampler(const json& sampler, const std::string& where, Track& track) {
    const std::string interpolation = sampler.value("interpolation", "LINEAR");
    bool known = false;
    track.interpolation = interpolationFor(interpolation, track.path, &known);
    if (!known) return invalidInput(where + ".interpolation", "unknown interpolation \"" + interpolation + "\" (glTF has LINEAR, STEP and CUBICSPLINE)");
    const bool cubic = track.interpolation == Interpolation::kCubicSpline;

    Result<AccessorValues> input = readAccessor(document_, buffers_, sampler.value("input", json()), where + ".input", "SCALAR", {kFloat});
    if (!input.ok()) return input.status();
    const AccessorValues& times = input.value();
    if (cubic && times.count < 2) return invalidInput(where, "CUBICSPLINE needs at least 2 keys");
    if (defer_values_) {
      double first = 0, last = 0;
      times.element(0, &first);
      times.element(times.count - 1, &last);
      times.doneWithElement(0);  // the workers read the rest later: until then, the pages needn't stay
      times.doneWithElement(times.count - 1);
      // Ends that cannot be right are reported now, by the check that names the first wrong time.
      if (!(std::isfinite(first) && first >= 0 && std::isfinite(last) && (times.count == 1 || last > first))) {
        Status read = readTimes(times, where, track);
        if (!read.ok()) return read;
        track.times.clear();
      }
      if (time_spans_ != nullptr) time_spans_->emplace_back(first, last);
      if (track.path != Path::kRotation) track.width = static_cast<int>(widthOf(track));  // for the output's layout
      return Status::success();
    }
    Status read = readTimes(times, where, track);
    if (!read.ok()) return read;
    return readValues(sampler, where, track);
  }

 public:
  std::vector<std::pair<double, double>>* time_spans_ = nullptr;  // where read() puts deferred spans

  // Keys are read a block at a time: decoded into the stack, checked (and normalised) there in
  // a loop that holds everything in registers, then appended. Reserved and appended, not
  // resized: zeroing memory about to be written costs a pass.
  static constexpr size_t kBlock = 1024;  // 32 KiB of quaternions: within the L1 cache

  static Status readTimes(const AccessorValues& times, const std::string& where, Track& track) {
    track.times.clear();
    track.times.reserve(times.count);
    double block[kBlock];
    double previous = -std::numeric_limits<double>::infinity();
    for (size_t begin = 0; begin < times.count; begin += kBlock) {
      const size_t count = std::min(kBlock, times.count - begin);
      times.elements<1>(begin, count, block);
      bool ordered = true;  // finite, >= 0 and increasing strictly
      for (size_t i = 0; i < count; ++i) {
        const double t = block[i];
        ordered &= (t >= 0) & (t <= std::numeric_limits<double>::max()) & (t > previous);
        previous = t;
      }
      if (!ordered) return timesError(block, count, begin, where, track);
      track.times.insert(track.times.end(), block, block + count);
    }
    return Status::success();
  }

  // The message for the first wrong time of the block at `begin`; `track.times` holds those before it.
  static Status timesError(const double* block, size_t count, size_t begin, const std::string& where, const Track& track) {
    for (size_t i = 0; i < count; ++i) {
      const size_t k = begin + i;
      const double t = block[i];
      if (!std::isfinite(t) || t < 0) return invalidInput(where + ".input", "time " + std::to_string(k) + " is " + formatNumber(t) + " (times must be finite and >= 0)");
      const double before = i > 0 ? block[i - 1] : (k > 0 ? track.times.back() : t);
      if (k > 0 && !(t > before)) {
        return invalidInput(where + ".input", "times must increase strictly: time " + std::to_string(k) + " (" + formatNumber(t) + ") follows " + formatNumber(before));
      }
    }
    return Status::success();  // not reached: the block had a wrong time
  }

  // LINEAR and STEP rotation keys, normalised; with `signs`, made sign-continuous too, a
  // block at a time, while the block is in cache.
  static Status readRotations(const AccessorValues& output, const std::string& where, Track& track, ContinuousSigns* signs) {
    track.format = RotationFormat{Representation::kQuaternion, {}};
    track.rotations.clear();
    const size_t n = track.times.size();
    track.rotations.reserve(n);
    double xyzw[4 * kBlock];
    Quat block[kBlock];
    for (size_t begin = 0; begin < n; begin += kBlock) {
      const size_t count = std::min(kBlock, n - begin);
      output.elements<4>(begin, count, xyzw);
      size_t valid = 0, non_unit = 0;
      for (size_t i = 0; i < count; ++i) {
        const Quat value = quatFromXyzw(&xyzw[4 * i]);
        const double length = quatLength(value);
        valid += isRotationLength(length);
        non_unit += std::fabs(length - 1.0) > kUnitQuaternionSlack;
        const double scale = 1 / length;  // one division, not four
        block[i] = Quat(value.w * scale, value.x * scale, value.y * scale, value.z * scale);
      }
      for (size_t i = 0; valid < count && i < count; ++i) {  // the first key that is not
        const double length = quatLength(quatFromXyzw(&xyzw[4 * i]));
        if (!isRotationLength(length)) return invalidInput(where + ".output", "key " + std::to_string(begin + i) + " is a zero or non-finite quaternion");
      }
      track.non_unit_keys += static_cast<int>(non_unit);
      if (signs != nullptr) signs->makeContinuous(block, count);
      track.rotations.insert(track.rotations.end(), block, block + count);
    }
    return Status::success();
  }

  // The output half of readSampler, for a track whose times are read.
  // `done_with_values`: tell the buffer the values are read (see AccessorValues::dropPages).
  // `continuous_signs`: see readDeferredKeys.
  // `most_rotations`: LINEAR and STEP rotations keep only their first keys, and their times.
  Status readValues(const json& sampler, const std::string& where, Track& track, bool done_with_values = false,
                    std::optional<SignReport>* continuous_signs = nullptr, size_t most_rotations = SIZE_MAX) {
    const bool cubic = track.interpolation == Interpolation::kCubicSpline;
    const size_t keys = track.times.size();
    const bool rotation = track.path == Path::kRotation;
    const bool weights = track.path == Path::kWeights;
    const char* type = rotation ? "VEC4" : (weights ? "SCALAR" : "VEC3");
    // glTF 2.0 §3.11.2: rotations may be normalised signed bytes or shorts, weights also unsigned.
    const json& output_index = sampler.value("output", json());
    Result<AccessorValues> output =
        rotation ? readAccessor(document_, buffers_, output_index, where + ".output", type, {kFloat, kByte, kShort})
        : weights ? readAccessor(document_, buffers_, output_index, where + ".output", type, {kFloat, kByte, kUnsignedByte, kShort, kUnsignedShort})
                  : readAccessor(document_, buffers_, output_index, where + ".output", type, {kFloat});
    if (!output.ok()) return output.status();
    const size_t per_key = cubic ? 3 : 1;
    const size_t width = widthOf(track);
    const size_t elements = output.value().count;
    if (weights) {
      if (width == 0) return invalidInput(where + ".output", "node " + std::to_string(track.node) + " has no mesh with morph targets for a weights channel");
      if (elements != keys * per_key * width) {
        return invalidInput(where + ".output", "accessor has " + std::to_string(elements) + " elements, expected " + std::to_string(keys * per_key * width) + " (" + std::to_string(keys) + " keys x " + std::to_string(width) + " morph targets" + (cubic ? " x 3 for CUBICSPLINE)" : ")"));
      }
    } else if (elements != keys * per_key) {
      return invalidInput(where + ".output", "accessor has " + std::to_string(elements) + " elements, input has " + std::to_string(keys) + (cubic ? " keys (CUBICSPLINE needs 3 per key)" : ""));
    }
    track.storage = std::string(type) + " " + componentTypeName(output.value().component_type) + (output.value().normalized ? " normalized" : "");
    if (rotation && !cubic) {
      if (keys > most_rotations) track.times.resize(most_rotations);
      std::optional<ContinuousSigns> signs;
      if (continuous_signs != nullptr) signs.emplace(keys);
      Status read = readRotations(output.value(), where, track, signs ? &*signs : nullptr);
      if (read.ok() && done_with_values) output.value().dropPages();
      if (read.ok() && signs) *continuous_signs = std::move(*signs).report();
      return read;
    }
    const std::vector<double> v = output.value().decoded();
    if (rotation) {  // CUBICSPLINE: Hermite runs on the components as stored, so no key is normalised
      track.format = RotationFormat{Representation::kQuaternion, {}};
      track.rotations.resize(keys);
      track.rotation_in_tangents.resize(keys);
      track.rotation_out_tangents.resize(keys);
      for (size_t k = 0; k < keys; ++k) {
        const double* base = &v[k * per_key * 4];
        const Quat value = quatFromXyzw(base + 4);
        const double length = quatLength(value);
        if (!isRotationLength(length)) {
          return invalidInput(where + ".output", "key " + std::to_string(k) + " is a zero or non-finite quaternion");
        }
        if (std::fabs(length - 1.0) > kUnitQuaternionSlack) ++track.non_unit_keys;
        if (Status finite = finiteTangents(where, k, base, base + 8, 4); !finite.ok()) return finite;
        track.rotation_in_tangents[k] = quatFromXyzw(base);
        track.rotation_out_tangents[k] = quatFromXyzw(base + 8);
        track.rotations[k] = value;
      }
      return Status::success();
    }
    track.width = static_cast<int>(width);
    track.values.resize(keys * width);
    if (cubic) {
      track.in_tangents.resize(keys * width);
      track.out_tangents.resize(keys * width);
    }
    for (size_t k = 0; k < keys; ++k) {
      const double* key = &v[k * per_key * width];
      const double* value = cubic ? key + width : key;
      for (size_t c = 0; c < width; ++c) {
        if (!std::isfinite(value[c])) return invalidInput(where + ".output", "key " + std::to_string(k) + " has a non-finite value");
      }
      if (cubic) {
        if (Status finite = finiteTangents(where, k, key, key + 2 * width, width); !finite.ok()) return finite;
        std::copy(key, key + width, track.in_tangents.begin() + k * width);
        std::copy(key + 2 * width, key + 3 * width, track.out_tangents.begin() + k * width);
      }
      std::copy(value, value + width, track.values.begin() + k * width);
    }
    return Status::success();
  }

  // CUBICSPLINE: a NaN or infinite tangent would play as NaN, and no writer could store it.
  static Status finiteTangents(const std::string& where, size_t k, const double* in, const double* out, size_t width) {
    for (size_t c = 0; c < width; ++c) {
      if (!std::isfinite(in[c])) return invalidInput(where + ".output", "key " + std::to_string(k) + " has a non-finite in-tangent");
      if (!std::isfinite(out[c])) return invalidInput(where + ".output", "key " + std::to_string(k) + " has a non-finite out-tangent");
    }
    return Status::success();
  }
};

// The JSON, parsed by our own parser first: it keeps the document for writing back, and its
// errors have places. Errors: NUL bytes, nesting too deep, invalid JSON (line and column),
// duplicate keys, a document that is not an object.
Status parseDocument(std::string_view json_text, GltfAsset& asset) {
  if (Status nul = checkNoNulByte(json_text); !nul.ok()) return nul;
  if (Status depth = checkJsonDepth(json_text); !depth.ok()) return depth;
  try {
    asset.document = json::parse(json_text);
  } catch (const json::exception& e) {
    std::string what = e.what();
    const size_t bracket = what.find("] ");
    const size_t column = what.find("column");
    const size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
    const std::string reason = colon != std::string::npos ? what.substr(colon + 2) : (bracket == std::string::npos ? what : what.substr(bracket + 2));
    const auto* parse_error = dynamic_cast<const json::parse_error*>(&e);
    const std::string where = parse_error != nullptr ? lineAndColumn(json_text, parse_error->byte == 0 ? 0 : parse_error->byte - 1) : "";
    return invalidInput(where, "not valid glTF JSON: " + reason);
  }
  if (Status unique = checkUniqueKeys(json_text); !unique.ok()) return unique;
  if (!asset.document.is_object()) {
    const std::string kind = asset.document.is_array() ? "an array" : std::string("a ") + asset.document.type_name();
    return invalidInput("/", "not a glTF asset (the JSON is " + kind + ", not an object)");
  }
  return Status::success();
}

// Where a GLB's BIN chunk is in the file's bytes.
struct BinChunk {
  bool present = false;
  size_t offset = 0, size = 0;
};

// The asset's buffers, loaded by tinygltf (which also checks the structure) into asset.buffers;
// returns tinygltf's warnings. Errors: what tinygltf refuses, buffers shorter than declared.
Result<std::string> loadBuffers(const SharedBytes& bytes, std::string_view json_text, const BinChunk& bin, const GltfReadOptions& options,
                                GltfAsset& asset) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keepImageUndecoded, nullptr);
  FileAccess access{asset.folder, options.allow_outside_paths, options.max_buffer_bytes, 0, {}, nullptr};
  for (const NamedPath& file : externalFiles(asset, "the input")) {
    if (file.in_place_of.empty()) access.images.insert(std::filesystem::path(file.path).lexically_normal().string());
  }
  loader.SetFsCallbacks(tinygltf::FsCallbacks{fileExists, expandNothing, readWholeFile, writeNothing, &access});
  tinygltf::Model model;
  std::string err, warn;
  // A GLB whose first buffer is its BIN chunk (glTF 2.0 §4.4.3.3): that buffer is a view of
  // the chunk in `bytes`, never copied. tinygltf, which only checks the structure here, loads
  // the JSON as text with the buffer named as a file served by readWholeFile: one byte, unless
  // an image lies in a bufferView (tinygltf hands those to the image loader by address, so
  // it gets a copy of the whole chunk).
  const json* first_buffer = nullptr;
  if (auto list = asset.document.find("buffers"); list != asset.document.end() && list->is_array() && !list->empty()) first_buffer = &(*list)[0];
  const uint64_t bin_length = first_buffer != nullptr && first_buffer->is_object() ? first_buffer->value("byteLength", uint64_t(0)) : 0;
  const bool bin_in_place = bin.present && first_buffer != nullptr && first_buffer->is_object() && !first_buffer->contains("uri") &&
                            bin_length > 0 && bin_length <= bin.size;
  // meshopt fallback buffers have no data: tinygltf is given one byte for each, and they are
  // filled with what their views decode to once the other buffers are loaded.
  const std::vector<size_t> fallbacks = meshoptFallbackBuffers(asset.document);
  const auto is_fallback = [&](size_t n) { return std::find(fallbacks.begin(), fallbacks.end(), n) != fallbacks.end(); };
  bool loaded = false;
  Bytes served;
  if (bin_in_place || (!fallbacks.empty() && !options.binary)) {
    json patched = asset.document;
    for (size_t f : fallbacks) {
      patched["buffers"][f]["uri"] = "data:application/octet-stream;base64,AA==";
      patched["buffers"][f]["byteLength"] = 1;
    }
    if (bin_in_place) {
      bool images_in_views = false;
      if (auto images = asset.document.find("images"); images != asset.document.end() && images->is_array()) {
        for (const json& image : *images) images_in_views |= image.is_object() && image.contains("bufferView");
      }
      const unsigned char* chunk = bytes.data() + bin.offset;
      served = images_in_views ? Bytes(chunk, chunk + bin_length) : Bytes(1, 0);
      patched["buffers"][0]["uri"] = kGlbBinName;
      patched["buffers"][0]["byteLength"] = served.size();
      access.glb_bin = &served;
    }
    const std::string patched_text = patched.dump();
    loaded = loader.LoadASCIIFromString(&model, &err, &warn, patched_text.data(), static_cast<unsigned int>(patched_text.size()), asset.folder);
  } else if (options.binary) {
    loaded = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), asset.folder);
  } else {
    loaded = loader.LoadASCIIFromString(&model, &err, &warn, json_text.data(), static_cast<unsigned int>(json_text.size()), asset.folder);
  }
  if (!loaded) return invalidInput("", "glTF: " + firstComplaint(err.empty() ? warn : err));

  const json& buffers = asset.document.value("buffers", json::array());
  if (buffers.is_array() && model.buffers.size() != buffers.size()) return invalidInput("buffers", "could not all be loaded");
  for (size_t n = 0; n < model.buffers.size(); ++n) {
    if (n == 0 && bin_in_place) {
      asset.buffers.push_back(bytes.view(bin.offset, static_cast<size_t>(bin_length)));
      continue;
    }
    if (is_fallback(n)) {
      asset.buffers.emplace_back();  // decoded below
      continue;
    }
    const uint64_t declared = buffers[n].value("byteLength", uint64_t(0));
    if (model.buffers[n].data.size() < declared) {
      return invalidInput("buffers[" + std::to_string(n) + "]", "has " + std::to_string(model.buffers[n].data.size()) + " bytes, byteLength says " + std::to_string(declared));
    }
    asset.buffers.emplace_back(std::move(model.buffers[n].data));
  }
  if (Status decoded = decodeMeshoptFallbacks(asset.document, fallbacks, options.max_buffer_bytes, asset.buffers); !decoded.ok()) return decoded;
  return warn;
}

}  // namespace

Result<GltfInput> readGltf(SharedBytes bytes, const GltfReadOptions& options) {
  std::string_view json_text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  std::string glb_json;
  BinChunk bin;
  if (options.binary) {
    Result<GlbChunks> chunks = parseGlb(json_text);
    if (!chunks.ok()) return chunks.status();
    glb_json = std::string(chunks.value().json);
    // The chunk is padded to 4 bytes with spaces (§4.4.3.1); some writers pad with NULs.
    while (!glb_json.empty() && glb_json.back() == '\0') glb_json.pop_back();
    json_text = glb_json;
    bin.present = chunks.value().has_bin;
    bin.offset = static_cast<size_t>(chunks.value().bin.data() - reinterpret_cast<const char*>(bytes.data()));
    bin.size = chunks.value().bin.size();
  }
  auto asset = std::make_shared<GltfAsset>();
  const std::filesystem::path input(options.path);
  asset->folder = options.path == "-" || !input.has_parent_path() ? "." : input.parent_path().string();
  asset->allow_outside_paths = options.allow_outside_paths;

  if (Status parsed = parseDocument(json_text, *asset); !parsed.ok()) return parsed;
  Status sources = checkBufferSources(asset->document, asset->folder, options.allow_outside_paths, options.max_buffer_bytes);
  if (!sources.ok()) return sources;
  if (Status accessors = checkAccessorKinds(asset->document); !accessors.ok()) return accessors;
  if (Status types = checkPropertyTypes(asset->document); !types.ok()) return types;
  // A hierarchy that is not a forest cannot be played, nor written back valid.
  if (Result<std::vector<RestNode>> nodes = nodeHierarchy(*asset); !nodes.ok()) return nodes.status();
  Result<std::string> warn = loadBuffers(bytes, json_text, bin, options, *asset);
  if (!warn.ok()) return warn.status();

  GltfInput result;
  AnimationReader reader(*asset, result.clip, asset->pass_through, options.defer_values);
  reader.time_spans_ = &result.time_spans;
  Status status = reader.read();
  if (!status.ok()) return status;
  if (!warn.value().empty()) result.warnings.push_back("glTF: " + firstLine(warn.value()));
  result.asset = std::move(asset);
  return result;
}

namespace {

// The sampler of a track readGltf deferred, and its place for messages; read() checked the way.
std::pair<const json*, std::string> deferredSampler(const GltfAsset& asset, const Track& track) {
  const json& animation = asset.document["animations"][static_cast<size_t>(track.source_animation)];
  const size_t s = animation["channels"][static_cast<size_t>(track.source_channel)]["sampler"].get<size_t>();
  return {&animation["samplers"][s], "animations[" + std::to_string(track.source_animation) + "].samplers[" + std::to_string(s) + "]"};
}

// The times of `sampler`'s input, into `track`.
Status readSamplerTimes(const GltfAsset& asset, const json& sampler, const std::string& where, Track& track) {
  Result<AccessorValues> times = readAccessor(asset.document, asset.buffers, sampler["input"], where + ".input", "SCALAR", {kFloat});
  if (!times.ok()) return times.status();
  Status read = AnimationReader::readTimes(times.value(), where, track);
  times.value().dropPages();
  return read;
}

}  // namespace

size_t deferredInputAccessor(const GltfAsset& asset, const Track& track) {
  return (*deferredSampler(asset, track).first)["input"].get<size_t>();
}

Status readDeferredTimes(const GltfAsset& asset, Track& track) {
  const auto [sampler, where] = deferredSampler(asset, track);
  return readSamplerTimes(asset, *sampler, where, track);
}

namespace {

// The times of a deferred track and at most `most` of its values (all when `most` is SIZE_MAX);
// `count`, if given, the number of its times.
Status readDeferredValues(const GltfAsset& asset, Track& track, bool done_with_values, std::optional<SignReport>* continuous_signs,
                          size_t most, size_t* count) {
  const auto [sampler_pointer, where] = deferredSampler(asset, track);
  const json& sampler = *sampler_pointer;
  if (Status read = readSamplerTimes(asset, sampler, where, track); !read.ok()) return read;
  if (count) *count = track.times.size();
  Clip unused_clip;
  std::vector<GltfAsset::PassThrough> unused_pass_through;
  AnimationReader reader(asset, unused_clip, unused_pass_through, false);
  return reader.readValues(sampler, where, track, done_with_values, continuous_signs, most);
}

}  // namespace

Status readDeferredKeys(const GltfAsset& asset, Track& track, std::optional<SignReport>* continuous_signs) {
  return readDeferredValues(asset, track, /*done_with_values=*/true, continuous_signs, SIZE_MAX, nullptr);
}

Status readDeferredKeyPrefix(const GltfAsset& asset, Track& track, size_t most, size_t* count) {
  return readDeferredValues(asset, track, /*done_with_values=*/false, nullptr, most, count);
}

size_t nodeCount(const GltfAsset& asset) {
  auto nodes = asset.document.find("nodes");
  return nodes != asset.document.end() && nodes->is_array() ? nodes->size() : 0;
}

std::string nodeName(const GltfAsset& asset, size_t node) {
  const json& n = asset.document["nodes"][node];
  return n.value("name", "");
}

std::vector<PassThroughChannel> passThroughChannels(const GltfAsset& asset) {
  std::vector<PassThroughChannel> out;
  for (const GltfAsset::PassThrough& p : asset.pass_through) {
    const json& animation = asset.document["animations"][static_cast<size_t>(p.animation)];
    const json& target = animation["channels"][static_cast<size_t>(p.channel)]["target"];
    const json* name = animation.contains("name") ? &animation["name"] : nullptr;
    std::string where = target.contains("path") && target["path"].is_string() ? "path " + target["path"].get<std::string>() : "no path";
    const json* pointer = nullptr;
    if (target.contains("extensions") && target["extensions"].is_object() && target["extensions"].contains("KHR_animation_pointer")) {
      const json& extension = target["extensions"]["KHR_animation_pointer"];
      if (extension.is_object() && extension.contains("pointer") && extension["pointer"].is_string()) pointer = &extension["pointer"];
    }
    if (pointer) where = pointer->get<std::string>();
    else if (!target.contains("node")) where += " without a node";
    out.push_back({p.animation, name && name->is_string() ? name->get<std::string>() : std::string(), p.channel, std::move(where)});
  }
  return out;
}

}  // namespace rotkey::io
