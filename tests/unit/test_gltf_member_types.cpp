// Every member of an asset that holds each kind of object rotkey reads, replaced in turn by a
// value of every JSON type (or removed): reading it, reading its keys later, and writing it back
// either work or are refused with the glTF place named; nothing throws. A fuzzer found the first
// such member (a node named 5 aborted the reader); this walks all of them.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "rotkey/io/gltf.hpp"

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

// Buffer 0: times 0, 0.5, 1 (bytes 0-11); three rotations (12-59); three weights (60-71);
// one sparse index and its value (72-79).
std::vector<unsigned char> binary() {
  const float floats[] = {0, 0.5f, 1, 0, 0, 0, 1, 0, 0.3826834f, 0, 0.9238795f, 0, 0.7071068f, 0, 0.7071068f, 0, 1, 0.5f};
  std::vector<unsigned char> bytes(sizeof(floats) + 8);
  std::memcpy(bytes.data(), floats, sizeof(floats));
  const uint32_t sparse_index = 1;
  const float sparse_value = 0.25f;
  std::memcpy(bytes.data() + 72, &sparse_index, 4);
  std::memcpy(bytes.data() + 76, &sparse_value, 4);
  return bytes;
}

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t n = 0; n < bytes.size(); n += 3) {
    const size_t left = bytes.size() - n;
    uint32_t group = uint32_t(bytes[n]) << 16;
    if (left > 1) group |= uint32_t(bytes[n + 1]) << 8;
    if (left > 2) group |= bytes[n + 2];
    out += kDigits[group >> 18 & 63];
    out += kDigits[group >> 12 & 63];
    out += left > 1 ? kDigits[group >> 6 & 63] : '=';
    out += left > 2 ? kDigits[group & 63] : '=';
  }
  return out;
}

// Rotation, weights (step, linear and sparse), a channel without a node and one with an
// unknown path; a mesh with a morph target, a skin, an image in a bufferView, a texture, a
// material, a camera, and a second animation (with the sparse weights: one channel a target
// in an animation, as glTF requires).
json asset() {
  return json::parse(R"({
    "asset": {"version": "2.0", "generator": "test"}, "scene": 0, "scenes": [{"nodes": [0, 1], "name": "s"}],
    "nodes": [{"name": "Hips", "children": [1], "rotation": [0, 0, 0, 1]}, {"name": "M", "mesh": 0, "weights": [0], "skin": 0}],
    "meshes": [{"name": "m", "primitives": [{"attributes": {"POSITION": 4}, "targets": [{"POSITION": 4}], "material": 0}], "weights": [0]}],
    "buffers": [{"byteLength": 80}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 12}, {"buffer": 0, "byteOffset": 12, "byteLength": 48},
                    {"buffer": 0, "byteOffset": 60, "byteLength": 12}, {"buffer": 0, "byteOffset": 72, "byteLength": 8}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0.0], "max": [1.0]},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC4", "normalized": false},
                  {"bufferView": 2, "componentType": 5126, "count": 3, "type": "SCALAR"},
                  {"componentType": 5126, "count": 3, "type": "SCALAR", "sparse": {"count": 1,
                   "indices": {"bufferView": 3, "componentType": 5125, "byteOffset": 0}, "values": {"bufferView": 3, "byteOffset": 4}}},
                  {"componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 0]},
                  {"componentType": 5126, "count": 1, "type": "MAT4"}],
    "images": [{"bufferView": 3, "mimeType": "image/png", "name": "i"}], "textures": [{"source": 0, "sampler": 0}],
    "samplers": [{"magFilter": 9729}], "materials": [{"name": "mat", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
    "skins": [{"joints": [0], "inverseBindMatrices": 5}], "cameras": [{"type": "perspective", "perspective": {"yfov": 1, "znear": 0.1}}],
    "extensionsUsed": ["KHR_materials_unlit"], "extras": {"a": 1},
    "animations": [{"name": "A",
                    "samplers": [{"input": 0, "output": 1, "interpolation": "LINEAR"}, {"input": 0, "output": 2, "interpolation": "STEP"}],
                    "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}, {"sampler": 1, "target": {"node": 1, "path": "weights"}},
                                 {"sampler": 0, "target": {"path": "rotation"}}, {"sampler": 0, "target": {"node": 0, "path": "pointer"}}]},
                   {"samplers": [{"input": 0, "output": 1}, {"input": 0, "output": 3}],
                    "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}, {"sampler": 1, "target": {"node": 1, "path": "weights"}}]}]
  })");
}

