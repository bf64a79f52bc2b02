// Bytes kept alive by whatever holds them: a mapped input file, or a vector a file was read
// into. A view shares its owner, so a glTF buffer can be a part of the mapped input, never
// copied, and the mapping goes when the last view does.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace rotkey::io {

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
  // `mapped`: the bytes are a read-only mapping of a file, which the kernel can read again.
  SharedBytes(std::shared_ptr<const void> owner, const unsigned char* data, size_t size, bool mapped = false)
      : owner_(std::move(owner)), data_(data), size_(size), mapped_(mapped) {}

  const unsigned char* data() const { return data_; }
  size_t size() const { return size_; }
  // [offset, offset + size), which the caller has checked lies inside.
  SharedBytes view(size_t offset, size_t size) const { return {owner_, data_ + offset, size, mapped_}; }
  // Says [begin, begin + size) is read for now: of a mapped file, the whole pages inside leave
  // the process's memory (a later read maps them again from the page cache, unchanged), so a
  // big input is not held whole while its channels are worked through. Otherwise nothing.
  void doneWith(const unsigned char* begin, size_t size) const;

 private:
  std::shared_ptr<const void> owner_;
  const unsigned char* data_ = nullptr;
  size_t size_ = 0;
  bool mapped_ = false;
};

}  // namespace rotkey::io
