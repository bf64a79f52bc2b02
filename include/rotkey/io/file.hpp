// Reading inputs and writing outputs: whole files, standard input and output, atomic writes.
#pragma once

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
  std::vector<SharedBytes> tail = {};
};

// Writes every output: a file (new, or existing through any symlinks) goes to a temporary file
// in its own folder (not fsync'd), and only when all are complete are they renamed into
// place, so on any error no output file is created or changed. Standard output ("-") and other
// streams (pipes, devices such as /dev/null) are written in place after that. Errors:
// kOutputFailed with the path and the system's reason.
Status writeOutputs(const std::vector<OutputFile>& files);

// Refuses (kOutputFailed) when one of `outputs` is "-" and standard output is a regular file
// that is also one of `inputs` ("-" = standard input): `rotkey convert a.json -o - >> a.json`
// would write into what it reads, in place. Call it before reading the inputs.
Status checkStandardOutputIsNotAnInput(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs);

}  // namespace rotkey::io