std::vector<unsigned char> glb(const json& document, const std::vector<unsigned char>& bin) {
  std::string text = document.dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  const uint32_t total = static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.size());
  std::vector<unsigned char> out;
  const auto word = [&](uint32_t value) {
    for (int b = 0; b < 4; ++b) out.push_back(static_cast<unsigned char>(value >> (8 * b)));
  };
  word(0x46546C67);
  word(2);
  word(total);
  word(static_cast<uint32_t>(text.size()));
  word(0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  word(static_cast<uint32_t>(bin.size()));
  word(0x004E4942);
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

// The JSON pointer of every value in `value`, containers too, the root excepted.
void collectPointers(const json& value, const json::json_pointer& at, std::vector<json::json_pointer>* out) {
  if (value.is_object()) {
    for (const auto& item : value.items()) {
      out->push_back(at / item.key());
      collectPointers(item.value(), at / item.key(), out);
    }
  } else if (value.is_array()) {
    for (size_t n = 0; n < value.size(); ++n) {
      out->push_back(at / n);
      collectPointers(value[n], at / n, out);
    }
  }
}

// Reads, reads every track's keys from a deferred read, and writes back; true if all worked.
// rotkey's refusals must name their place; tinygltf's ("glTF: ...") name it in their words.
bool readAndWrite(const std::vector<unsigned char>& bytes, bool binary_file, const std::string& what) {
  GltfReadOptions options;
  options.binary = binary_file;
  options.path = binary_file ? "/nonexistent-rotkey-test/in.glb" : "/nonexistent-rotkey-test/in.gltf";
  Result<GltfInput> input = readGltf(SharedBytes(bytes), options);
  if (!input.ok()) {
    const bool from_tinygltf = input.status().message.rfind("glTF: ", 0) == 0;
    EXPECT_TRUE(from_tinygltf || !input.status().where.empty()) << what << ": " << input.status().message;
    return false;
  }
  options.defer_values = true;
  Result<GltfInput> deferred = readGltf(SharedBytes(bytes), options);
  EXPECT_TRUE(deferred.ok()) << what;
  if (deferred.ok()) {
    for (Track& track : deferred.value().clip.tracks) {
      const int width = track.width;  // known before the keys, for an output laid out ahead of them
      Status keys = readDeferredKeys(*deferred.value().asset, track);
      EXPECT_TRUE(keys.ok()) << what << ": " << keys.where << ": " << keys.message;
      if (keys.ok()) {
        EXPECT_EQ(width, track.width) << what << ": " << pathName(track.path);
      }
    }
  }
  Warnings warnings;
  Result<std::vector<OutputFile>> written = writeGltf(input.value().clip, input.value().asset.get(), {"/nonexistent-rotkey-test/out.glb", true, false}, &warnings);
  EXPECT_TRUE(written.ok() || !written.status().where.empty()) << what << ": " << written.status().message;
  return written.ok();
}

TEST(GltfMemberTypes, EveryMemberOfAnyTypeIsReadOrRefusedWithItsPlace) {
  const std::vector<unsigned char> bin = binary();
  json embedded = asset();
  embedded["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bin);
  ASSERT_TRUE(readAndWrite(glb(asset(), bin), true, "the GLB"));
  const std::string text = embedded.dump();
  ASSERT_TRUE(readAndWrite(std::vector<unsigned char>(text.begin(), text.end()), false, "the .gltf"));

  const std::vector<json> replacements = {json(5), json(-1), json(1.5), json(4000000000u), json("x"), json(""),
                                          json::array(), json::array({1}), json::object(), json(nullptr), json(true)};
  std::vector<json::json_pointer> pointers;
  collectPointers(asset(), json::json_pointer(), &pointers);
  size_t refused = 0, mutations = 0;
  for (const json::json_pointer& pointer : pointers) {
    for (size_t r = 0; r <= replacements.size(); ++r) {
      json document = asset();
      std::string what = pointer.to_string();
      if (r == replacements.size()) {
        document[pointer.parent_pointer()].is_object() ? (void)document[pointer.parent_pointer()].erase(pointer.back())
                                                       : (void)document[pointer.parent_pointer()].erase(std::stoul(pointer.back()));
        what += " removed";
      } else {
        document[pointer] = replacements[r];
        what += " = " + replacements[r].dump();
      }
      const bool glb_read = readAndWrite(glb(document, bin), true, what + " (GLB)");
      if (document.contains("buffers") && document["buffers"].is_array() && !document["buffers"].empty() && document["buffers"][0].is_object()) {
        document["buffers"][0]["uri"] = embedded["buffers"][0]["uri"];
      }
      const std::string mutated = document.dump();
      const bool gltf_read = readAndWrite(std::vector<unsigned char>(mutated.begin(), mutated.end()), false, what + " (.gltf)");
      refused += !glb_read + !gltf_read;
      mutations += 2;
    }
  }
  // Most of these break the schema somewhere rotkey reads: the walk reached the checks.
  EXPECT_GT(refused, mutations / 2) << refused << " of " << mutations;
}

}  // namespace
}  // namespace rotkey::io
