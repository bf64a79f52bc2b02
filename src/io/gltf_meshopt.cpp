#include "gltf_meshopt.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <cstring>

#include "rotkey/io/xyzw.hpp"
#include "rotkey/snorm16.hpp"

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

uint64_t sizeOf(const json& object, const char* key) {
  auto it = object.find(key);
  return it != object.end() && it->is_number_unsigned() ? it->get<uint64_t>() : 0;
}

bool isFallback(const json& buffer) {
  if (!buffer.is_object() || !buffer.contains("extensions") || !buffer["extensions"].is_object()) return false;
  for (const char* name : kMeshoptExtensions) {
    auto it = buffer["extensions"].find(name);
    if (it != buffer["extensions"].end() && it->is_object() && it->value("fallback", false) == true) return true;
  }
  return false;
}

// Decodes one compressed view into `out` (count × stride bytes): the stream, then the filter.
Status decodeView(const json& ext, const unsigned char* source, size_t source_size, uint64_t count, uint64_t stride, unsigned char* out,
                  const std::string& where) {
  const std::string mode = ext.value("mode", std::string());
  const std::string filter = ext.value("filter", std::string("NONE"));
  if (mode != "ATTRIBUTES" && filter != "NONE") return invalidInput(where, "filter " + filter + " is only for mode ATTRIBUTES");
  int failed = 0;
  if (mode == "ATTRIBUTES") {
    if (stride == 0 || stride % 4 != 0 || stride > 256) return invalidInput(where, "byteStride " + std::to_string(stride) + " is not a multiple of 4 up to 256");
    if ((filter == "OCTAHEDRAL" && stride != 4 && stride != 8) || (filter == "QUATERNION" && stride != 8)) {
      return invalidInput(where, "filter " + filter + " does not allow byteStride " + std::to_string(stride));
    }
    if (filter != "NONE" && filter != "OCTAHEDRAL" && filter != "QUATERNION" && filter != "EXPONENTIAL") {
      return invalidInput(where, "unknown filter " + filter);
    }
    // A vertex stream begins with 0xA0 and its codec version: gltfpack 1.x writes version 1 for
    // KHR_meshopt_compression and -cz, which meshoptimizer 0.18 does not know.
    if (source_size > 0 && (source[0] & 0xF0) == 0xA0 && (source[0] & 0x0F) > 0) {
      return invalidInput(where, "the data is in version " + std::to_string(source[0] & 0x0F) +
                                     " of meshoptimizer's vertex codec; this rotkey decodes version 0 (meshoptimizer 0.18, Debian 12's): "
                                     "write it with gltfpack -cc and EXT_meshopt_compression");
    }
    failed = meshopt_decodeVertexBuffer(out, count, stride, source, source_size);
    if (failed == 0 && filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out, count, stride);
    if (failed == 0 && filter == "QUATERNION") meshopt_decodeFilterQuat(out, count, stride);
    if (failed == 0 && filter == "EXPONENTIAL") meshopt_decodeFilterExp(out, count, stride);
  } else if (mode == "TRIANGLES" || mode == "INDICES") {
    if (stride != 2 && stride != 4) return invalidInput(where, "byteStride " + std::to_string(stride) + " is not 2 or 4 for mode " + mode);
    if (mode == "TRIANGLES" && count % 3 != 0) return invalidInput(where, "count " + std::to_string(count) + " is not a multiple of 3 for mode TRIANGLES");
    failed = mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(out, count, stride, source, source_size)
                                 : meshopt_decodeIndexSequence(out, count, stride, source, source_size);
  } else {
    return invalidInput(where, "unknown mode \"" + mode + "\" (use ATTRIBUTES, TRIANGLES or INDICES)");
  }
  if (failed != 0) return invalidInput(where, "the compressed data does not decode (meshoptimizer error " + std::to_string(failed) + ")");
  return Status::success();
}

}  // namespace

const char* meshoptExtensionOf(const json& view) {
  if (!view.is_object() || !view.contains("extensions") || !view["extensions"].is_object()) return nullptr;
  for (const char* name : kMeshoptExtensions) {
    if (view["extensions"].contains(name)) return name;
  }
  return nullptr;
}

std::vector<size_t> meshoptFallbackBuffers(const json& document) {
  std::vector<size_t> fallbacks;
  auto buffers = document.find("buffers");
  if (buffers == document.end() || !buffers->is_array()) return fallbacks;
  for (size_t n = 0; n < buffers->size(); ++n) {
    const json& buffer = (*buffers)[n];
    if (isFallback(buffer) && !buffer.contains("uri")) fallbacks.push_back(n);
  }
  return fallbacks;
}

