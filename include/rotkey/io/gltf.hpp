// glTF 2.0 (.gltf with external or embedded buffers, .glb): animation channels in and out.
//
// Reading keeps the whole asset (its JSON document and buffers) so that writing it back
// changes nothing but the animation channels: meshes, skins, materials, images, cameras,
// extensions and extras survive, and the bytes of replaced animation data are dropped.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotkey/interpolate.hpp"
#include "rotkey/io/file.hpp"
#include "rotkey/io/shared_bytes.hpp"
#include "rotkey/resample.hpp"
#include "rotkey/status.hpp"
#include "rotkey/track.hpp"

namespace rotkey::io {

// The asset a clip was read from; opaque outside src/io.
struct GltfAsset;

// Limits on what a file may make rotkey allocate (a hostile accessor can claim 4 billion
// elements in a few bytes of JSON). Counts are checked against the bytes present before any
// allocation; these cap what sparse accessors, data URIs and buffer files could still claim.
constexpr size_t kMaxAccessorElements = size_t(1) << 28;         // 268M numbers, 2 GiB as doubles
constexpr size_t kDefaultMaxBufferBytes = size_t(4096) << 20;    // buffers from URIs, in total

struct GltfReadOptions {
  std::string path;                  // the input file ("-" for standard input)
  bool binary = false;               // .glb
  bool allow_outside_paths = false;  // read buffers outside the input's folder
  // Check each track's times accessor but leave its keys for readDeferredKeys: a caller that
  // handles tracks one at a time then never holds all of them decoded, and can decode them in
  // parallel. Only the first and last time of each track are read (GltfInput::time_spans).
  bool defer_values = false;
  // What data: URIs and buffer files may hold in total (ROTKEY_MAX_BUFFER_MIB sets it).
  size_t max_buffer_bytes = kDefaultMaxBufferBytes;
};

struct GltfInput {
  Clip clip;  // one track per channel, in animation and channel order
  std::shared_ptr<GltfAsset> asset;
  Warnings warnings;
  // With defer_values: each track's first and last time, in track order (its times are empty).
  std::vector<std::pair<double, double>> time_spans;
};

// `bytes` is the whole file: a GLB's BIN chunk becomes buffer data in place, a view that keeps
// the file's bytes alive. Errors name the glTF place: "animations[1].samplers[4].output: ...".
Result<GltfInput> readGltf(SharedBytes bytes, const GltfReadOptions& options);

// Reads the times and values of a track that readGltf left without them
// (GltfReadOptions::defer_values), with the errors readGltf would have given. Safe to call for
// different tracks of one asset from different threads. With `continuous_signs`, LINEAR and
// STEP rotation keys are also made sign-continuous as they are read, and their report (that
// of makeSignsContinuousReporting) is put there; other tracks leave it empty.
Status readDeferredKeys(const GltfAsset& asset, Track& track, std::optional<SignReport>* continuous_signs = nullptr);
// readDeferredKeys for estimates that need only some of a long track: LINEAR and STEP rotations
// keep their first `most` keys (with their times); *count says how many the track has. The
// errors of the keys read.
Status readDeferredKeyPrefix(const GltfAsset& asset, Track& track, size_t most, size_t* count);
// Of a track readGltf deferred: the index of its sampler's input accessor (tracks with the same
// one have the same times), and its times alone, read into it with readDeferredKeys' errors.
size_t deferredInputAccessor(const GltfAsset& asset, const Track& track);
Status readDeferredTimes(const GltfAsset& asset, Track& track);

struct GltfWriteOptions {
  std::string output_path;  // decides the name of the .bin beside a .gltf; "-" embeds
  bool binary = false;      // .glb
  bool embed = false;       // .gltf with data: URIs instead of a .bin
  // Rotations (but CUBICSPLINE's) as normalised SHORT: keys are written as storedAsSnorm16
  // rounds them, and keys that are its output keep their integers.
  bool quantize_rotations = false;
  // Animation data (times and values) in EXT_meshopt_compression's ATTRIBUTES mode, without a
  // filter: lossless, the extension declared required. The output is then laid out after the
  // channels, as its sizes are known only then.
  bool compress = false;
};

// The files of the output asset: with `base`, a copy of that asset whose animations are
// exactly `clip`'s tracks (grouped by source_animation, then by animation name); without, a
// minimal asset with a scene and one node per target. Rotation tracks must be quaternion
// tracks with step, slerp or cubicspline interpolation, other tracks step, linear or
// cubicspline (expressTrack with OutputKind::kGltf makes them so). The whole output is held
// until it is written; GltfStreamWriter (gltf_stream_writer.hpp) writes it channel by channel.
Result<std::vector<OutputFile>> writeGltf(const Clip& clip, const GltfAsset* base,
                                          const GltfWriteOptions& options, Warnings* warnings);

// How the writer stores rotations under `options` (quantize_rotations: normalised SHORT, at
// precision 16; compress: meshoptimizer's QUATERNION filter at 8 to 16 bits, the precision a
// resampled track reports going to GltfStreamWriter::put); none for float32.
std::optional<RotationStorage> rotationStorage(const GltfWriteOptions& options);
// How the writer stores translations and scales under `options` where a distance bounds them
// (compress: meshoptimizer's EXPONENTIAL filter at 8 to 24 bits of mantissa); none otherwise.
std::optional<VectorStorage> vectorStorage(const GltfWriteOptions& options);

// Times several tracks have (an animation's resampling grid), encoded once: `seconds` and
// their float32 values. The writers share one accessor for them.
struct SharedGltfTimes {
  std::vector<double> seconds;
  std::shared_ptr<const std::vector<float>> floats;
};
// The float32 times of `seconds` for the track named `name`, strictly increasing. Errors: a
// time past float32, two times float32 merges.
Result<std::shared_ptr<const std::vector<float>>> encodeGltfTimes(const std::vector<double>& seconds, const std::string& name);

// For --into: gives every track whose target is a name the index of the node with that name.
// Errors: targets that name no node (all listed), names shared by several nodes.
Status bindTracksToNodes(Clip& clip, const GltfAsset& asset);

// The files the asset reads beside it (external buffers and images), as paths from the working
// folder, each named for messages as "buffers[0] of OWNER (PATH)", OWNER being what the asset
// is to the command ("the input x.gltf"). Buffers are in_place_of OWNER.
std::vector<NamedPath> externalFiles(const GltfAsset& asset, const std::string& owner);
// The same for the .gltf (or, `binary`, .glb) file at `path`, from its JSON alone, without
// loading it; a file that cannot be read or parsed names none (loading it will say why).
std::vector<NamedPath> externalFilesOf(const std::string& path, bool binary, const std::string& owner);

// The .bin a .gltf output at `output_path` writes beside it (unless embedded or on standard output).
std::string gltfBinPath(const std::string& output_path);

// The number of nodes of the asset and the name of one (empty when unnamed).
size_t nodeCount(const GltfAsset& asset);
std::string nodeName(const GltfAsset& asset, size_t node);

// A channel of the asset that is not a node's rotation, translation, scale or weights
// (KHR_animation_pointer's, or one without a node): glTF output keeps it as it was, JSON
// output cannot hold it.
struct PassThroughChannel {
  int animation;
  std::string animation_name;  // empty when unnamed
  int channel;
  std::string target;  // the pointer ("/materials/0/pbrMetallicRoughness/baseColorFactor"), or "path X without a node"
};
std::vector<PassThroughChannel> passThroughChannels(const GltfAsset& asset);

}  // namespace rotkey::io
