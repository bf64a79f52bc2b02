// Writing a clip in the output's format, shared by the subcommands that produce files.
#pragma once

#include <string>

#include "rotkey/io/file.hpp"
#include "rotkey/io/format.hpp"
#include "rotkey/io/gltf.hpp"
#include "rotkey/io/json.hpp"
#include "rotkey/track.hpp"

namespace rotkey::cli {

struct OutputRequest {
  std::string path;  // "-" for standard output
  io::Format format;
  std::shared_ptr<io::GltfAsset> asset;  // glTF output: the asset to write the tracks into
  io::JsonWriteOptions json;
  bool embed = false;
  bool quantize = false;  // glTF: rotations as normalised SHORT (io::GltfWriteOptions::quantize_rotations)
  bool compress = false;  // glTF: animation data in EXT_meshopt_compression (io::GltfWriteOptions::compress)
};

// The files a clip becomes in the request's format (a .gltf may bring a .bin). Errors:
// kInvalidInput for tracks glTF cannot hold (named), kUsage for BVH.
Result<std::vector<io::OutputFile>> clipFiles(const Clip& clip, const OutputRequest& request, Warnings* warnings);
// What glTF output of the request is written with.
io::GltfWriteOptions gltfWriteOptions(const OutputRequest& request);

// Serialises and writes atomically. Errors: kInvalidInput for tracks glTF cannot hold (named),
// kOutputFailed when writing fails.
Status writeClip(const Clip& clip, const OutputRequest& request, Warnings* warnings);

}  // namespace rotkey::cli
