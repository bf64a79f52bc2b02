// libFuzzer target: the glTF/GLB reader (tinygltf and rotkey's own checks), then writing the
// asset back as a GLB. Inputs starting "glTF" are read as GLB, others as .gltf JSON. The input
// lives in a folder that does not exist, so buffer URIs never reach real files.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "rotkey/io/gltf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<unsigned char> bytes(data, data + size);
  rotkey::io::GltfReadOptions options;
  options.binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  options.path = options.binary ? "/nonexistent-rotkey-fuzz/in.glb" : "/nonexistent-rotkey-fuzz/in.gltf";
  options.max_buffer_bytes = size_t(64) << 20;
  rotkey::Result<rotkey::io::GltfInput> input = rotkey::io::readGltf(rotkey::io::SharedBytes(std::move(bytes)), options);
  if (!input.ok()) return 0;
  rotkey::Warnings warnings;
  (void)rotkey::io::writeGltf(input.value().clip, input.value().asset.get(), {"/nonexistent-rotkey-fuzz/out.glb", true, false}, &warnings);
  return 0;
}
