#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>
#include <unordered_map>

#include "base64.hpp"
#include "gltf_asset.hpp"
#include "gltf_layout.hpp"
#include "gltf_meshopt.hpp"
#include "gltf_references.hpp"
#include "rotkey/io/glb.hpp"

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

// The binary of the output asset as a list of pieces, appended as 4-byte aligned views (every
// component type is at most 4 bytes, so accessor alignment follows). Encoded keys become
// pieces as they are, so the output is written from where the workers left it, never copied
// into one block; bytes kept from the input are copied, which lets the input go.
class BinaryBuilder {
 public:
  // Appends bytes as a new bufferView of buffer 0; returns its JSON.
  json addView(SharedBytes bytes) {
    align();
    json view = json::object();
    view["buffer"] = 0;
    view["byteOffset"] = size_;
    view["byteLength"] = bytes.size();
    size_ += bytes.size();
    pieces_.push_back(std::move(bytes));
    return view;
  }
  json addCopy(const void* data, size_t size) {
    const auto* begin = static_cast<const unsigned char*>(data);
    return addView(SharedBytes(std::vector<unsigned char>(begin, begin + size)));
  }
  size_t size() const { return size_; }
  size_t lastPiece() const { return pieces_.size() - 1; }
  void align() {
    if (size_ % 4 == 0) return;
    const size_t padding = 4 - size_ % 4;
    pieces_.emplace_back(std::vector<unsigned char>(padding, 0));
    size_ += padding;
  }
  std::vector<SharedBytes> takePieces() { return std::move(pieces_); }
  // The pieces in one string, for the outputs that need it whole (base64 in a data: URI).
  std::string joined() const {
    std::string out;
    out.reserve(size_);
    for (const SharedBytes& piece : pieces_) out.append(reinterpret_cast<const char*>(piece.data()), piece.size());
    return out;
  }

 private:
  std::vector<SharedBytes> pieces_;
  size_t size_ = 0;
};

struct AnimationOut {
  std::string name;
  const json* source = nullptr;  // the original animation, for its name, extras, extensions
  int source_index = -1;
  std::vector<const Track*> tracks;
  std::vector<int> pass_through_channels;
};

const char* samplerInterpolation(const Track& track) {
  switch (track.interpolation) {
    case Interpolation::kStep: return "STEP";
    case Interpolation::kCubicSpline: return "CUBICSPLINE";
    case Interpolation::kSlerp:
    case Interpolation::kLinear: return "LINEAR";
    default: return nullptr;
  }
}

std::string percentEncodePath(const std::string& path) {
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || std::strchr("-._~/!$&'()*+,;=:@", c)) {
      out += static_cast<char>(c);
    } else {
      char escape[4];
      std::snprintf(escape, sizeof escape, "%%%02X", c);
      out += escape;
    }
  }
  return out;
}

std::string mimeTypeFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".webp") return "image/webp";
  if (ext == ".ktx2") return "image/ktx2";
  return "";
}

class Writer {
 public:
  // `keys`: each track's, encoded already; empty to encode them here.
  // `owned_base`: `base` when the writer shares its ownership and may release its buffers.
  Writer(const Clip& clip, std::vector<GltfKeys> keys, const GltfAsset* base, std::shared_ptr<GltfAsset> owned_base,
         const GltfWriteOptions& options, Warnings* warnings)
      : clip_(clip), keys_(std::move(keys)), base_(base), owned_base_(std::move(owned_base)), options_(options), warnings_(warnings) {}

  Result<GltfLayout> layOut() {
    later_pieces_.assign(clip_.tracks.size(), std::nullopt);
    if (base_ != nullptr) {
      document_ = base_->document;
    } else {
      document_ = json::object();
      document_["asset"] = {{"version", "2.0"}, {"generator", std::string("rotkey ") + ROTKEY_VERSION_STRING}};
    }
    if (Status s = assignNodes(); !s.ok()) return s;
    if (Status s = groupAnimations(); !s.ok()) return s;
    if (base_ != nullptr) {
      if (Status s = keepNonAnimationData(); !s.ok()) return s;
      // What the output keeps of the input's buffers is copied; nobody else needs the rest.
      if (owned_base_ != nullptr && owned_base_.use_count() == 1) owned_base_->buffers = std::vector<SharedBytes>();
    }
    if (Status s = writeAnimations(); !s.ok()) return s;
    finishBuffers();
    return layout();
  }