Status decodeMeshoptFallbacks(const json& document, const std::vector<size_t>& fallbacks, size_t max_bytes, std::vector<SharedBytes>& buffers) {
  if (fallbacks.empty()) return Status::success();
  const json& declared = document["buffers"];
  std::vector<std::vector<unsigned char>> decoded(buffers.size());
  uint64_t total = 0;
  for (size_t f : fallbacks) {
    const uint64_t length = sizeOf(declared[f], "byteLength");
    total += length;
    if (total > max_bytes) {
      return invalidInput("buffers[" + std::to_string(f) + "]", "meshopt fallback buffers add up to more than the " +
                                                                    std::to_string(max_bytes >> 20) + " MiB rotkey decodes (ROTKEY_MAX_BUFFER_MIB)");
    }
    decoded[f].assign(static_cast<size_t>(length), 0);
  }
  const json& views = document.value("bufferViews", json::array());
  for (size_t v = 0; v < views.size(); ++v) {
    const json& view = views[v];
    const char* name = meshoptExtensionOf(view);
    const size_t buffer = static_cast<size_t>(sizeOf(view, "buffer"));
    if (name == nullptr || buffer >= decoded.size() || !std::count(fallbacks.begin(), fallbacks.end(), buffer)) continue;
    const std::string where = "bufferViews[" + std::to_string(v) + "].extensions." + name;
    const json& ext = view["extensions"][name];
    if (!ext.is_object()) return invalidInput(where, "must be an object");
    const uint64_t count = sizeOf(ext, "count"), stride = sizeOf(ext, "byteStride");
    const uint64_t offset = sizeOf(view, "byteOffset"), length = sizeOf(view, "byteLength");
    if (count == 0 || stride == 0 || count > length / stride) {
      return invalidInput(where, "count " + std::to_string(count) + " of byteStride " + std::to_string(stride) + " does not fit the view's " +
                                     std::to_string(length) + " bytes");
    }
    if (offset > decoded[buffer].size() || length > decoded[buffer].size() - offset) {
      return invalidInput("bufferViews[" + std::to_string(v) + "]", "runs past the end of buffer " + std::to_string(buffer));
    }
    const size_t source = static_cast<size_t>(sizeOf(ext, "buffer"));
    const uint64_t source_offset = sizeOf(ext, "byteOffset"), source_length = sizeOf(ext, "byteLength");
    if (source >= buffers.size() || std::count(fallbacks.begin(), fallbacks.end(), source)) {
      return invalidInput(where, "buffer " + std::to_string(source) + " is not a buffer with data");
    }
    if (source_offset > buffers[source].size() || source_length > buffers[source].size() - source_offset) {
      return invalidInput(where, "the compressed bytes run past the end of buffer " + std::to_string(source));
    }
    Status done = decodeView(ext, buffers[source].data() + source_offset, static_cast<size_t>(source_length), count, stride,
                             decoded[buffer].data() + offset, where);
    if (!done.ok()) return done;
  }
  for (size_t f : fallbacks) buffers[f] = SharedBytes(std::move(decoded[f]));
  return Status::success();
}

std::vector<int16_t> filterMeshoptQuaternions(const float* xyzw, size_t count, int bits) {
  std::vector<int16_t> filtered(count * 4);
  meshopt_encodeFilterQuat(filtered.data(), count, 4 * sizeof(int16_t), bits, xyzw);
  return filtered;
}

std::vector<float> xyzwFloats(const std::vector<Quat>& keys) {
  std::vector<float> xyzw(4 * keys.size());
  for (size_t k = 0; k < keys.size(); ++k) xyzwFromQuat(keys[k], &xyzw[4 * k]);
  return xyzw;
}

void meshoptQuatRoundTrip(const std::vector<Quat>& units, int bits, std::vector<Quat>& decoded) {
  std::vector<int16_t> played = filterMeshoptQuaternions(xyzwFloats(units).data(), units.size(), bits);
  meshopt_decodeFilterQuat(played.data(), units.size(), 4 * sizeof(int16_t));
  decoded.resize(units.size());
  for (size_t k = 0; k < units.size(); ++k) {
    const int16_t* c = &played[4 * k];
    decoded[k] = Quat(fromSnorm16(c[3]), fromSnorm16(c[0]), fromSnorm16(c[1]), fromSnorm16(c[2]));
  }
}

std::vector<uint32_t> filterMeshoptExponential(const float* xyz, size_t count, int bits) {
  std::vector<uint32_t> filtered(count * 3);
  meshopt_encodeFilterExp(filtered.data(), count, 3 * sizeof(float), bits, xyz);
  return filtered;
}

void meshoptExponentialRoundTrip(const std::vector<double>& values, int bits, std::vector<double>& decoded) {
  std::vector<float> floats(values.begin(), values.end());
  std::vector<uint32_t> played = filterMeshoptExponential(floats.data(), floats.size() / 3, bits);
  meshopt_decodeFilterExp(played.data(), floats.size() / 3, 3 * sizeof(float));
  decoded.resize(values.size());
  for (size_t k = 0; k < played.size(); ++k) {
    float f;
    std::memcpy(&f, &played[k], sizeof f);
    decoded[k] = f;
  }
}

std::vector<unsigned char> encodeMeshoptAttributes(const unsigned char* data, size_t count, size_t stride) {
  meshopt_encodeVertexVersion(0);
  std::vector<unsigned char> encoded(meshopt_encodeVertexBufferBound(count, stride));
  encoded.resize(meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), data, count, stride));
  return encoded;
}

}  // namespace rotkey::io
