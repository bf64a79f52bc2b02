// What every subcommand shares: messages on stderr, loading inputs, writing outputs.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotkey/express.hpp"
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

// What the commands read, for their --help.
inline constexpr const char* kReadsFormats = "Reads keyframe JSON (.json), glTF (.gltf, .glb; meshopt-compressed and quantized too) and BVH (.bvh)";

// A subcommand's --help footer: "Examples:" with one command a line, then `formats` (what it
// reads and writes).
void setExamples(CLI::App& sub, const std::vector<std::string>& examples, const std::string& formats);
// "rotkey: warning: FILE: WHAT", unless quiet.
void reportWarning(const CommonOptions& common, const std::string& file, const std::string& what);
// "rotkey: note: ..." (what was done that the user may want to know of), only with -v: by
// default rotkey prints errors, and warnings about what changes what the user gets.
void reportNote(const CommonOptions& common, const std::string& what);
// "rotkey: ..." progress detail, only with -v.
void reportVerbose(const CommonOptions& common, const std::string& what);
// A warning when output Euler keys of `track_name` come within 1° of gimbal lock: there the
// angles change fast for small rotations and per-angle editing in an animation package
// misbehaves. Nothing for other representations.
void warnAboutGimbalLock(const CommonOptions& common, const std::string& file, const std::string& track_name, const ExpressedTrack& expressed);

// The name a path has in messages: "standard input" for "-".
std::string displayName(const std::string& path);

// A loaded input: its tracks, the glTF asset they came from (if any), warnings met reading.
struct LoadedInput {
  io::Format format;
  Clip clip;
  std::shared_ptr<io::GltfAsset> asset;
  Warnings warnings;
  std::vector<std::pair<double, double>> time_spans;  // defer_gltf_values: see io::GltfInput
  std::vector<std::string> notes;  // what reading did to the input, for -v (FBX: units, axes)
};
// A warning that JSON output leaves out the input's io::passThroughChannels, naming how many
// and the first of them. Nothing for other inputs.
void warnAboutPassThrough(const CommonOptions& common, const std::string& file, const LoadedInput& input);

struct LoadOptions {
  std::string from;                  // --from, for standard input
  bool allow_outside_paths = false;  // --allow-outside-paths
  std::optional<double> scale;       // --scale: BVH (default 1) and FBX (default: its unit in metres) lengths × this
  bool strict = false;               // --strict: refuse BVH frame counts that disagree
  // glTF input: tracks come without keys (time_spans has their ends); io::readDeferredKeys reads them.
  bool defer_gltf_values = false;
  bool keep_axes = false;  // --keep-axes: FBX input keeps its own axes (default: turned to +Y up)
};
Result<LoadedInput> loadInput(const std::string& path, const LoadOptions& options);

// The paths behind the check that nothing written is read (io::checkNothingWrittenIsRead):
// an input (`role`: "the input", "the --into asset") and every file its glTF names beside it,
// all in_place_of "ROLE NAME".
void addReads(std::vector<io::NamedPath>& reads, const std::string& path, const LoadedInput& input, const std::string& role);
// An output and, for a .gltf that is neither embedded nor standard output, the .bin beside it.
// With `replaceable` (the reads of addReads), an output that is one of those inputs replaces
// it in place, with its buffers (in_place_of that input's).
void addWrites(std::vector<io::NamedPath>& writes, const std::string& path, io::Format format, bool embed,
               const std::string& role, const std::vector<io::NamedPath>* replaceable);

}  // namespace rotkey::cli
