// The GLB container (glTF 2.0 §4.4): a 12-byte header, a JSON chunk, an optional BIN chunk.
#pragma once

#include <string>
#include <string_view>

#include "rotkey/status.hpp"

namespace rotkey::io {

struct GlbChunks {
  std::string_view json;
  std::string_view bin;  // empty when there is no BIN chunk
  bool has_bin = false;
};

// Checks magic, version, declared total length against the bytes present, and every chunk
// length before reading it. The views point into `bytes`.
Result<GlbChunks> parseGlb(std::string_view bytes);

// Header, the JSON chunk padded with spaces (to a multiple of 4 bytes, and to at least
// `json_bytes`), and the BIN chunk's header (if bin_size > 0): what comes before the BIN
// data, which must follow padded to a multiple of 4 bytes.
std::string makeGlbHead(const std::string& json, size_t bin_size, size_t json_bytes = 0);

}  // namespace rotkey::io