 private:
  const Clip& clip_;
  std::vector<GltfKeys> keys_;
  const GltfAsset* base_;
  std::shared_ptr<GltfAsset> owned_base_;
  const GltfWriteOptions& options_;
  Warnings* warnings_;
  std::vector<std::optional<size_t>> later_pieces_;
  json document_;
  BinaryBuilder binary_;
  json accessors_ = json::array();
  json views_ = json::array();
  std::vector<AnimationOut> animations_;
  std::vector<int> track_nodes_;             // node index of each track
  std::map<int, int> accessor_remap_;        // old accessor -> new, for pass-through samplers

  Status assignNodes() {
    track_nodes_.assign(clip_.tracks.size(), -1);
    if (base_ != nullptr) {
      for (size_t n = 0; n < clip_.tracks.size(); ++n) {
        const Track& t = clip_.tracks[n];
        if (t.node < 0 || static_cast<size_t>(t.node) >= nodeCount(*base_)) {
          return invalidInput("", "track for \"" + t.target + "\" names no node of the asset");
        }
        track_nodes_[n] = t.node;
      }
      return Status::success();
    }
    // A new asset: one node per distinct target name, in order of first appearance.
    std::map<std::string, int> by_name;
    json nodes = json::array();
    for (size_t n = 0; n < clip_.tracks.size(); ++n) {
      const Track& t = clip_.tracks[n];
      if (t.target.empty()) {
        return invalidInput("", "track " + std::to_string(n) + " targets node index " + std::to_string(t.node) +
                                    "; without --into ASSET there are no nodes to index (name the target instead)");
      }
      if (t.path == Path::kWeights) {
        return invalidInput("", "\"" + t.target + "\" weights: morph target weights need the mesh they animate; use --into ASSET");
      }
      auto [it, inserted] = by_name.emplace(t.target, static_cast<int>(nodes.size()));
      if (inserted) nodes.push_back({{"name", t.target}});
      track_nodes_[n] = it->second;
    }
    if (nodes.empty()) return Status::success();  // glTF has no empty scenes: an asset of nothing
    json roots = json::array();
    for (size_t n = 0; n < nodes.size(); ++n) roots.push_back(n);
    document_["scene"] = 0;
    document_["scenes"] = json::array({{{"nodes", roots}}});
    document_["nodes"] = nodes;
    return Status::success();
  }

  Status groupAnimations() {
    if (base_ != nullptr && base_->document.contains("animations")) {
      const json& originals = base_->document["animations"];
      for (size_t a = 0; a < originals.size(); ++a) {
        AnimationOut out;
        out.source = &originals[a];
        out.source_index = static_cast<int>(a);
        out.name = originals[a].value("name", "");
        animations_.push_back(out);
      }
      for (const GltfAsset::PassThrough& p : base_->pass_through) animations_[p.animation].pass_through_channels.push_back(p.channel);
    }
    for (const Track& track : clip_.tracks) {
      AnimationOut* target = nullptr;
      if (track.source_animation >= 0 && static_cast<size_t>(track.source_animation) < animations_.size() &&
          animations_[track.source_animation].source != nullptr) {
        target = &animations_[track.source_animation];
      } else {
        for (AnimationOut& a : animations_) {
          if (a.name == track.animation || (a.source_index >= 0 && track.animation == "animation " + std::to_string(a.source_index) && a.name.empty())) {
            target = &a;
            break;
          }
        }
      }
      if (target == nullptr) {
        animations_.push_back(AnimationOut{track.animation, nullptr, -1, {}, {}});
        target = &animations_.back();
      }
      target->tracks.push_back(&track);
    }
    return Status::success();
  }

