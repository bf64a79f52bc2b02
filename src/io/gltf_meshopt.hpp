// Inside src/io: bufferViews compressed with EXT_meshopt_compression (or its successor
// KHR_meshopt_compression), as gltfpack -c/-cc writes them. A compressed view's own buffer is
// then a fallback buffer, declared with no data; reading fills each such buffer with what its
// views decode to, at their own offsets, which is what the fallback stands for. Every other
// reader of the asset then sees plain bufferViews. Decoding is meshoptimizer's own.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rotkey/io/shared_bytes.hpp"
#include "rotkey/quat.hpp"
#include "rotkey/status.hpp"

namespace rotkey::io {

// The names of the extension, as EXT_ and as its successor KHR_.
constexpr const char* kMeshoptExtensions[] = {"EXT_meshopt_compression", "KHR_meshopt_compression"};

// The meshopt extension of a bufferView ("EXT_meshopt_compression" or "KHR_meshopt_compression"),
// or nullptr.
const char* meshoptExtensionOf(const nlohmann::ordered_json& view);

// The buffers declared as meshopt fallbacks that carry no data of their own (no uri).
std::vector<size_t> meshoptFallbackBuffers(const nlohmann::ordered_json& document);

// Fills `buffers[f]` for each f in `fallbacks` with the decoded views that lie in it. The
// compressed bytes must be in buffers that are not fallbacks. Errors (kInvalidInput, naming the
// bufferView): ranges past their buffers, a count or byteStride the mode does not allow, an
// unknown mode or filter, a stream the decoder refuses; fallbacks past `max_bytes` in all.
// Cost: one pass over the compressed bytes, and the decoded size in memory.
Status decodeMeshoptFallbacks(const nlohmann::ordered_json& document, const std::vector<size_t>& fallbacks, size_t max_bytes,
                              std::vector<SharedBytes>& buffers);

// `count` elements of `stride` bytes (a multiple of 4, at most 256) in meshoptimizer's vertex
// codec (version 0, which every decoder reads), for a view in ATTRIBUTES mode.
std::vector<unsigned char> encodeMeshoptAttributes(const unsigned char* data, size_t count, size_t stride);

// Quaternions as float32 x, y, z, w, four numbers a key, as the filter takes them.
std::vector<float> xyzwFloats(const std::vector<Quat>& keys);

// `count` unit quaternions (x, y, z, w float32) through the QUATERNION filter at `bits`: 4 shorts
// each, for the vertex codec (encodeMeshoptAttributes, stride 8) of a view whose filter is
// QUATERNION. The bits are stored in each element, so elements of any bits share a view.
std::vector<int16_t> filterMeshoptQuaternions(const float* xyzw, size_t count, int bits);

// Unit quaternions through meshoptimizer's QUATERNION filter at `bits` (4 to 16) and back, as a
// player decodes them: what the filter stores of each, exactly (not normalised).
void meshoptQuatRoundTrip(const std::vector<Quat>& units, int bits, std::vector<Quat>& decoded);

// `count` vectors of three float32 through meshoptimizer's EXPONENTIAL filter with `bits` of
// mantissa (1 to 24) and an exponent shared by each vector's components: 3 words each, for the
// vertex codec (stride 12) of a view whose filter is EXPONENTIAL. Elements of any bits share a
// view (each stores its exponent).
std::vector<uint32_t> filterMeshoptExponential(const float* xyz, size_t count, int bits);

// Vectors of three (`values`, three numbers a vector) as float32 through the EXPONENTIAL filter
// at `bits` and back, as a player decodes them, into `decoded`.
void meshoptExponentialRoundTrip(const std::vector<double>& values, int bits, std::vector<double>& decoded);

}  // namespace rotkey::io
