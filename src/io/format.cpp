#include "rotkey/io/format.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace rotkey::io {

std::optional<Format> formatFromName(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "json") return Format::kJson;
  if (lower == "gltf") return Format::kGltf;
  if (lower == "glb") return Format::kGlb;
  if (lower == "bvh") return Format::kBvh;
  if (lower == "fbx") return Format::kFbx;
  return std::nullopt;
}

const char* formatName(Format format) {
  switch (format) {
    case Format::kJson: return "json";
    case Format::kGltf: return "gltf";
    case Format::kGlb: return "glb";
    case Format::kBvh: return "bvh";
    case Format::kFbx: return "fbx";
  }
  return "";
}

Result<Format> resolveFormat(const std::string& path, const std::string& forced,
                             const char* option) {
  if (!forced.empty()) {
    if (auto format = formatFromName(forced)) return *format;
    return Status{Code::kUsage, "", std::string(option) + " " + forced +
                                        ": unknown format (use json, gltf, glb, bvh or fbx)"};
  }
  if (path == "-") {
    return Status{Code::kUsage, "",
                  std::string("'-' needs ") + option + " json|gltf|glb|bvh|fbx to say the format"};
  }
  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  if (auto format = formatFromName(extension)) return *format;
  return Status{Code::kUsage, "",
                path + ": cannot tell the format from the extension (use .json, .gltf, .glb, "
                       ".bvh or .fbx, or " + option + ")"};
}

Status refuseFolderOutput(const std::string& path) {
  std::error_code error;
  if (path != "-" && (path.back() == '/' || std::filesystem::is_directory(path, error))) {
    return Status{Code::kOutputFailed, "", "cannot write " + path + ": is a directory"};
  }
  return Status::success();
}

Result<Format> resolveOutputFormat(const std::string& path, const std::string& forced, const char* option) {
  if (Status folder = refuseFolderOutput(path); !folder.ok()) return folder;
  Result<Format> format = resolveFormat(path, forced, option);
  if (!format.ok()) return format;
  if (format.value() == Format::kBvh || format.value() == Format::kFbx) {
    return Status{Code::kUsage, "", std::string("rotkey reads ") + (format.value() == Format::kBvh ? "BVH" : "FBX") + " but does not write it (use json, gltf or glb)"};
  }
  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  const std::optional<Format> named = path == "-" ? std::nullopt : formatFromName(extension);
  if (named && *named != format.value()) {
    return Status{Code::kUsage, "", std::string(option) + " " + forced + " writes " + formatName(format.value()) + ", but " + path +
                                        " names a ." + extension + " file"};
  }
  return format;
}

}  // namespace rotkey::io
