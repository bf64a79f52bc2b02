// A glTF output written channel by channel, for a caller that makes the channels one at a time
// (resampling, in several threads): each channel's keys are encoded to float32 as it is given,
// so the output is never held in double precision, and a big output that goes to a file is
// written into it as the channels come, in the order the layout puts them, instead of after
// the work. The layout is writeGltf's, byte for byte: the same tracks make the same files
// whichever way they were written.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "rotkey/io/file.hpp"
#include "rotkey/io/gltf.hpp"
#include "rotkey/status.hpp"
#include "rotkey/track.hpp"

namespace rotkey::io {

struct GltfKeys;  // a track's keys in float32, inside src/io

class GltfStreamWriter {
 public:
  // An output whose binary is smaller is written after the channels: a few milliseconds at most.
  static constexpr uint64_t kMinBinaryBytes = uint64_t(1) << 20;
  // Room in a GLB's JSON for each track to grow by (its own times accessor and view, longer
  // numbers) over the layout planned from the grid: about twice what it takes.
  static constexpr size_t kJsonRoomPerTrack = 384;

  enum class Written {
    kAfterTheChannels,            // held until finish()
    kWhileTheChannelsCame,        // into the file as they came
    kAfterItsJsonOutgrewItsReserve,  // as they came, then read back and written after
  };

  // The output of `tracks` tracks into `base` (null: a new asset), each held until finish().
  GltfStreamWriter(std::shared_ptr<GltfAsset> base, const GltfWriteOptions& options, size_t tracks);
  // The same for tracks shaped as `shapes` (each as it will be written, keys aside: target,
  // path, interpolation, width). `planned_times[n]` are the times track n is expected to keep
  // (its grid, one key each): the layout planned from them lets a GLB's JSON, written last,
  // have a reserve in front of the binary, and an output of at least kMinBinaryBytes that goes
  // to a file be written ahead (not a compressed one, whose sizes are known only at the end).
  // Standard output gets the same reserve: a file and a stream get the same bytes.
  GltfStreamWriter(std::shared_ptr<GltfAsset> base, const GltfWriteOptions& options, const Clip& shapes,
                   const std::vector<std::shared_ptr<const std::vector<float>>>& planned_times);
  ~GltfStreamWriter();
  GltfStreamWriter(const GltfStreamWriter&) = delete;
  GltfStreamWriter& operator=(const GltfStreamWriter&) = delete;

  // The order to give the tracks in: that of their keys in the binary. Any order works.
  const std::vector<size_t>& order() const { return order_; }
  // Track n's keys, encoded and taken (the track itself is not kept): written into the output
  // once every track before it in order() is, by the thread that gives the last of those.
  // `shared`: the grid's times, encoded once, for a track that has them. Thread-safe for
  // different n. `precision`: the rotations' storage precision as resampling chose it
  // (ResampleReport::storage_precision, under rotationStorage(options)), or 0. Errors: a value
  // past float32, times float32 merges.
  Status put(size_t n, const Track& track, const SharedGltfTimes* shared, int precision = 0);
  // After every put: writes the output of `tracks` (those given to put, their keys may be
  // empty) and `more` with it, as writeOutputs does: on any error, no file is created or
  // changed. Warnings about the output go to `warnings`. Errors: kInvalidInput as writeGltf's,
  // kOutputFailed for a write that failed.
  Result<Written> finish(const Clip& tracks, const std::vector<OutputFile>& more, Warnings* warnings);
  // After finish(), with GltfWriteOptions::compress: the animation data's bytes as decoded and
  // as stored.
  std::pair<uint64_t, uint64_t> compressed() const { return compressed_; }

 private:
  class Ahead;  // the output as it is written into its file

  std::shared_ptr<GltfAsset> base_;
  GltfWriteOptions options_;
  size_t glb_json_bytes_ = 0;  // the JSON's reserve, when planned
  std::vector<size_t> order_;
  std::unique_ptr<Ahead> ahead_;
  std::vector<GltfKeys> keys_;  // without ahead_: each track's, as given
  std::pair<uint64_t, uint64_t> compressed_;
};

}  // namespace rotkey::io
