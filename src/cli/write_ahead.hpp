// A glTF file output written while its channels are resampled: each channel's times and values
// go into the file, and are dropped, as soon as the channels before it in the output are done,
// where their sizes put them. The JSON, which holds every count, is written last: a GLB's into
// a reserve before its binary, laid out before the work from the channels as they would be with
// one key a grid time and room for each to grow, and padded with spaces. Standard output gets
// the same reserve: a file and standard output are the same, byte for byte.
//
// The output is then never held whole, and the writing is shared by the workers instead of
// following them (for 100 MB of output, a fifth of the whole run).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "output.hpp"
#include "rotkey/io/file.hpp"
#include "rotkey/io/gltf.hpp"

namespace rotkey::cli {

class WriteAhead {
 public:
  // Outputs with a smaller binary are written after the work: a few milliseconds at most.
  static constexpr uint64_t kMinBinaryBytes = uint64_t(1) << 20;
  // Room in a GLB's JSON for each track to grow by (its own times accessor and view, longer
  // numbers): about twice what it takes.
  static constexpr size_t kJsonRoomPerTrack = 384;

  // What the output starts from, planned before the work.
  struct Plan {
    std::vector<size_t> order;  // the tracks as the writer lays them out
    uint64_t first_offset = 0;  // in the binary, of the first track's times
    size_t glb_json_bytes = 0;  // the JSON's reserve: OutputRequest::glb_json_bytes, for any output
    std::string binary_path;    // the file the binary is in
    // The output as planned, with the reserve, and what it was planned for: the output itself
    // when every track comes out so (no split interval, no tolerance).
    std::vector<io::OutputFile> files;
    Warnings warnings;
    std::vector<Track> shapes;
    std::vector<std::shared_ptr<const std::vector<float>>> times;
  };
  // The plan for `request`'s output of `shapes` (each track as resampling leaves it, without
  // keys) if their keys were `times[n]`, one each; none for output written after the work (JSON,
  // an embedded binary, a binary under kMinBinaryBytes, a layout the writer refuses).
  static std::optional<Plan> plan(const Clip& shapes, const std::vector<std::shared_ptr<const std::vector<float>>>& times,
                                  const OutputRequest& request);
  // Opens the file the binary goes to (the GLB, or the .bin beside a .gltf); nullptr for a
  // stream or a file that cannot be opened (the usual path then says why).
  static std::unique_ptr<WriteAhead> open(Plan plan, const OutputRequest& request);

  // Track n's keys, encoded, and `shape`, the track they are of: written once every track
  // before it is, by the thread that gives the last of those. Thread-safe, for different n.
  void put(size_t n, const Track& shape, io::GltfKeys keys);
  // After every put: whether every track came out as planned. Then the planned output is the
  // output, with the planned warnings.
  bool asPlanned() const;
  const std::vector<io::OutputFile>& plannedFiles() const { return plan_.files; }
  const Warnings& plannedWarnings() const { return plan_.warnings; }
  // After every put: the keys as the writer takes them, the values later (they are written).
  std::vector<io::GltfKeys> laterKeys() const;
  // `files`, what the writer made of laterKeys() with the plan's reserve, committed with `more`
  // if they are laid out as the tracks were written; false, with nothing committed, if not (a
  // JSON beyond its reserve): then takeBack() and the usual path. Errors: a failed write.
  Result<bool> commit(const std::vector<io::OutputFile>& files, const std::vector<io::OutputFile>& more);
  // Every track's keys, values read back from the file.
  Result<std::vector<io::GltfKeys>> takeBack() const;

 private:
  // Where a track went, in the binary.
  struct Written {
    uint64_t times = 0;            // its times, if they were new
    bool times_new = false;
    uint64_t values = 0;
    size_t floats = 0;             // of values
  };
  // A write to make outside the lock: values are dropped once written.
  struct Pending {
    uint64_t offset;
    const float* data;
    size_t floats;
    std::vector<float> owned;
  };
  // Where the layout puts track t's keys; the writes to make go to `pending`.
  void place(size_t t, std::vector<Pending>& pending);
  // The offset of a list of times the layout has had already, as the writer finds it again
  // (setting keys.times_hash where it has to look by content).
  std::optional<uint64_t> knownTimes(io::GltfKeys& keys) const;

  Plan plan_;
  uint64_t base_ = 0;  // of the binary in the file: the GLB's head with the JSON's reserve
  std::unique_ptr<io::PendingOutputs> file_;
  std::mutex mutex_;
  std::vector<io::GltfKeys> keys_;  // given, values gone once written
  std::vector<char> given_;
  std::vector<char> as_planned_;
  std::vector<Written> written_;
  size_t next_ = 0;        // in plan_.order: the first not placed
  uint64_t end_ = 0;       // of the binary placed so far
  std::unordered_map<const std::vector<float>*, uint64_t> times_by_address_;
  std::unordered_map<uint64_t, std::vector<std::pair<const std::vector<float>*, uint64_t>>> times_by_hash_;
  Status failed_ = Status::success();  // the first failed write: no more are tried
};

}  // namespace rotkey::cli