  // Keeps every accessor and bufferView something other than a rebuilt channel uses, copies
  // their bytes into the new binary, and renumbers all references to them.
  Status keepNonAnimationData() {
    const json empty = json::array();
    const json& accessors = base_->document.contains("accessors") ? base_->document["accessors"] : empty;
    const json& views = base_->document.contains("bufferViews") ? base_->document["bufferViews"] : empty;
    std::vector<bool> keep_accessor(accessors.size(), false), keep_view(views.size(), false);

    const std::string unknown = unknownReferencingExtension(document_);
    if (!unknown.empty()) {
      // Renumbering could break references rotkey does not know about: keep everything.
      std::fill(keep_accessor.begin(), keep_accessor.end(), true);
      std::fill(keep_view.begin(), keep_view.end(), true);
      warnings_->push_back("extension " + unknown + " may refer to accessors or bufferViews, so the old animation data is kept as unused bytes");
    }
    auto mark = [](std::vector<bool>& keep) {
      return [&keep](json& index) {
        const size_t i = index.get<size_t>();
        if (i < keep.size()) keep[i] = true;
      };
    };
    forEachAccessorReference(document_, mark(keep_accessor));
    for (const AnimationOut& a : animations_) {
      for (int c : a.pass_through_channels) {
        const json& channel = (*a.source)["channels"][c];
        const json& sampler = (*a.source)["samplers"][channel.value("sampler", 0)];
        for (const char* key : {"input", "output"}) {
          if (sampler.contains(key) && sampler[key].is_number_unsigned() && sampler[key].get<size_t>() < keep_accessor.size()) {
            keep_accessor[sampler[key].get<size_t>()] = true;
          }
        }
      }
    }
    std::vector<int> accessor_index(accessors.size(), -1);
    json kept_accessors = json::array();
    for (size_t n = 0; n < accessors.size(); ++n) {
      if (!keep_accessor[n]) continue;
      accessor_index[n] = static_cast<int>(kept_accessors.size());
      accessor_remap_[static_cast<int>(n)] = accessor_index[n];
      kept_accessors.push_back(accessors[n]);
    }
    document_["accessors"] = kept_accessors;
    forEachAccessorReference(document_, [&](json& index) {
      const size_t i = index.get<size_t>();
      if (i < accessor_index.size() && accessor_index[i] >= 0) index = accessor_index[i];
    });

    forEachBufferViewReference(document_, mark(keep_view));
    std::vector<int> view_index(views.size(), -1);
    for (size_t n = 0; n < views.size(); ++n) {
      if (!keep_view[n]) continue;
      const json& view = views[n];
      const size_t buffer = view.value("buffer", size_t(0));
      const size_t offset = view.value("byteOffset", size_t(0));
      const size_t length = view.value("byteLength", size_t(0));
      if (buffer >= base_->buffers.size() || offset > base_->buffers[buffer].size() || length > base_->buffers[buffer].size() - offset) {
        return invalidInput("bufferViews[" + std::to_string(n) + "]", "runs past the end of buffer " + std::to_string(buffer));
      }
      Result<json> copied = meshoptExtensionOf(view) != nullptr ? keepCompressedView(view, n) : json(binary_.addCopy(base_->buffers[buffer].data() + offset, length));
      if (!copied.ok()) return copied.status();
      for (auto& item : view.items()) {
        if (!copied.value().contains(item.key())) copied.value()[item.key()] = item.value();
      }
      view_index[n] = static_cast<int>(views_.size());
      views_.push_back(std::move(copied).value());
    }
    forEachBufferViewReference(document_, [&](json& index) {
      const size_t i = index.get<size_t>();
      if (i < view_index.size() && view_index[i] >= 0) index = view_index[i];
    });
    if (Status s = relocateImages(); !s.ok()) return s;
    accessors_ = document_["accessors"];
    return Status::success();
  }

