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
  SharedBytes(std::shared_ptr<const void> owner, const unsigned char* data, size_t size)
      : owner_(std::move(owner)), data_(data), size_(size) {}

  const unsigned char* data() const { return data_; }
  size_t size() const { return size_; }
  // [offset, offset + size), which the caller has checked lies inside.
  SharedBytes view(size_t offset, size_t size) const { return {owner_, data_ + offset, size}; }

 private:
  std::shared_ptr<const void> owner_;
  const unsigned char* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace rotkey::io
