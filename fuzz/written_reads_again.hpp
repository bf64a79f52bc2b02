// For the fuzz targets: what rotkey writes, rotkey reads. A GLB or JSON text written from a
// clip some reader accepted, then refused by rotkey's own readers, aborts (a translation of
// 1e39 was once stored as float32 Infinity; a Latin-1 BVH name once aborted the writer).
#pragma once

#include <cstdlib>
#include <utility>
#include <vector>

#include "rotkey/io/gltf.hpp"
#include "rotkey/io/json.hpp"

namespace rotkey::fuzz {

// `clip` as a GLB (into `base` when given) must read back, when the writer takes it; as JSON
// keyframes, always.
inline void checkWrittenReadsAgain(const Clip& gltf_clip, const io::GltfAsset* base, const Clip& json_clip) {
  Warnings warnings;
  Result<std::vector<io::OutputFile>> glb = io::writeGltf(gltf_clip, base, {"/nonexistent-rotkey-fuzz/out.glb", true, false}, &warnings);
  if (glb.ok()) {
    const io::OutputFile& out = glb.value().front();
    std::vector<unsigned char> bytes(out.bytes.begin(), out.bytes.end());
    for (const io::SharedBytes& piece : out.tail) bytes.insert(bytes.end(), piece.data(), piece.data() + piece.size());
    io::GltfReadOptions options;
    options.binary = true;
    options.path = "/nonexistent-rotkey-fuzz/out.glb";
    if (!io::readGltf(io::SharedBytes(std::move(bytes)), options).ok()) std::abort();
  }
  if (!io::readKeyframesJson(io::writeKeyframesJson(json_clip, {}), &warnings).ok()) std::abort();
}

}  // namespace rotkey::fuzz