  // A view compressed with meshopt (mesh data, say) stays compressed: its compressed bytes go
  // into the binary, and the view itself into a fallback buffer of the output's, which holds no
  // data (gltfpack lays its output out the same way).
  Result<json> keepCompressedView(const json& view, size_t n) {
    const char* name = meshoptExtensionOf(view);
    json compression = view["extensions"][name];
    const size_t source = compression.value("buffer", size_t(0));
    const size_t offset = compression.value("byteOffset", size_t(0));
    const size_t length = compression.value("byteLength", size_t(0));
    if (source >= base_->buffers.size() || offset > base_->buffers[source].size() || length > base_->buffers[source].size() - offset) {
      return invalidInput("bufferViews[" + std::to_string(n) + "].extensions." + name, "runs past the end of buffer " + std::to_string(source));
    }
    const json stored = binary_.addCopy(base_->buffers[source].data() + offset, length);
    compression["buffer"] = 0;
    compression["byteOffset"] = stored["byteOffset"];
    json copied = view;
    copied["extensions"][name] = compression;
    copied["buffer"] = std::string(name);  // the fallback buffer's index, once finishBuffers knows it
    copied["byteOffset"] = fallbackOffset(name, view.value("byteLength", size_t(0)));
    return copied;
  }
  // With compress, the animation data of each kind (times, rotations through the QUATERNION
  // filter, other values of one stride) goes into one compressed view, the accessors at their
  // offsets in it: a meshopt stream pays a header and a tail of its own and starts its deltas
  // from zero, which on an asset of many short channels costs more than the keys. A kind of
  // more than kPackedViewBytes takes a view for each such piece (of whole accessors), so that
  // the pieces are encoded in parallel; the layout does not depend on the number of cores.
  static constexpr size_t kPackedViewBytes = size_t(4) << 20;
  struct PackedView {
    std::string kind;
    size_t stride = 0;
    size_t view = 0;  // its index in views_, filled by packViews
    std::vector<unsigned char> bytes;
  };
  std::vector<PackedView> packed_;
  // An accessor of `count` elements of `element` bytes at `data`, in the packed view of `kind`,
  // which meshopt codes `stride` bytes at a time (a multiple of 4: weights' shorts go in pairs).
  size_t addPackedAccessor(const char* kind, const void* data, size_t count, size_t element, const char* type, bool shorts) {
    const size_t stride = (element + 3) & ~size_t(3);
    auto last = std::find_if(packed_.rbegin(), packed_.rend(), [&](const PackedView& p) { return p.kind == kind && p.stride == stride; });
    if (last == packed_.rend() || last->bytes.size() >= kPackedViewBytes) {
      views_.push_back(json::object());  // packViews fills it
      packed_.push_back({kind, stride, views_.size() - 1, {}});
      last = packed_.rbegin();
    }
    PackedView* it = &*last;
    const size_t offset = it->bytes.size();
    const auto* begin = static_cast<const unsigned char*>(data);
    it->bytes.insert(it->bytes.end(), begin, begin + count * element);
    json accessor = {{"bufferView", it->view}, {"byteOffset", offset}, {"componentType", shorts ? kShort : kFloat}};
    if (shorts) accessor["normalized"] = true;
    accessor["count"] = count;
    accessor["type"] = type;
    if (offset == 0) accessor.erase("byteOffset");
    accessors_.push_back(accessor);
    return accessors_.size() - 1;
  }
  // Rotations through meshoptimizer's QUATERNION filter (`filtered`, 4 shorts a key): a SHORT
  // normalized accessor whose view holds what the filter decodes to.
  size_t addFilteredQuatAccessor(const std::vector<int16_t>& filtered) {
    return addPackedAccessor(kQuaternionFilter, filtered.data(), filtered.size() / 4, 4 * sizeof(int16_t), "VEC4", true);
  }
  static constexpr const char* kQuaternionFilter = "QUATERNION";
  // Translations and scales through the EXPONENTIAL filter (3 words a key): float32 as decoded.
  static constexpr const char* kExponentialFilter = "EXPONENTIAL";
  // Compresses the packed views, on as many threads as there are cores, into the binary.
  void packViews() {
    std::vector<std::vector<unsigned char>> encoded(packed_.size());
    std::atomic<size_t> next{0};
    const auto encode = [&] {
      for (size_t n = next++; n < packed_.size(); n = next++) {
        const PackedView& p = packed_[n];
        encoded[n] = encodeMeshoptAttributes(p.bytes.data(), p.bytes.size() / p.stride, p.stride);
      }
    };
    std::vector<std::thread> workers;
    const size_t threads = std::min<size_t>(packed_.size(), std::max(1u, std::thread::hardware_concurrency()));
    for (PackedView& p : packed_) p.bytes.resize((p.bytes.size() + p.stride - 1) / p.stride * p.stride, 0);
    for (size_t t = 1; t < threads; ++t) workers.emplace_back(encode);
    encode();
    for (std::thread& worker : workers) worker.join();
    for (size_t n = 0; n < packed_.size(); ++n) {
      PackedView& p = packed_[n];
      json compression = {{"byteStride", p.stride}, {"mode", "ATTRIBUTES"}, {"count", p.bytes.size() / p.stride}};
      if (p.kind == kQuaternionFilter || p.kind == kExponentialFilter) compression["filter"] = p.kind;
      views_[p.view] = compressedView(p.bytes.size(), std::move(encoded[n]), compression);
      p.bytes = std::vector<unsigned char>();
    }
  }
  // A view of `length` bytes as decoded, in the fallback buffer, whose `encoded` bytes go into
  // the binary; `compression` has the extension's other members (byteStride, mode, ...).
  json compressedView(size_t length, std::vector<unsigned char> encoded, const json& compression) {
    const char* name = "EXT_meshopt_compression";
    const json stored = binary_.addView(SharedBytes(std::move(encoded)));
    json view = {{"buffer", name}, {"byteOffset", fallbackOffset(name, length)}, {"byteLength", length}};
    json& extension = view["extensions"][name] = {{"buffer", 0}, {"byteOffset", stored["byteOffset"]}, {"byteLength", stored["byteLength"]}};
    for (const auto& item : compression.items()) extension[item.key()] = item.value();
    compression_.first += length;
    compression_.second += stored["byteLength"].get<uint64_t>();
    return view;
  }
  // Where a view of `length` bytes goes in the fallback buffer of extension `name`.
  size_t fallbackOffset(const char* name, size_t length) {
    size_t& fallback = fallback_bytes_[name];
    const size_t offset = fallback;
    fallback += (length + 3) & ~size_t(3);
    return offset;
  }
  std::map<std::string, size_t> fallback_bytes_;  // by extension name: each a fallback buffer
  std::pair<uint64_t, uint64_t> compression_;     // animation bytes compressed: from, to

