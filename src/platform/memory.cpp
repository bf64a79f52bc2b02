#include "rotkey/platform/memory.hpp"

#include <fcntl.h>
#include <malloc.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>

namespace rotkey::platform {
namespace {

// madvise for the pages of `page` bytes that lie wholly inside [data, data + size).
void adviseWholePages(const void* data, size_t size, uintptr_t page, int advice) {
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + page - 1) & ~(page - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + size) & ~(page - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, advice);
}

}  // namespace

std::shared_ptr<const void> mapFile(const std::string& path, size_t* size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode) || info.st_size <= 0) {
    ::close(fd);
    return nullptr;
  }
  const size_t bytes = static_cast<size_t>(info.st_size);
  void* mapped = ::mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (mapped == MAP_FAILED) return nullptr;
  *size = bytes;
  return std::shared_ptr<const void>(mapped, [bytes](const void* p) { ::munmap(const_cast<void*>(p), bytes); });
}

void releasePages(const void* data, size_t size) {
  static const auto page = static_cast<uintptr_t>(::sysconf(_SC_PAGESIZE));
  adviseWholePages(data, size, page, MADV_DONTNEED);
}

void adviseHugePages(const void* data, size_t size) { adviseWholePages(data, size, uintptr_t(2) << 20, MADV_HUGEPAGE); }

void keepFreedBlocksForReuse() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace rotkey::platform
