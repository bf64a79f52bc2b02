// Inside src/io: what a read glTF asset keeps for writing it back.
#pragma once

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rotkey/io/gltf.hpp"
#include "rotkey/io/shared_bytes.hpp"
#include "rotkey/status.hpp"

namespace rotkey::io {

using Bytes = std::vector<unsigned char>;

struct GltfAsset {
  nlohmann::ordered_json document;  // the JSON as read, untouched, keys in file order
  std::vector<SharedBytes> buffers;  // the data of every buffer, as loaded (a GLB's BIN: a view of the file)
  std::string folder;          // the input's folder, for external images
  bool allow_outside_paths = false;  // as read: whether an image outside `folder` may be read
  // Channels rotkey does not turn into tracks (no node, or a path such as KHR_animation_pointer's
  // "pointer"): written back as they were, with their samplers' accessors.
  struct PassThrough {
    int animation;
    int channel;
  };
  std::vector<PassThrough> pass_through;
};

// Accessor contents: count elements of `components` numbers each (normalised integers decoded
// as glTF 2.0 §3.11 says, sparse substitution applied). Plain FLOAT accessors, most of every
// file, are not copied: their elements are read from the buffer where they are, so that ten
// million keys are not first written out as doubles.
struct AccessorValues {
  size_t count = 0;
  int components = 0;
  int component_type = 0;
  bool normalized = false;
  std::vector<double> values;             // decoded, unless `floats` is set
  const unsigned char* floats = nullptr;  // FLOAT, not sparse: element 0 in the buffer
  uint64_t stride = 0;                    // bytes from one element of `floats` to the next
  const SharedBytes* buffer = nullptr;    // where `floats` lie

  // The caller has what it needs of the elements: see SharedBytes::dropPages.
  void dropPages() const {
    if (floats != nullptr) buffer->dropPages(floats, (count - 1) * stride + sizeof(float) * components);
  }

  // The caller has what it needs of element k, and of no other yet: see SharedBytes::dropPagesAround.
  void doneWithElement(size_t k) const {
    if (floats != nullptr) buffer->dropPagesAround(floats + k * stride);
  }

  // Element k's components into out[0..components).
  void element(size_t k, double* out) const {
    if (floats == nullptr) {
      for (int c = 0; c < components; ++c) out[c] = values[k * components + c];
      return;
    }
    float stored[16];
    std::memcpy(stored, floats + k * stride, sizeof(float) * components);
    for (int c = 0; c < components; ++c) out[c] = stored[c];
  }
  // Elements [begin, begin + n) into out, n × N numbers, for a caller that knows the accessor
  // has N components: fixed-size copies, and the question of where they lie asked once.
  template <int N>
  void elements(size_t begin, size_t n, double* out) const {
    if (floats == nullptr) {
      std::copy_n(values.data() + begin * N, n * N, out);
      return;
    }
    const unsigned char* from = floats + begin * stride;
    for (size_t i = 0; i < n; ++i, from += stride) {
      float stored[N];
      std::memcpy(stored, from, sizeof(stored));
      for (int c = 0; c < N; ++c) out[i * N + c] = stored[c];
    }
  }
  // Every number, decoded, count × components.
  std::vector<double> decoded() const {
    if (floats == nullptr) return values;
    std::vector<double> all(count * components);
    for (size_t k = 0; k < count; ++k) element(k, &all[k * components]);
    return all;
  }
};

// Reads accessor `index` for the glTF place `where`, checking every index, type, offset,
// stride and length against the bytes present before allocating. `allowed_types` lists the
// accepted component types; `type` is the accessor type name ("SCALAR", "VEC3", "VEC4").
Result<AccessorValues> readAccessor(const nlohmann::ordered_json& document, const std::vector<SharedBytes>& buffers,
                                    const nlohmann::ordered_json& index, const std::string& where,
                                    const char* type, std::initializer_list<int> allowed_types);

// Checks each accessor's componentType, type and count, which tinygltf refuses without saying
// which accessor: rotkey's message names it.
Status checkAccessorKinds(const nlohmann::ordered_json& document);

// Checks the type of every member rotkey reads or writes back (names, paths, interpolations,
// offsets, flags) against the glTF schema, so a member tinygltf skipped cannot throw later,
// and the members the schema requires where tinygltf would refuse without naming the object.
Status checkPropertyTypes(const nlohmann::ordered_json& document);

// "FLOAT", "SHORT", ... for messages.
const char* componentTypeName(int component_type);

// glTF component types.
constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123,
              kUnsignedInt = 5125, kFloat = 5126;

// A URI that names a file: percent-decoded, refused when absolute or when it climbs out of
// the input's folder (unless allowed). Returns the path relative to that folder.
Result<std::string> resolveRelativeUri(const std::string& uri, const std::string& where,
                                       bool allow_outside_paths);
bool isDataUri(const std::string& uri);

// Checks, before anything is read, where every buffer's bytes come from: a file URI must be one
// rotkey may read (see resolveRelativeUri) and exist; a data: URI must be base64; each must hold
// exactly the buffer's byteLength (as tinygltf demands); and all of them together at most `max_bytes`. Image URIs get the
// path check only (images pass through unread).
Status checkBufferSources(const nlohmann::ordered_json& document, const std::string& folder, bool allow_outside_paths,
                          size_t max_bytes);

}  // namespace rotkey::io
