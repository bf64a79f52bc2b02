#include "rotkey/io/file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <tuple>

#include "rotkey/platform/memory.hpp"

namespace rotkey::io {
namespace {

Status outputError(const std::string& path, const std::string& what) {
  return {Code::kOutputFailed, "", "cannot write " + path + ": " + what};
}

bool writeAll(int fd, const char* bytes, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

bool writeAll(int fd, const OutputFile& file) {
  if (!writeAll(fd, file.bytes.data(), file.bytes.size())) return false;
  for (const SharedBytes& piece : file.tail) {
    if (piece.isReserved()) {  // only PendingOutputs fills places
      errno = EINVAL;
      return false;
    }
    if (!writeAll(fd, reinterpret_cast<const char*>(piece.data()), piece.size())) return false;
  }
  return true;
}

bool writeAllAt(int fd, const char* bytes, size_t size, uint64_t offset) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pwrite(fd, bytes + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

// Reads everything left in fd into `bytes`, straight into its storage; `bytes` may come
// presized (to the file's size plus one, so the end is seen without growing).
template <typename Storage>
bool readAll(int fd, Storage& bytes) {
  size_t used = 0;
  if (bytes.empty()) bytes.resize(1 << 16);
  for (;;) {
    if (used == bytes.size()) bytes.resize(bytes.size() * 2);
    const ssize_t n = ::read(fd, bytes.data() + used, bytes.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      bytes.resize(used);
      return false;
    }
    if (n == 0) break;
    used += static_cast<size_t>(n);
  }
  bytes.resize(used);
  return true;
}

template <typename Storage>
Result<Storage> readInputAs(const std::string& path) {
  if (path == "-") {
    Storage bytes;
    if (!readAll(STDIN_FILENO, bytes)) return invalidInput("", std::string("cannot read standard input: ") + std::strerror(errno));
    return bytes;
  }
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return invalidInput("", std::string("cannot open: ") + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) return invalidInput("", "is a directory, not a file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return invalidInput("", std::string("cannot open: ") + std::strerror(errno));
  Storage bytes;
  // One read of the whole file into storage of its size (+1 to see the end without growing).
  if (S_ISREG(info.st_mode)) {
    bytes.reserve(static_cast<size_t>(info.st_size) + 1);
    platform::adviseHugePages(bytes.data(), bytes.capacity());
    bytes.resize(static_cast<size_t>(info.st_size) + 1);
  }
  const bool ok = readAll(fd, bytes);
  const int saved = errno;
  ::close(fd);
  if (!ok) return invalidInput("", std::string("cannot read: ") + std::strerror(saved));
  return bytes;
}

// Where one output goes: a regular file (new or existing, through symlinks) is replaced
// atomically; standard output and other streams (a pipe, a terminal, /dev/null, /dev/full) are
// written in place, since they cannot be renamed over.
struct Target {
  bool atomic = true;
  std::string path;  // the file to replace, or the stream to open; "-" for standard output
};

Result<Target> resolveTarget(const std::string& path) {
  if (path == "-") return Target{false, "-"};
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    if (errno == ENOENT) return Target{true, path};
    return outputError(path, std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) return outputError(path, "is a directory");
  if (!S_ISREG(info.st_mode)) return Target{false, path};
  // Replace the file a symlink names, not the link itself.
  std::error_code error;
  const std::filesystem::path real = std::filesystem::canonical(path, error);
  return Target{true, error ? path : real.string()};
}

// The folder `target` is in.
std::filesystem::path folderOf(const std::string& target) {
  const std::filesystem::path final_path(target);
  return final_path.has_parent_path() ? final_path.parent_path() : ".";
}

// How the names of temporaries beside `target` begin: FOLDER/.NAME.rotkey-
std::string temporaryPrefix(const std::string& target) {
  return (folderOf(target) / ("." + std::filesystem::path(target).filename().string() + ".rotkey-")).string();
}

// A new temporary file beside `target`, open for writing: its name and descriptor.
Result<std::pair<std::string, int>> createTemporary(const std::string& target, const std::string& path) {
  std::string pattern = temporaryPrefix(target) + "XXXXXX";
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return outputError(path, std::strerror(errno));
  // Match what a plain create would give (mkstemp makes 0600): 0666 less the umask.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  return std::make_pair(std::move(pattern), fd);
}

// A file without a name in `target`'s folder, open for writing: an output written during the
// whole run, if the run is killed, then goes with the process instead of staying behind. -1
// where the file system has no such files, or where it could not be named later (no /proc).
int createUnnamed(const std::string& target) {
  if (::access("/proc/self/fd", X_OK) != 0) return -1;
  return ::open(folderOf(target).c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);  // less the umask, as a plain create
}

// Links the unnamed file `fd` into `target`'s folder under a temporary name, and returns it.
Result<std::string> nameUnnamed(int fd, const std::string& target, const std::string& path) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  static constexpr char kLetters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device random;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string suffix(6, 'a');
    for (char& c : suffix) c = kLetters[random() % (sizeof(kLetters) - 1)];
    const std::string name = temporaryPrefix(target) + suffix;
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) return name;
    if (errno != EEXIST) break;
  }
  return outputError(path, std::strerror(errno));
}

// Writes a temporary file beside `target` holding the whole output; returns its name. It is
// not fsync'd: as compilers and gltfpack do, rotkey leaves flushing to the system (for an
// 80 MB output the wait was as long as the resample). The rename still shows readers the old
// file or the whole new one, never a part.
Result<std::string> writeTemporary(const std::string& target, const OutputFile& file) {
  Result<std::pair<std::string, int>> created = createTemporary(target, file.path);
  if (!created.ok()) return created.status();
  auto [pattern, fd] = std::move(created).value();
  const bool written = writeAll(fd, file);
  const int saved = errno;
  if (::close(fd) != 0 || !written) {
    const int reason = written ? errno : saved;
    ::unlink(pattern.c_str());
    return outputError(file.path, std::strerror(reason));
  }
  return pattern;
}

Status writeStream(const std::string& path, const OutputFile& file) {
  const bool is_stdout = path == "-";
  const std::string name = is_stdout ? "standard output" : file.path;
  const int fd = is_stdout ? STDOUT_FILENO : ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return outputError(name, std::strerror(errno));
  bool written = writeAll(fd, file);
  int saved = errno;
  if (!is_stdout && ::close(fd) != 0 && written) written = false, saved = errno;
  if (!written) return outputError(name, std::strerror(saved));
  return Status::success();
}

// The identity of what an input path (or "-", standard input) names, if it exists.
bool identifyInput(const std::string& path, struct stat* info) {
  return path == "-" ? ::fstat(STDIN_FILENO, info) == 0 : ::stat(path.c_str(), info) == 0;
}

}  // namespace

Result<std::string> readInput(const std::string& path) { return readInputAs<std::string>(path); }

Result<std::vector<unsigned char>> readInputBytes(const std::string& path) {
  return readInputAs<std::vector<unsigned char>>(path);
}

void PageRelease::add(const unsigned char* begin, const unsigned char* end) {
  const std::lock_guard<std::mutex> lock(mutex_);
  pending_bytes_ += static_cast<size_t>(end - begin);
  // Merged with the ranges it touches or overlaps, so that the pages across them go too.
  auto next = pending_.lower_bound(begin);
  if (next != pending_.begin() && std::prev(next)->second >= begin) --next;
  while (next != pending_.end() && next->first <= end) {
    begin = std::min(begin, next->first);
    end = std::max(end, next->second);
    next = pending_.erase(next);
  }
  pending_.emplace(begin, end);
  if (pending_bytes_ < kBatchBytes) return;
  for (const auto& [from, to] : pending_) platform::releasePages(from, static_cast<size_t>(to - from));
  pending_.clear();
  pending_bytes_ = 0;
}

void PageRelease::addAround(const unsigned char* at) {
  const size_t offset = static_cast<size_t>(at - base_) / kFolioBytes * kFolioBytes;
  add(base_ + offset, base_ + std::min(size_, offset + kFolioBytes));
}

void SharedBytes::dropPagesAround(const unsigned char* at) const {
  if (release_ != nullptr) release_->addAround(at);
}

void SharedBytes::dropPages(const unsigned char* begin, size_t size) const {
  if (release_ != nullptr) release_->add(begin, begin + size);  // anonymous memory would come back as zeros
}

Result<SharedBytes> readInputShared(const std::string& path) {
  struct stat named {};
  // Only a regular file is opened here: opening a named pipe to look at it would take its
  // writer's first bytes, or block, before readInputBytes opens it again.
  if (path != "-" && ::stat(path.c_str(), &named) == 0 && S_ISREG(named.st_mode)) {
    size_t size = 0;
    if (std::shared_ptr<const void> mapped = platform::mapFile(path, &size)) {
      const auto* data = static_cast<const unsigned char*>(mapped.get());
      return SharedBytes(std::move(mapped), data, size, std::make_shared<PageRelease>(data, size));
    }
  }
  // Streams, empty files, and whatever cannot be mapped are read, with readInputBytes' errors.
  Result<std::vector<unsigned char>> bytes = readInputBytes(path);
  if (!bytes.ok()) return bytes.status();
  return SharedBytes(std::move(bytes).value());
}

Status writeOutputs(const std::vector<OutputFile>& files) { return PendingOutputs().commit(files); }

bool PendingOutputs::canWriteAhead(const std::string& path) {
  Result<Target> target = resolveTarget(path);
  return target.ok() && target.value().atomic;
}

Status PendingOutputs::addEmpty(const std::string& path) {
  Result<Target> target = resolveTarget(path);
  if (!target.ok()) return target.status();
  if (!target.value().atomic) return outputError(path, "a stream cannot be written ahead");
  File& out = files_.emplace_back();
  out.path = path;
  out.target = target.value().path;
  out.fd = createUnnamed(out.target);
  if (out.fd < 0) {
    Result<std::pair<std::string, int>> created = createTemporary(out.target, path);
    if (!created.ok()) return created.status();
    std::tie(out.temporary, out.fd) = std::move(created).value();
  }
  return Status::success();
}

Result<std::unique_ptr<PendingOutputs>> PendingOutputs::openEmpty(const std::vector<std::string>& paths) {
  std::unique_ptr<PendingOutputs> pending(new PendingOutputs());
  for (const std::string& path : paths) {
    if (Status added = pending->addEmpty(path); !added.ok()) return added;
  }
  return pending;
}

PendingOutputs::~PendingOutputs() {
  for (const File& file : files_) {
    if (file.fd >= 0) ::close(file.fd);
    if (!file.temporary.empty()) ::unlink(file.temporary.c_str());
  }
}

Status PendingOutputs::writeAt(size_t file, uint64_t offset, const void* bytes, size_t size) {
  const File& out = files_.at(file);
  if (!writeAllAt(out.fd, static_cast<const char*>(bytes), size, offset)) return outputError(out.path, std::strerror(errno));
  return Status::success();
}

Status PendingOutputs::layOut(size_t file, const OutputFile& laid_out, const std::function<bool(size_t, uint64_t)>& written) {
  File& out = files_.at(file);
  uint64_t offset = laid_out.bytes.size();
  bool ok = writeAllAt(out.fd, laid_out.bytes.data(), laid_out.bytes.size(), 0);
  for (size_t p = 0; ok && p < laid_out.tail.size(); ++p) {
    const SharedBytes& piece = laid_out.tail[p];
    const bool there = written(p, offset);
    if (piece.isReserved() && !there) return outputError(out.path, "internal: a part was never written");
    if (!there) ok = writeAllAt(out.fd, reinterpret_cast<const char*>(piece.data()), piece.size(), offset);
    offset += piece.size();
  }
  // Exactly as long as its layout, whatever was written.
  if (ok) ok = ::ftruncate(out.fd, static_cast<off_t>(offset)) == 0;
  if (!ok) return outputError(out.path, std::strerror(errno));
  out.laid_out = true;
  return Status::success();
}

Result<std::vector<unsigned char>> PendingOutputs::readAt(size_t file, uint64_t offset, size_t size) const {
  const File& out = files_.at(file);
  std::vector<unsigned char> bytes(size);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::pread(out.fd, bytes.data() + done, bytes.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return outputError(out.path, n < 0 ? std::strerror(errno) : "the file ended early");
    done += static_cast<size_t>(n);
  }
  return bytes;
}

Status PendingOutputs::commit(const std::vector<OutputFile>& more) {
  for (File& file : files_) {
    if (!file.laid_out) return outputError(file.path, "internal: a part was never written");
    if (file.temporary.empty()) {  // unnamed till now
      Result<std::string> named = nameUnnamed(file.fd, file.target, file.path);
      if (!named.ok()) return named.status();
      file.temporary = std::move(named).value();
    }
    const int closed = ::close(file.fd);
    file.fd = -1;
    if (closed != 0) return outputError(file.path, std::strerror(errno));
  }
  std::vector<Target> targets;
  for (const OutputFile& file : more) {
    Result<Target> target = resolveTarget(file.path);
    if (!target.ok()) return target.status();
    targets.push_back(std::move(target).value());
  }
  for (size_t n = 0; n < more.size(); ++n) {
    if (!targets[n].atomic) continue;
    Result<std::string> temporary = writeTemporary(targets[n].path, more[n]);
    if (!temporary.ok()) return temporary.status();  // the destructor removes the others
    File& file = files_.emplace_back();
    file.path = more[n].path;
    file.target = targets[n].path;
    file.temporary = std::move(temporary).value();
  }
  for (File& file : files_) {
    if (::rename(file.temporary.c_str(), file.target.c_str()) != 0) return outputError(file.path, std::strerror(errno));
    file.temporary.clear();
  }
  for (size_t n = 0; n < more.size(); ++n) {
    if (targets[n].atomic) continue;
    Status written = writeStream(targets[n].path, more[n]);
    if (!written.ok()) return written;
  }
  return Status::success();
}

Status checkStandardOutputIsNotAnInput(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
  if (std::find(outputs.begin(), outputs.end(), "-") == outputs.end()) return Status::success();
  struct stat out {};
  if (::fstat(STDOUT_FILENO, &out) != 0 || !S_ISREG(out.st_mode)) return Status::success();
  for (const std::string& input : inputs) {
    struct stat in {};
    if (input.empty() || !identifyInput(input, &in)) continue;
    if (in.st_dev == out.st_dev && in.st_ino == out.st_ino) {
      return outputError("standard output", "it is the input " + (input == "-" ? std::string("(standard input)") : input) +
                                                ", which writing in place would destroy (give -o FILE instead: files are replaced atomically)");
    }
  }
  return Status::success();
}

namespace {

// What a path names: its device and inode if it exists ("-" is standard input or output), and
// its absolute path with links resolved as far as it exists.
struct FileIdentity {
  bool exists = false;
  bool device = false;  // a character device
  dev_t dev = 0;
  ino_t ino = 0;
  std::string resolved;
};

FileIdentity identify(const NamedPath& named, bool written) {
  FileIdentity id;
  struct stat info {};
  const bool found = named.path == "-" ? ::fstat(written ? STDOUT_FILENO : STDIN_FILENO, &info) == 0
                                       : ::stat(named.path.c_str(), &info) == 0;
  if (found) {
    id.exists = true;
    id.device = S_ISCHR(info.st_mode);
    id.dev = info.st_dev;
    id.ino = info.st_ino;
  }
  if (named.path != "-") {
    std::error_code error;
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(std::filesystem::absolute(named.path, error), error);
    id.resolved = error ? std::filesystem::absolute(named.path).lexically_normal().string() : resolved.string();
  }
  return id;
}

bool sameIdentity(const FileIdentity& a, const FileIdentity& b) {
  if (a.device || b.device) return false;
  if (a.exists && b.exists) return a.dev == b.dev && a.ino == b.ino;
  return !a.resolved.empty() && a.resolved == b.resolved;
}

}  // namespace

bool sameFile(const NamedPath& a, bool a_written, const NamedPath& b, bool b_written) {
  return sameIdentity(identify(a, a_written), identify(b, b_written));
}

Status checkNothingWrittenIsRead(const std::vector<NamedPath>& reads, const std::vector<NamedPath>& writes) {
  std::vector<FileIdentity> read_ids, write_ids;
  for (const NamedPath& read : reads) read_ids.push_back(identify(read, false));
  for (const NamedPath& write : writes) write_ids.push_back(identify(write, true));
  const auto name = [](const NamedPath& p) { return p.path == "-" ? std::string("standard output") : p.path; };
  for (size_t w = 0; w < writes.size(); ++w) {
    for (size_t r = 0; r < reads.size(); ++r) {
      if (!writes[w].in_place_of.empty() && writes[w].in_place_of == reads[r].in_place_of) continue;
      if (sameIdentity(write_ids[w], read_ids[r])) {
        return outputError(name(writes[w]) + " (" + writes[w].what + ")", "it is " + reads[r].what + ", which this command reads");
      }
    }
    for (size_t other = 0; other < w; ++other) {
      if (sameIdentity(write_ids[w], write_ids[other])) {
        return outputError(name(writes[w]) + " (" + writes[w].what + ")", "it is " + writes[other].what + " too");
      }
    }
  }
  return Status::success();
}

}  // namespace rotkey::io
