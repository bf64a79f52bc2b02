// What every subcommand shares: messages on stderr, loading inputs, writing outputs.
#pragma once

#include <memory>
#include <string>

#include "rotkey/io/file.hpp"
#include "rotkey/io/format.hpp"
#include "rotkey/io/gltf.hpp"
#include "rotkey/status.hpp"
#include "rotkey/track.hpp"

namespace rotkey::cli {

// Flags every subcommand takes.
struct CommonOptions {
  bool quiet = false;
  bool verbose = false;
};

// "rotkey: error: FILE: WHERE: WHAT" on stderr; returns the exit code of the status.
int reportError(const std::string& file, const Status& status);
// "rotkey: warning: FILE: WHAT", unless quiet.
void reportWarning(const CommonOptions& common, const std::string& file, const std::string& what);
// "rotkey: note: ..." (what was done that the user should know of), unless quiet.
void reportNote(const CommonOptions& common, const std::string& what);
// "rotkey: ..." progress detail, only with -v.
void reportVerbose(const CommonOptions& common, const std::string& what);

// The name a path has in messages: "standard input" for "-".
std::string displayName(const std::string& path);

// A loaded input: its tracks, the glTF asset they came from (if any), warnings met reading.
struct LoadedInput {
  io::Format format;
  Clip clip;
  std::shared_ptr<io::GltfAsset> asset;
  Warnings warnings;
  std::vector<std::pair<double, double>> time_spans;  // defer_gltf_values: see io::GltfInput
};
struct LoadOptions {
  std::string from;                  // --from, for standard input
  bool allow_outside_paths = false;  // --allow-outside-paths
  double bvh_scale = 1.0;            // --scale: BVH units to output units
  bool strict = false;               // --strict: refuse BVH frame counts that disagree
  // glTF input: tracks come without keys (time_spans has their ends); io::readDeferredKeys reads them.
  bool defer_gltf_values = false;
};
Result<LoadedInput> loadInput(const std::string& path, const LoadOptions& options);

}  // namespace rotkey::cli
