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
#include "rotkey/status.hpp"

namespace rotkey::io {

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

}  // namespace rotkey::io
