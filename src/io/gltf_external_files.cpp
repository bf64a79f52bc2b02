// The files a glTF asset names beside it, and the one its output writes beside it.
#include <filesystem>

#include "gltf_asset.hpp"
#include "rotkey/io/glb.hpp"

namespace rotkey::io {
namespace {

std::vector<NamedPath> listExternalFiles(const nlohmann::ordered_json& document, const std::string& folder,
                                         const std::string& owner) {
  std::vector<NamedPath> files;
  for (const char* kind : {"buffers", "images"}) {
    auto list = document.find(kind);
    if (list == document.end() || !list->is_array()) continue;
    for (size_t n = 0; n < list->size(); ++n) {
      const auto& item = (*list)[n];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (isDataUri(uri)) continue;
      const std::string where = std::string(kind) + "[" + std::to_string(n) + "]";
      Result<std::string> relative = resolveRelativeUri(uri, where + ".uri", true);
      if (!relative.ok()) continue;  // names no file rotkey would read
      const std::string path = folder == "." ? relative.value() : (std::filesystem::path(folder) / relative.value()).string();
      const bool buffer = std::string(kind) == "buffers";
      files.push_back({path, where + " of " + owner + " (" + path + ")", buffer ? owner : std::string()});
    }
  }
  return files;
}

}  // namespace

std::string gltfBinPath(const std::string& output_path) {
  const std::filesystem::path path(output_path);
  return (path.parent_path() / (path.stem().string() + ".bin")).string();
}

std::vector<NamedPath> externalFiles(const GltfAsset& asset, const std::string& owner) {
  return listExternalFiles(asset.document, asset.folder, owner);
}

std::vector<NamedPath> externalFilesOf(const std::string& path, bool binary, const std::string& owner) {
  Result<SharedBytes> bytes = readInputShared(path);
  if (!bytes.ok()) return {};
  std::string_view text(reinterpret_cast<const char*>(bytes.value().data()), bytes.value().size());
  if (binary) {
    Result<GlbChunks> chunks = parseGlb(text);
    if (!chunks.ok()) return {};
    text = chunks.value().json;
  }
  const nlohmann::ordered_json document = nlohmann::ordered_json::parse(text, nullptr, false);
  if (!document.is_object()) return {};
  const std::filesystem::path input(path);
  return listExternalFiles(document, input.has_parent_path() ? input.parent_path().string() : ".", owner);
}

}  // namespace rotkey::io
