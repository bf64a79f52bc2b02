// File formats, chosen by extension or by --from / --to.
#pragma once

#include <optional>
#include <string>

#include "rotkey/status.hpp"

namespace rotkey::io {

enum class Format { kJson, kGltf, kGlb, kBvh, kFbx };

// "json", "gltf", "glb", "bvh", "fbx" (case-insensitive).
std::optional<Format> formatFromName(const std::string& name);
const char* formatName(Format format);

// The format of `path`: `forced` when given (from --from / --to), otherwise the extension.
// "-" needs `forced`. Errors are usage errors (kUsage) that say what to pass.
Result<Format> resolveFormat(const std::string& path, const std::string& forced,
                             const char* option);

// Refuses an output path that is a folder (or ends in '/'): kOutputFailed, "cannot write P: is
// a directory". Standard output ("-") passes. Cost: one stat.
Status refuseFolderOutput(const std::string& path);

// The format to write `path` in, as resolveFormat finds it, refusing what cannot be written
// before anything is read: a path that is a folder (kOutputFailed), BVH (rotkey reads it only),
// FBX (the same), and a `forced` format that the path's own extension contradicts (--to glb -o x.gltf); both
// usage errors. Cost: one stat of the path.
Result<Format> resolveOutputFormat(const std::string& path, const std::string& forced, const char* option);

}  // namespace rotkey::io