  // External images: embedded into a .glb, as data: URIs into an --embed .gltf, or given a
  // path relative to the output's folder. One outside the input's folder is read only if the
  // input was read with --allow-outside-paths.
  Status relocateImages() {
    if (!document_.contains("images")) return Status::success();
    const std::filesystem::path out_folder = options_.output_path == "-" ? std::filesystem::path(".")
        : std::filesystem::absolute(std::filesystem::path(options_.output_path)).parent_path();
    for (size_t n = 0; n < document_["images"].size(); ++n) {
      json& image = document_["images"][n];
      if (!image.contains("uri") || !image["uri"].is_string() || isDataUri(image["uri"].get<std::string>())) continue;
      const std::string uri = image["uri"].get<std::string>();
      const std::string where = "images[" + std::to_string(n) + "].uri";
      Result<std::string> relative = resolveRelativeUri(uri, where, true);
      if (!relative.ok()) return relative.status();
      const std::filesystem::path source = std::filesystem::absolute(std::filesystem::path(base_->folder) / relative.value()).lexically_normal();
      const std::filesystem::path moved = source.lexically_relative(out_folder);
      const auto re_point = [&] {
        if (!moved.empty()) image["uri"] = percentEncodePath(moved.generic_string());
      };
      if (!options_.binary && !options_.embed) {
        re_point();
        continue;
      }
      if (Result<std::string> allowed = resolveRelativeUri(uri, where, base_->allow_outside_paths); !allowed.ok()) return allowed.status();
      std::ifstream file(source, std::ios::binary);
      const std::string mime = mimeTypeFor(source.string());
      if (!file || mime.empty()) {
        warnings_->push_back("images[" + std::to_string(n) + "]: " + (file ? "unknown image type of " : "cannot read ") + source.string() +
                             ", so it is not embedded: its uri points at it");
        re_point();
        continue;
      }
      const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
      if (!options_.binary) {
        image["uri"] = "data:" + mime + ";base64," + base64Encode(bytes);
        continue;
      }
      image.erase("uri");
      image["mimeType"] = mime;
      image["bufferView"] = views_.size();
      views_.push_back(binary_.addCopy(bytes.data(), bytes.size()));
    }
    return Status::success();
  }

  // An accessor over `numbers` float32 numbers (or with `shorts`, normalised SHORT) that are
  // `piece`, appended to the binary. `kind`: which packed view takes float32 numbers when
  // compressed (shorts have one of their own, which keeps every float 4-byte aligned).
  size_t addFloatAccessor(SharedBytes piece, size_t numbers, int components, const char* type, bool shorts = false, const char* kind = "values") {
    const size_t stride = static_cast<size_t>(components) * (shorts ? sizeof(int16_t) : sizeof(float));
    if (options_.compress) {
      assert(!piece.isReserved() && "a compressed output is laid out after the channels");
      return addPackedAccessor(shorts ? "shorts" : kind, piece.data(), numbers / components, stride, type, shorts);
    }
    return addAccessor(binary_.addView(std::move(piece)), numbers / components, type, shorts);
  }
  // An accessor of `count` elements, float32 (or normalised SHORT), over the new `view`.
  size_t addAccessor(json view, size_t count, const char* type, bool shorts) {
    json accessor = json::object();
    accessor["bufferView"] = views_.size();
    views_.push_back(std::move(view));
    accessor["componentType"] = shorts ? kShort : kFloat;
    if (shorts) accessor["normalized"] = true;
    accessor["count"] = count;
    accessor["type"] = type;
    accessors_.push_back(accessor);
    return accessors_.size() - 1;
  }
  // The same over float32 data, appended as it is.
  size_t addFloatAccessor(std::shared_ptr<const std::vector<float>> floats, int components, const char* type, const char* kind = "values") {
    const size_t count = floats->size();
    const auto* bytes = reinterpret_cast<const unsigned char*>(floats->data());
    return addFloatAccessor(SharedBytes(std::move(floats), bytes, count * sizeof(float)), count, components, type, false, kind);
  }

