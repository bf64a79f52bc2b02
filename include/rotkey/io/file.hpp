// Reading inputs and writing outputs: whole files, standard input and output, atomic writes.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rotkey/io/shared_bytes.hpp"
#include "rotkey/status.hpp"

namespace rotkey::io {

// "-" is standard input. Errors: kInvalidInput naming the reason (missing, a directory,
// unreadable).
Result<std::string> readInput(const std::string& path);
// The same as bytes, for buffers that become glTF buffer data without a copy.
Result<std::vector<unsigned char>> readInputBytes(const std::string& path);
// The same again, a regular file mapped read-only instead of read: its pages are the page
// cache's, so a 200 MB GLB costs no allocation, zeroing or copy (a tenth of the time). Standard
// input and other streams are read.
Result<SharedBytes> readInputShared(const std::string& path);

// One file of an output: its path (or "-" for standard output) and its bytes.
struct OutputFile {
  std::string path;
  std::string bytes;
  // Written after bytes, piece by piece: a GLB's BIN chunk, as the encoded keys it is made of.
  // Only PendingOutputs takes pieces that are places for later bytes (SharedBytes::placeFor).
  std::vector<SharedBytes> tail = {};
};

// Writes every output: a file (new, or existing through any symlinks) goes to a temporary file
// in its own folder (not fsync'd), and only when all are complete are they renamed into
// place, so on any error no output file is created or changed. Standard output ("-") and other
// streams (pipes, devices such as /dev/null) are written in place after that. Errors:
// kOutputFailed with the path and the system's reason.
Status writeOutputs(const std::vector<OutputFile>& files);

// Outputs written ahead of some of their bytes, so that a big output goes to the file while it
// is made rather than after: each file goes to its temporary at once, but for its tail pieces
// that are places, which fill() writes in, from any thread, as their bytes are made. commit()
// then writes further files and renames all into place as writeOutputs does. Until it has, no
// output is created or changed, and the files have no name where the system allows (Linux's
// O_TMPFILE): a run killed before then leaves nothing behind. Destruction without commit()
// removes them.
class PendingOutputs {
 public:
  // Whether `path` names a file that is replaced atomically (a regular file, or none yet),
  // which alone can be written ahead; a stream is written in order, after the work.
  static bool canWriteAhead(const std::string& path);
  // Errors: kOutputFailed, as writeOutputs', and for a path canWriteAhead refuses.
  static Result<std::unique_ptr<PendingOutputs>> open(const std::vector<OutputFile>& files);
  ~PendingOutputs();
  PendingOutputs(const PendingOutputs&) = delete;
  PendingOutputs& operator=(const PendingOutputs&) = delete;

  // Writes the place that is tail piece `piece` of file `file` with its size's bytes from
  // `bytes`. Errors: kOutputFailed with the path and the system's reason.
  Status fill(size_t file, size_t piece, const void* bytes);
  // The bytes filled into that place, read back, for a caller that will write them otherwise.
  Result<std::vector<unsigned char>> readBack(size_t file, size_t piece) const;
  // Writes `more` as writeOutputs does, then renames every temporary into place. Errors:
  // kOutputFailed, also for a place never filled (then nothing is renamed).
  Status commit(const std::vector<OutputFile>& more);

 private:
  struct File {
    std::string path;       // as given, for messages
    std::string target;     // the file to replace
    std::string temporary;  // beside it, removed unless renamed; empty while it has no name
    int fd = -1;
    std::vector<uint64_t> offsets;  // of each tail piece in the file
    std::vector<size_t> sizes;
    std::vector<char> filled;       // of each place, under mutex_
  };
  PendingOutputs() = default;  // none pending: commit() is writeOutputs
  friend Status writeOutputs(const std::vector<OutputFile>& files);
  std::vector<File> files_;
  mutable std::mutex mutex_;
};

// Refuses (kOutputFailed) when one of `outputs` is "-" and standard output is a regular file
// that is also one of `inputs` ("-" = standard input): `rotkey convert a.json -o - >> a.json`
// would write into what it reads, in place. Call it before reading the inputs.
Status checkStandardOutputIsNotAnInput(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs);

}  // namespace rotkey::io
