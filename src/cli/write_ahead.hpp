// A glTF output written while its channels are resampled: laid out before the work from what
// each channel will be, so that every channel's values go into the file as soon as they are
// encoded. They are then never all held, and the writing is shared by the workers instead of
// following them (for 80 MB of output, a fifth of the whole run).
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include "output.hpp"
#include "rotkey/io/file.hpp"
#include "rotkey/io/gltf.hpp"

namespace rotkey::cli {

class WriteAhead {
 public:
  // Lays out `request`'s output for `shapes` (each track as resampling will leave it, without
  // keys), whose keys will be `times[n]`, one each, as they are where resampling splits no
  // interval, and opens its files. nullptr when it cannot be written ahead: a stream, an
  // embedded binary, or an output the writer refuses (the usual path then says why).
  static std::unique_ptr<WriteAhead> open(const Clip& shapes, std::vector<std::shared_ptr<const std::vector<float>>> times,
                                          const OutputRequest& request);

  // Writes track n's keys into their place if they are as laid out: `shape` (the track as
  // resampled) writes the same channel, with the laid-out times and count. Otherwise, or if
  // writing fails (the usual path then meets the failure in its turn), false, and the caller
  // keeps them. Thread-safe, for different n.
  bool put(size_t n, const Track& shape, const io::GltfKeys& keys);

  // Whether every track was put: the output is then complete but for commit().
  bool complete() const;
  // What laying out warned about, as writing the output would.
  const Warnings& warnings() const { return warnings_; }
  // Writes `more` and renames everything into place (io::PendingOutputs::commit).
  Status commit(const std::vector<io::OutputFile>& more) { return files_->commit(more); }
  // Track n's keys, read back from the file if it was put (they are as laid out): for a
  // caller that writes the output otherwise after all.
  Result<io::GltfKeys> takeBack(size_t n, io::GltfKeys kept) const;

 private:
  std::vector<std::shared_ptr<const std::vector<float>>> times_;
  std::vector<Track> shapes_;
  std::vector<std::optional<io::GltfPlace>> places_;
  std::vector<size_t> floats_;     // of each track's values
  std::vector<char> put_;          // each written by one worker, read after they are joined
  std::atomic<bool> failed_{false};  // a write failed: the rest are not tried
  std::unique_ptr<io::PendingOutputs> files_;
  Warnings warnings_;
};

}  // namespace rotkey::cli
