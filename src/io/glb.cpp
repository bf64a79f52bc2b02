#include "rotkey/io/glb.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace rotkey::io {
namespace {

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

uint32_t readU32(std::string_view bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;  // GLB is little-endian, as is every machine rotkey builds for
}

void appendU32(std::string& out, uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

}  // namespace

Result<GlbChunks> parseGlb(std::string_view bytes) {
  if (bytes.size() < 12) return invalidInput("GLB header", "file has " + std::to_string(bytes.size()) + " bytes, a GLB header needs 12");
  if (readU32(bytes, 0) != kMagic) return invalidInput("GLB header", "wrong magic (not a binary glTF file)");
  if (readU32(bytes, 4) != 2) return invalidInput("GLB header", "unsupported GLB version " + std::to_string(readU32(bytes, 4)) + " (rotkey reads glTF 2.0)");
  const uint32_t length = readU32(bytes, 8);
  if (length != bytes.size()) {
    return invalidInput("GLB header", "declares " + std::to_string(length) + " bytes, the file has " + std::to_string(bytes.size()));
  }
  GlbChunks chunks;
  size_t at = 12;
  for (int index = 0; at < bytes.size(); ++index) {
    const std::string where = "GLB chunk " + std::to_string(index);
    if (bytes.size() - at < 8) return invalidInput(where, "truncated chunk header");
    const uint32_t chunk_length = readU32(bytes, at);
    const uint32_t type = readU32(bytes, at + 4);
    at += 8;
    if (chunk_length > bytes.size() - at) {
      return invalidInput(where, "declares " + std::to_string(chunk_length) + " bytes, only " + std::to_string(bytes.size() - at) + " remain");
    }
    const std::string_view data = bytes.substr(at, chunk_length);
    at += chunk_length;
    if (index == 0) {
      if (type != kJsonChunk) return invalidInput(where, "the first chunk must be JSON");
      chunks.json = data;
    } else if (index == 1 && type == kBinChunk) {
      chunks.bin = data;
      chunks.has_bin = true;
    } else if (type == kJsonChunk || type == kBinChunk) {
      return invalidInput(where, "a second JSON or BIN chunk");
    }
    // Chunks of other types are to be ignored (glTF 2.0 §4.4.3.1).
  }
  if (chunks.json.empty()) return invalidInput("GLB", "no JSON chunk");
  return chunks;
}

std::string makeGlbHead(const std::string& json, size_t bin_size, size_t json_bytes) {
  const size_t json_padded = (std::max(json.size(), json_bytes) + 3) & ~size_t(3);
  const size_t bin_padded = (bin_size + 3) & ~size_t(3);
  const size_t total = 12 + 8 + json_padded + (bin_size == 0 ? 0 : 8 + bin_padded);
  std::string out;
  out.reserve(12 + 8 + json_padded + 8);
  appendU32(out, kMagic);
  appendU32(out, 2);
  appendU32(out, static_cast<uint32_t>(total));
  appendU32(out, static_cast<uint32_t>(json_padded));
  appendU32(out, kJsonChunk);
  out += json;
  out.append(json_padded - json.size(), ' ');
  if (bin_size > 0) {
    appendU32(out, static_cast<uint32_t>(bin_padded));
    appendU32(out, kBinChunk);
  }
  return out;
}

}  // namespace rotkey::io