  // An accessor over times, with the bounds glTF asks of them: its ends, as times increase
  // strictly (encodeGltfTimes refuses others).
  size_t addTimesAccessor(const std::shared_ptr<const std::vector<float>>& times) {
    const size_t index = addFloatAccessor(times, 1, "SCALAR", "times");
    accessors_[index]["min"] = json::array({static_cast<double>(times->front())});
    accessors_[index]["max"] = json::array({static_cast<double>(times->back())});
    return index;
  }

  // One accessor for each distinct list of times: found by the shared list's address first,
  // which spares comparing a long grid once per channel, then by a hash of its content, so
  // that lists which differ late are not compared from the start again and again.
  // `hash`: hashGltfTimes(*times) if known, else 0.
  size_t timesAccessor(const std::shared_ptr<const std::vector<float>>& times, uint64_t hash) {
    if (auto it = times_by_address_.find(times.get()); it != times_by_address_.end()) return it->second;
    std::vector<std::pair<const std::vector<float>*, size_t>>& same_hash = times_by_hash_[hash != 0 ? hash : hashGltfTimes(*times)];
    auto it = std::find_if(same_hash.begin(), same_hash.end(), [&](const auto& entry) { return *entry.first == *times; });
    const size_t index = it != same_hash.end() ? it->second : addTimesAccessor(times);
    if (it == same_hash.end()) same_hash.emplace_back(times.get(), index);
    times_by_address_.emplace(times.get(), index);
    times_held_.push_back(times);  // its address stays its own while it is a key
    return index;
  }
  std::map<const std::vector<float>*, size_t> times_by_address_;
  std::unordered_map<uint64_t, std::vector<std::pair<const std::vector<float>*, size_t>>> times_by_hash_;
  std::vector<std::shared_ptr<const std::vector<float>>> times_held_;

  // The keys of track n: given to the writer, or encoded now (one track's at a time).
  Result<GltfKeys> takeKeys(size_t n) {
    if (!keys_.empty()) return std::move(keys_[n]);
    return encodeGltfKeys(clip_.tracks[n], nullptr, storesShorts(clip_.tracks[n], options_));
  }

