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
  size_t glb_json_bytes = 0;  // io::GltfWriteOptions'
};

// The files a clip becomes in the request's format (a .gltf may bring a .bin). For glTF, `keys`
// may hold every track's keys encoded already (io::encodeGltfKeys); the writer then takes the
// request's asset, releasing its buffers early if it is the only owner left; keys with values
// later need `places` (io::writeGltf's). Errors: kInvalidInput for tracks glTF cannot hold (named).
Result<std::vector<io::OutputFile>> clipFiles(const Clip& clip, OutputRequest request, Warnings* warnings,
                                              std::vector<io::GltfKeys> keys = {}, std::vector<std::optional<io::GltfPlace>>* places = nullptr);

// Serialises and writes atomically. Errors: kInvalidInput for tracks glTF cannot hold (named),
// kOutputFailed when writing fails.
Status writeClip(const Clip& clip, const OutputRequest& request, Warnings* warnings);

}  // namespace rotkey::cli
