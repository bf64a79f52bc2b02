#include "output.hpp"

namespace rotkey::cli {

Result<std::vector<io::OutputFile>> clipFiles(const Clip& clip, OutputRequest request, Warnings* warnings,
                                              std::vector<io::GltfKeys> keys, std::vector<std::optional<io::GltfPlace>>* places) {
  if (request.format == io::Format::kJson) {
    std::vector<io::OutputFile> files;  // moved in: a braced list would copy the text
    files.push_back({request.path, io::writeKeyframesJson(clip, request.json)});
    return files;
  }
  if (request.format == io::Format::kBvh) return Status{Code::kUsage, "", "rotkey reads BVH but does not write it"};
  io::GltfWriteOptions options{request.path, request.format == io::Format::kGlb, request.embed, request.glb_json_bytes};
  if (!keys.empty()) return io::writeGltf(clip, std::move(keys), std::move(request.asset), options, warnings, places);
  return io::writeGltf(clip, request.asset.get(), options, warnings);
}

Status writeClip(const Clip& clip, const OutputRequest& request, Warnings* warnings) {
  Result<std::vector<io::OutputFile>> files = clipFiles(clip, request, warnings);
  if (!files.ok()) return files.status();
  return io::writeOutputs(files.value());
}

}  // namespace rotkey::cli
