// Bytes kept alive by whatever holds them: a mapped input file, or a vector a file was read
// into. A view shares its owner, so a glTF buffer can be a part of the mapped input, never
// copied, and the mapping goes when the last view does.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace rotkey::io {

// The parts of a mapped file its readers are done with, handed back to the kernel in batches:
// each madvise makes every other core flush its TLB (an interrupt each, costly in a virtual
// machine), so hundreds of channels should not make one call each.
class PageRelease {
 public:
  // `base` and `size`: the mapping, from the start of the file (addAround's blocks are aligned to it).
  explicit PageRelease(const unsigned char* base = nullptr, size_t size = 0) : base_(base), size_(size) {}

  // Notes [begin, end) as done with; once kBatchBytes are noted, releases their whole pages.
  void add(const unsigned char* begin, const unsigned char* end);
  // Notes as done with the kFolioBytes of the mapping, aligned to its start, that hold `at`: a
  // kernel that maps a whole large folio of the page cache on a fault (Linux 6.18 on ext4) maps
  // that much of the file for one read there, and a folio is at most that big and aligned in
  // the file.
  void addAround(const unsigned char* at);

  static constexpr size_t kFolioBytes = size_t(2) << 20;

 private:
  static constexpr size_t kBatchBytes = size_t(16) << 20;
  const unsigned char* base_;
  size_t size_;
  std::mutex mutex_;
  std::map<const unsigned char*, const unsigned char*> pending_;  // begin -> end, neighbours merged
  size_t pending_bytes_ = 0;
};

class SharedBytes {
 public:
  SharedBytes() = default;
  // Takes the vector over.
  explicit SharedBytes(std::vector<unsigned char> bytes) {
    auto owned = std::make_shared<std::vector<unsigned char>>(std::move(bytes));
    data_ = owned->data();
    size_ = owned->size();
    owner_ = std::move(owned);
  }
  // `release`: given when the bytes are a read-only mapping of a file, which the kernel can
  // read again; it takes what dropPages() is told.
  SharedBytes(std::shared_ptr<const void> owner, const unsigned char* data, size_t size, std::shared_ptr<PageRelease> release = nullptr)
      : owner_(std::move(owner)), data_(data), size_(size), release_(std::move(release)) {}

  // A place for `size` bytes that come later (PendingOutputs): it has no data.
  static SharedBytes reserved(size_t size) { return {nullptr, nullptr, size}; }

  const unsigned char* data() const { return data_; }
  size_t size() const { return size_; }
  bool isReserved() const { return data_ == nullptr && size_ > 0; }
  // [offset, offset + size), which the caller has checked lies inside.
  SharedBytes view(size_t offset, size_t size) const { return {owner_, data_ + offset, size, release_}; }
  // Says [begin, begin + size) is read for now: of a mapped file, the whole pages inside leave
  // the process's memory (a later read maps them again from the page cache, unchanged), in
  // batches (PageRelease), so a big input is not held whole while its channels are worked
  // through. Otherwise nothing.
  void dropPages(const unsigned char* begin, size_t size) const;
  // Says the caller read a few bytes at `at` and is done with them: of a mapped file, the
  // pages that one read may have mapped around them (PageRelease::addAround) go, in batches.
  void dropPagesAround(const unsigned char* at) const;

 private:
  std::shared_ptr<const void> owner_;
  const unsigned char* data_ = nullptr;
  size_t size_ = 0;
  std::shared_ptr<PageRelease> release_;
};

}  // namespace rotkey::io