  Status writeAnimations() {
    json animations = json::array();
    for (const AnimationOut& a : animations_) {
      json channels = json::array(), samplers = json::array();
      for (const Track* track : a.tracks) {
        const char* interpolation = samplerInterpolation(*track);
        assert(interpolation != nullptr && "tracks come expressed for glTF (expressTrack)");
        Result<GltfKeys> keys = takeKeys(static_cast<size_t>(track - clip_.tracks.data()));
        if (!keys.ok()) return keys.status();
        const size_t input = timesAccessor(keys.value().times, keys.value().times_hash);
        const char* type = track->path == Path::kRotation ? "VEC4" : (track->path == Path::kWeights ? "SCALAR" : "VEC3");
        const int components = track->path == Path::kRotation ? 4 : (track->path == Path::kWeights ? 1 : 3);
        const size_t track_index = static_cast<size_t>(track - clip_.tracks.data());
        size_t output = 0;
        const bool shorts = keys.value().reserved_bytes > 0 ? keys.value().reserved_shorts : !keys.value().shorts.empty();
        if (keys.value().reserved_bytes > 0) {
          // Its binary is a file of its own (or the GLB's tail), written as pieces, not embedded.
          assert(binaryIsAFile());
          const size_t bytes = keys.value().reserved_bytes;
          output = addFloatAccessor(SharedBytes::reserved(bytes), bytes / (shorts ? 2 : 4), components, type, shorts);
          later_pieces_[track_index] = binary_.lastPiece();
        } else if (!keys.value().exponential.empty()) {
          const std::vector<uint32_t>& words = keys.value().exponential;
          output = addPackedAccessor(kExponentialFilter, words.data(), words.size() / 3, 3 * sizeof(float), "VEC3", false);
        } else if (shorts && keys.value().filter_bits > 0) {
          output = addFilteredQuatAccessor(keys.value().shorts);
        } else if (shorts) {
          auto values = std::make_shared<const std::vector<int16_t>>(std::move(keys.value().shorts));
          const auto* bytes = reinterpret_cast<const unsigned char*>(values->data());
          const size_t count = values->size();
          output = addFloatAccessor(SharedBytes(std::move(values), bytes, count * sizeof(int16_t)), count, components, type, true);
        } else {
          auto values = std::make_shared<const std::vector<float>>(std::move(keys.value().values));
          output = addFloatAccessor(std::move(values), components, type);
        }
        json sampler = {{"input", input}, {"interpolation", interpolation}, {"output", output}};
        json channel = {{"sampler", samplers.size()}, {"target", {{"node", track_nodes_[track_index]}, {"path", pathName(track->path)}}}};
        if (a.source != nullptr && track->source_animation == a.source_index && track->source_channel >= 0) {
          copyExtras((*a.source)["channels"][track->source_channel], channel);
          const json& original_channel = (*a.source)["channels"][track->source_channel];
          copyExtras((*a.source)["samplers"][original_channel.value("sampler", 0)], sampler);
        }
        samplers.push_back(sampler);
        channels.push_back(channel);
      }
      for (int c : a.pass_through_channels) {
        json channel = (*a.source)["channels"][c];
        json sampler = (*a.source)["samplers"][channel.value("sampler", 0)];
        for (const char* key : {"input", "output"}) {
          if (sampler.contains(key) && sampler[key].is_number_unsigned()) sampler[key] = accessor_remap_[sampler[key].get<int>()];
        }
        channel["sampler"] = samplers.size();
        samplers.push_back(sampler);
        channels.push_back(channel);
      }
      if (channels.empty()) continue;  // an animation must have a channel; its tracks are gone
      json animation = json::object();
      if (a.source != nullptr) {
        for (auto& item : a.source->items()) {
          if (item.key() != "channels" && item.key() != "samplers") animation[item.key()] = item.value();
        }
      } else if (!a.name.empty()) {
        animation["name"] = a.name;
      }
      animation["channels"] = channels;
      animation["samplers"] = samplers;
      animations.push_back(animation);
    }
    packViews();
    if (animations.empty()) document_.erase("animations");
    else document_["animations"] = animations;
    return Status::success();
  }

  static void copyExtras(const json& from, json& to) {
    for (const char* key : {"extras", "extensions"}) {
      if (from.contains(key)) to[key] = from[key];
    }
    if (from.contains("target") && from["target"].is_object() && to.contains("target")) {
      for (const char* key : {"extras", "extensions"}) {
        if (from["target"].contains(key)) to["target"][key] = from["target"][key];
      }
    }
  }

  void finishBuffers() {
    if (accessors_.empty()) document_.erase("accessors");
    else document_["accessors"] = accessors_;
    if (views_.empty()) document_.erase("bufferViews");
    else document_["bufferViews"] = views_;
    declareMeshoptAsUsed();
    binary_.align();
    if (binary_.size() == 0) {
      document_.erase("buffers");
      return;
    }
    json buffer = json::object();
    if (base_ != nullptr && base_->document.contains("buffers") && !base_->document["buffers"].empty()) {
      const json& first = base_->document["buffers"][0];
      for (const char* key : {"name", "extras"}) {
        if (first.contains(key)) buffer[key] = first[key];
      }
    }
    buffer["byteLength"] = binary_.size();
    if (!options_.binary) {
      if (!binaryIsAFile()) {
        buffer["uri"] = "data:application/octet-stream;base64," + base64Encode(binary_.joined());
      } else {
        buffer["uri"] = percentEncodePath(binName());
      }
    }
    document_["buffers"] = json::array({buffer});
    for (const auto& [name, bytes] : fallback_bytes_) {
      const size_t index = document_["buffers"].size();
      document_["buffers"].push_back({{"byteLength", bytes}, {"extensions", {{name, {{"fallback", true}}}}}});
      for (json& view : document_["bufferViews"]) {
        if (view["buffer"].is_string() && view["buffer"].get<std::string>() == name) view["buffer"] = index;
      }
    }
  }

