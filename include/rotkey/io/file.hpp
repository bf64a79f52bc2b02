// Reading inputs and writing outputs: whole files, standard input and output, atomic writes.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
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
  // Only PendingOutputs takes pieces that are places for later bytes (SharedBytes::reserved).
  std::vector<SharedBytes> tail = {};
};

// Writes every output: a file (new, or existing through any symlinks) goes to a temporary file
// in its own folder (not fsync'd), and only when all are complete are they renamed into
// place, so on any error no output file is created or changed. Standard output ("-") and other
// streams (pipes, devices such as /dev/null) are written in place after that. Errors:
// kOutputFailed with the path and the system's reason.
Status writeOutputs(const std::vector<OutputFile>& files);

// Outputs written while they are made rather than after, laid out last: each file is a
// temporary with nothing in it, which writeAt() fills anywhere, from any thread, as the parts
// are made; layOut() then writes what is still missing of its layout, and commit() writes
// further files and renames all into place as writeOutputs does. Until it has, no output is
// created or changed, and the files have no name where the system allows (Linux's O_TMPFILE):
// a run killed before then leaves nothing behind. Destruction without commit() removes them.
class PendingOutputs {
 public:
  // Whether `path` names a file that is replaced atomically (a regular file, or none yet),
  // which alone can be written ahead; a stream is written in order, after the work.
  static bool canWriteAhead(const std::string& path);
  // Errors: kOutputFailed, as writeOutputs', and for a path canWriteAhead refuses.
  static Result<std::unique_ptr<PendingOutputs>> openEmpty(const std::vector<std::string>& paths);
  ~PendingOutputs();
  PendingOutputs(const PendingOutputs&) = delete;
  PendingOutputs& operator=(const PendingOutputs&) = delete;

  // Writes `size` bytes at `offset` of file `file`. Errors: kOutputFailed with the path and
  // the system's reason.
  Status writeAt(size_t file, uint64_t offset, const void* bytes, size_t size);
  // Those bytes read back, for a caller that will write them otherwise after all.
  Result<std::vector<unsigned char>> readAt(size_t file, uint64_t offset, size_t size) const;
  // Gives file `file` the layout `laid_out` (its path is not looked at): writes its bytes and
  // every tail piece but those `written(piece, offset)` says are in the file at that offset
  // already, as every place (SharedBytes::reserved) must be. Errors: kOutputFailed, also for
  // a place not written.
  Status layOut(size_t file, const OutputFile& laid_out, const std::function<bool(size_t, uint64_t)>& written);
  // Writes `more` as writeOutputs does, then renames every temporary into place. Errors:
  // kOutputFailed, also for a file not laid out (then nothing is renamed).
  Status commit(const std::vector<OutputFile>& more);

 private:
  struct File {
    std::string path;       // as given, for messages
    std::string target;     // the file to replace
    std::string temporary;  // beside it, removed unless renamed; empty while it has no name
    int fd = -1;
    bool laid_out = false;  // by layOut(): commit() refuses a file that is not
  };
  PendingOutputs() = default;  // none pending: commit() is writeOutputs
  // Opens the temporary for `path`, with nothing in it. Errors: as openEmpty()'s.
  Status addEmpty(const std::string& path);
  friend Status writeOutputs(const std::vector<OutputFile>& files);
  std::vector<File> files_;
};

// Refuses (kOutputFailed) when one of `outputs` is "-" and standard output is a regular file
// that is also one of `inputs` ("-" = standard input): `rotkey convert a.json -o - >> a.json`
// would write into what it reads, in place. Call it before reading the inputs.
Status checkStandardOutputIsNotAnInput(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs);

// A path a command reads or writes, and what it is to the command, for messages: {"in.glb",
// "the input in.glb"}, {"b.bin", "buffers[0] of the input x.gltf"}, {"r.json", "--report r.json"}.
struct NamedPath {
  std::string path;  // "-": standard input among reads, standard output among writes
  std::string what;
  // Reads: the input this is (itself or one of its buffers). Writes: the input that this output
  // replaces in place (-o naming the input, and the .bin beside it). A write may replace the
  // reads of the input it names, the one pairing allowed: the input was read whole before.
  std::string in_place_of = {};
};

// Whether `a` and `b` name one file after resolving links: the same device and inode where both
// exist, else the same absolute path once ".", ".." and the links of its existing part are
// resolved. Character devices (/dev/null) are no file: writing twice there destroys nothing.
bool sameFile(const NamedPath& a, bool a_written, const NamedPath& b, bool b_written);

// Refuses (kOutputFailed) a written path that names the same file as a read one or as another
// written one, naming both: nothing rotkey writes may destroy what it reads or writes besides.
// A write and a read of the same in_place_of are allowed. Call it before anything is written.
// Cost: a stat (and for missing files a path resolution) per path, a comparison per pair.
Status checkNothingWrittenIsRead(const std::vector<NamedPath>& reads, const std::vector<NamedPath>& writes);

}  // namespace rotkey::io
