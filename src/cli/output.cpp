#include "output.hpp"

namespace rotkey::cli {

io::GltfWriteOptions gltfWriteOptions(const OutputRequest& request) {
  return {request.path, request.format == io::Format::kGlb, request.embed, request.quantize || request.compress, request.compress};
}

Result<std::vector<io::OutputFile>> clipFiles(const Clip& clip, const OutputRequest& request, Warnings* warnings) {
  if (request.format == io::Format::kJson) {
    std::vector<io::OutputFile> files;  // moved in: a braced list would copy the text
    files.push_back({request.path, io::writeKeyframesJson(clip, request.json)});
    return files;
  }
  if (request.format == io::Format::kBvh) return Status{Code::kUsage, "", "rotkey reads BVH but does not write it"};
  return io::writeGltf(clip, request.asset.get(), gltfWriteOptions(request), warnings);
}

Status writeClip(const Clip& clip, const OutputRequest& request, Warnings* warnings) {
  Result<std::vector<io::OutputFile>> files = clipFiles(clip, request, warnings);
  if (!files.ok()) return files.status();
  return io::writeOutputs(files.value());
}

}  // namespace rotkey::cli