  // A meshopt extension is declared used and required exactly while a view is compressed with
  // it: one the output has no compressed view of any more (its animation data was the
  // compressed part) leaves extensionsUsed and extensionsRequired.
  void declareMeshoptAsUsed() {
    for (const char* name : kMeshoptExtensions) {
      if (fallback_bytes_.count(name)) {
        for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
          if (!document_.contains(list) || !document_[list].is_array()) document_[list] = json::array();
          if (std::find(document_[list].begin(), document_[list].end(), json(name)) == document_[list].end()) document_[list].push_back(name);
        }
        continue;
      }
      for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
        if (!document_.contains(list) || !document_[list].is_array()) continue;
        json kept = json::array();
        for (const json& used : document_[list]) {
          if (!(used.is_string() && used.get<std::string>() == name)) kept.push_back(used);
        }
        if (kept.empty()) document_.erase(list);
        else document_[list] = kept;
      }
    }
  }

  std::string binName() const { return std::filesystem::path(gltfBinPath(options_.output_path)).filename().string(); }

  bool binaryIsAFile() const { return options_.binary || (!options_.embed && options_.output_path != "-"); }

  GltfLayout layout() {
    GltfLayout out;
    out.json = options_.binary ? document_.dump() : document_.dump(2) + "\n";
    out.binary_bytes = binary_.size();  // padded by finishBuffers
    if (binaryIsAFile() && out.binary_bytes > 0) {
      out.binary_path = options_.binary ? options_.output_path : gltfBinPath(options_.output_path);
      out.binary = binary_.takePieces();
    }
    out.later_pieces = std::move(later_pieces_);
    out.compressed = compression_;
    return out;
  }
};

}  // namespace

Result<GltfLayout> layOutGltf(const Clip& clip, std::vector<GltfKeys> keys, const GltfAsset* base, std::shared_ptr<GltfAsset> releasable,
                              const GltfWriteOptions& options, Warnings* warnings) {
  assert(keys.empty() || keys.size() == clip.tracks.size());
  assert(releasable == nullptr || releasable.get() == base);
  return Writer(clip, std::move(keys), base, std::move(releasable), options, warnings).layOut();
}

std::vector<OutputFile> gltfFiles(GltfLayout layout, const GltfWriteOptions& options, size_t glb_json_bytes) {
  std::vector<OutputFile> out;
  if (options.binary) {
    out.push_back({options.output_path, makeGlbHead(layout.json, layout.binary_bytes, glb_json_bytes), std::move(layout.binary)});
    return out;
  }
  if (!layout.binary_path.empty()) out.push_back({layout.binary_path, {}, std::move(layout.binary)});
  out.push_back({options.output_path, std::move(layout.json)});
  return out;
}

Result<std::vector<OutputFile>> writeGltf(const Clip& clip, const GltfAsset* base, const GltfWriteOptions& options, Warnings* warnings) {
  Result<GltfLayout> layout = layOutGltf(clip, {}, base, nullptr, options, warnings);
  if (!layout.ok()) return layout.status();
  return gltfFiles(std::move(layout).value(), options);
}

bool sameGltfChannel(const Track& a, const Track& b) {
  return a.target == b.target && a.node == b.node && a.animation == b.animation && a.source_animation == b.source_animation &&
         a.source_channel == b.source_channel && a.path == b.path && a.interpolation == b.interpolation;
}

Status bindTracksToNodes(Clip& clip, const GltfAsset& asset) {
  std::map<std::string, std::vector<int>> by_name;
  for (size_t n = 0; n < nodeCount(asset); ++n) by_name[nodeName(asset, n)].push_back(static_cast<int>(n));
  std::vector<std::string> unknown;
  for (Track& track : clip.tracks) {
    if (track.target.empty()) {
      if (track.node < 0 || static_cast<size_t>(track.node) >= nodeCount(asset)) unknown.push_back("#" + std::to_string(track.node));
      continue;
    }
    auto it = by_name.find(track.target);
    if (it == by_name.end()) {
      if (std::find(unknown.begin(), unknown.end(), track.target) == unknown.end()) unknown.push_back(track.target);
      continue;
    }
    if (it->second.size() > 1) {
      return invalidInput("", "target \"" + track.target + "\" is ambiguous: " + std::to_string(it->second.size()) + " nodes have that name");
    }
    track.node = it->second[0];
  }
  if (!unknown.empty()) {
    std::string list;
    for (const std::string& name : unknown) list += (list.empty() ? "" : ", ") + ("\"" + name + "\"");
    return invalidInput("", "no node named " + list + " in the asset");
  }
  return Status::success();
}

}  // namespace rotkey::io
