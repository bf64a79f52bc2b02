// Inside src/io: the layout of a glTF output, which writeGltf and GltfStreamWriter share. One
// function lays out the document and the binary; the two writers only differ in when the
// keys' bytes come (all before, or as each channel is done).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotkey/io/file.hpp"
#include "rotkey/io/gltf.hpp"
#include "rotkey/io/shared_bytes.hpp"
#include "rotkey/status.hpp"
#include "rotkey/track.hpp"

namespace rotkey::io {

// A track's keys as glTF stores them: float32 times, and float32 values (x, y, z, w per
// rotation key; for CUBICSPLINE in-tangent, value, out-tangent per key). Tracks whose keys come
// at the same times (an animation's resampling grid) share them, and so one accessor.
struct GltfKeys {
  std::shared_ptr<const std::vector<float>> times;
  std::vector<float> values;
  // Instead of values, for rotations stored as normalised SHORT (quantize_rotations); with
  // filter_bits, what meshoptimizer's QUATERNION filter makes of them at those bits.
  std::vector<int16_t> shorts;
  int filter_bits = 0;  // with compress; 0 for none
  // Instead of values, for translations and scales with filter_bits: what meshoptimizer's
  // EXPONENTIAL filter makes of them, 3 words a key (written with compress only).
  std::vector<uint32_t> exponential;
  // Instead of either: how many bytes of values the layout leaves room for, to be written into
  // the output file later (SharedBytes::reserved).
  size_t reserved_bytes = 0;
  bool reserved_shorts = false;  // those bytes are normalised SHORT
  // hashGltfTimes(*times), where the encoder made the times (and had them in cache); else 0.
  uint64_t times_hash = 0;

  size_t valueCount() const { return values.size() + shorts.size(); }
  size_t valueBytes() const { return values.size() * sizeof(float) + shorts.size() * sizeof(int16_t); }
  const void* valueData() const { return shorts.empty() ? static_cast<const void*>(values.data()) : shorts.data(); }
};

// Whether the writer stores `track`'s values as normalised SHORT under `options`: rotations but
// CUBICSPLINE's, and weights whose values are all in [-1, 1].
bool storesShorts(const Track& track, const GltfWriteOptions& options);

// Encodes one track; `shared`: times to take instead of the track's own when they are the same.
// Errors: a value past float32, two times float32 cannot tell apart.
// `shorts`: storesShorts' answer for the track; `filter_bits`: the QUATERNION filter's bits
// for a compressed output (the track's ResampleReport::storage_precision), or 0.
Result<GltfKeys> encodeGltfKeys(const Track& track, const SharedGltfTimes* shared = nullptr, bool shorts = false, int filter_bits = 0);
// A hash of float32 times, equal for lists that compare equal (0 and −0 alike); never 0.
uint64_t hashGltfTimes(const std::vector<float>& times);

// The output asset before it becomes files: its JSON and the pieces of its one buffer.
struct GltfLayout {
  std::string json;                    // .glb: compact; .gltf: indented, with a final newline
  std::vector<SharedBytes> binary;     // each piece 4-byte aligned; the last pads the buffer
  uint64_t binary_bytes = 0;           // their sum (the buffer's byteLength)
  std::string binary_path;             // the GLB, or the .bin beside a .gltf; empty when embedded
  // Per track, when its values are later (GltfKeys::reserved_bytes): the piece left for them.
  std::vector<std::optional<size_t>> later_pieces;
  // With compress: the animation data's bytes as a player decodes them, and as stored.
  std::pair<uint64_t, uint64_t> compressed;
};

// Lays out `clip` as writeGltf's comment says. `keys[n]`, if given, are clip.tracks[n]'s,
// encoded (the tracks' own keys may then be empty); without, each track is encoded as it is laid
// out. `releasable`: `base` when the caller hands its ownership over; if it is then the only
// owner, the asset's buffers are released once what the output keeps of them is copied.
// Errors: as writeGltf's; later values for an output whose binary is not a file of its own.
Result<GltfLayout> layOutGltf(const Clip& clip, std::vector<GltfKeys> keys, const GltfAsset* base, std::shared_ptr<GltfAsset> releasable,
                              const GltfWriteOptions& options, Warnings* warnings);

// The files of a layout: a GLB whose JSON chunk is padded with spaces to at least
// `glb_json_bytes` (a reserve laid out before the JSON was known), or a .gltf and its .bin.
std::vector<OutputFile> gltfFiles(GltfLayout layout, const GltfWriteOptions& options, size_t glb_json_bytes = 0);

// Whether the layout of `a` and `b` is the same but for their keys: it compares all that the
// writer reads of a track besides them.
bool sameGltfChannel(const Track& a, const Track& b);

}  // namespace rotkey::io
