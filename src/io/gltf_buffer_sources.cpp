#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "base64.hpp"
#include "gltf_asset.hpp"

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

std::string mib(size_t bytes) { return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB"; }

// The size of what one buffer URI holds, or the reason it cannot be read.
Result<size_t> sourceSize(const std::string& uri, const std::string& where, const std::string& folder, bool allow_outside_paths) {
  if (isDataUri(uri)) {
    // The media types tinygltf decodes for buffers.
    const size_t comma = uri.find(',');
    const std::string header = uri.substr(0, comma == std::string::npos ? uri.size() : comma + 1);
    if (header != "data:application/octet-stream;base64," && header != "data:application/gltf-buffer;base64,") {
      return invalidInput(where, "data: URI \"" + header.substr(0, 60) +
                                     "\" is not one rotkey reads (data:application/octet-stream;base64, or data:application/gltf-buffer;base64,)");
    }
    size_t bad_at = 0;
    const long long size = base64DecodedSize(std::string_view(uri).substr(comma + 1), &bad_at);
    if (size < 0) {
      if (bad_at == uri.size() - comma - 1) return invalidInput(where, "data: URI is not valid base64 (its length is wrong)");
      return invalidInput(where, "data: URI is not valid base64 (character " + std::to_string(bad_at) + " of the data is '" +
                                     std::string(1, uri[comma + 1 + bad_at]) + "')");
    }
    return static_cast<size_t>(size);
  }
  Result<std::string> relative = resolveRelativeUri(uri, where, allow_outside_paths);
  if (!relative.ok()) return relative.status();
  const std::filesystem::path path = std::filesystem::path(folder) / relative.value();
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return invalidInput(where, "cannot open \"" + relative.value() + "\": " + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) return invalidInput(where, "\"" + relative.value() + "\" is not a regular file");
  return static_cast<size_t>(info.st_size);
}

}  // namespace

Status checkBufferSources(const json& document, const std::string& folder, bool allow_outside_paths, size_t max_bytes) {
  if (auto images = document.find("images"); images != document.end() && images->is_array()) {
    for (size_t n = 0; n < images->size(); ++n) {
      const json& image = (*images)[n];
      if (!image.is_object() || !image.contains("uri") || !image["uri"].is_string()) continue;
      const std::string uri = image["uri"].get<std::string>();
      if (isDataUri(uri)) continue;
      // Images pass through unread, wherever they are: the writer checks one it reads.
      Result<std::string> path = resolveRelativeUri(uri, "images[" + std::to_string(n) + "].uri", true);
      if (!path.ok()) return path.status();
    }
  }
  auto buffers = document.find("buffers");
  if (buffers == document.end() || !buffers->is_array()) return Status::success();
  size_t total = 0;
  for (size_t n = 0; n < buffers->size(); ++n) {
    const json& buffer = (*buffers)[n];
    const std::string where = "buffers[" + std::to_string(n) + "]";
    if (!buffer.is_object()) return invalidInput(where, "must be an object");
    const json& length = buffer.value("byteLength", json());
    if (!length.is_number_unsigned()) return invalidInput(where + ".byteLength", "must be a whole number of bytes, got " + length.dump());
    const uint64_t declared = length.get<uint64_t>();
    if (!buffer.contains("uri")) continue;  // a GLB's BIN chunk, bounded by the file
    if (!buffer["uri"].is_string()) return invalidInput(where + ".uri", "must be a string");
    Result<size_t> size = sourceSize(buffer["uri"].get<std::string>(), where + ".uri", folder, allow_outside_paths);
    if (!size.ok()) return size.status();
    if (size.value() != declared) {
      return invalidInput(where + ".uri", "holds " + std::to_string(size.value()) + " bytes, byteLength says " + std::to_string(declared));
    }
    if (size.value() > max_bytes - total) {
      return invalidInput(where + ".uri", "buffers add up to more than the " + mib(max_bytes) +
                                              " rotkey reads (ROTKEY_MAX_BUFFER_MIB raises the limit)");
    }
    total += size.value();
  }
  return Status::success();
}

}  // namespace rotkey::io
