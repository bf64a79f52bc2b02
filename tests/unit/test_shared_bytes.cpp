// A mapped input hands the pages its readers are done with back to the kernel in batches
// (PageRelease): the pages stay until a batch is full, then the whole pages inside every range
// noted go, across the ends of ranges that touch.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "rotkey/io/file.hpp"
#include "rotkey/io/shared_bytes.hpp"

namespace rotkey::io {
namespace {

// Whether the page holding p is in this process's memory (/proc/self/pagemap, bit 63).
bool resident(const unsigned char* p) {
  const long page = ::sysconf(_SC_PAGESIZE);
  const int fd = ::open("/proc/self/pagemap", O_RDONLY);
  uint64_t entry = 0;
  const off_t at = static_cast<off_t>(reinterpret_cast<uintptr_t>(p) / static_cast<uintptr_t>(page) * sizeof(entry));
  const bool read = fd >= 0 && ::pread(fd, &entry, sizeof(entry), at) == static_cast<ssize_t>(sizeof(entry));
  if (fd >= 0) ::close(fd);
  EXPECT_TRUE(read);
  return (entry >> 63) & 1;
}

// Anonymous memory without huge pages shows exactly which pages a release took: they read as
// zeros afterwards. (A mapped file's huge pages may go whole, with the pages around a range.)
TEST(PageRelease, ReleasesTheWholePagesOfABatchAcrossTheEndsOfRangesThatTouch) {
  const size_t page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  const size_t size = size_t(40) << 20;
  void* memory = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(memory, MAP_FAILED);
  ::madvise(memory, size, MADV_NOHUGEPAGE);
  auto* base = static_cast<unsigned char*>(memory);
  for (size_t k = 0; k < size; k += page) base[k] = base[k + page - 1] = 1;
  PageRelease release;
  // Two ranges that meet mid-page, 10 MiB in all: less than a batch, so nothing goes.
  const size_t middle = (size_t(5) << 20) + page / 2;
  release.add(base + page / 2, base + middle);
  release.add(base + middle, base + (size_t(10) << 20));
  EXPECT_TRUE(resident(base + page));
  EXPECT_TRUE(resident(base + middle));
  // A third, apart from them, fills the batch: the whole pages inside all three go, the page
  // where the first two meet among them; the partial page at the start stays, as does all
  // between the ranges.
  release.add(base + (size_t(20) << 20), base + (size_t(28) << 20));
  EXPECT_TRUE(resident(base));
  EXPECT_EQ(base[0], 1);
  EXPECT_FALSE(resident(base + page));
  EXPECT_FALSE(resident(base + middle));
  EXPECT_FALSE(resident(base + (size_t(10) << 20) - page));
  EXPECT_TRUE(resident(base + (size_t(10) << 20)));
  EXPECT_TRUE(resident(base + (size_t(15) << 20)));
  EXPECT_FALSE(resident(base + (size_t(20) << 20)));
  EXPECT_FALSE(resident(base + (size_t(28) << 20) - page));
  EXPECT_TRUE(resident(base + (size_t(28) << 20)));
  EXPECT_EQ(base[middle], 0);  // what went comes back as zeros: the release took it
  // The batch starts again: a small range stays until the next one fills it.
  release.add(base + (size_t(30) << 20), base + (size_t(31) << 20));
  EXPECT_TRUE(resident(base + (size_t(30) << 20)));
  ::munmap(memory, size);
}

// A read of a few bytes may have mapped the large folio around them: the aligned 2 MiB block of
// the file that holds them goes, cut at the end of the mapping, in the same batches.
TEST(PageRelease, ReleasesTheAlignedBlockAroundAReadCutAtTheEnd) {
  const size_t page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  const size_t block = PageRelease::kFolioBytes;
  const size_t size = 20 * block + 3 * page;
  void* memory = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(memory, MAP_FAILED);
  ::madvise(memory, size, MADV_NOHUGEPAGE);
  auto* base = static_cast<unsigned char*>(memory);
  for (size_t k = 0; k < size; k += page) base[k] = 1;
  PageRelease release(base, size);
  // Reads inside blocks 1, 3, 5, ..., 13 (14 MiB: less than a batch) and in the last block,
  // cut short to 3 pages, leave everything; one more, in block 15, fills the batch.
  for (size_t b = 1; b <= 13; b += 2) release.addAround(base + b * block + 5 * page + 17);
  release.addAround(base + size - 1);
  EXPECT_TRUE(resident(base + block));
  EXPECT_TRUE(resident(base + size - page));
  release.addAround(base + 15 * block + block - 1);
  for (size_t b = 1; b <= 15; b += 2) {
    EXPECT_FALSE(resident(base + b * block)) << b;
    EXPECT_FALSE(resident(base + b * block + block - page)) << b;
    EXPECT_TRUE(resident(base + b * block - page)) << b;  // the block before stays
    EXPECT_TRUE(resident(base + b * block + block)) << b;  // and the block after
  }
  EXPECT_FALSE(resident(base + 20 * block));
  EXPECT_FALSE(resident(base + size - page));
  EXPECT_TRUE(resident(base + 20 * block - page));
  ::munmap(memory, size);
}

TEST(SharedBytes, AMappedFileReadsTheSameAfterItsPagesWent) {
  const std::string path = ::testing::TempDir() + "rotkey_shared_bytes_test.bin";
  std::vector<unsigned char> contents(size_t(40) << 20);
  for (size_t k = 0; k < contents.size(); ++k) contents[k] = static_cast<unsigned char>(k * 7 + k / 4096);
  FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(std::fwrite(contents.data(), 1, contents.size(), file), contents.size());
  std::fclose(file);
  Result<SharedBytes> mapped = readInputShared(path);
  ASSERT_TRUE(mapped.ok());
  const SharedBytes& bytes = mapped.value();
  ASSERT_EQ(bytes.size(), contents.size());
  const unsigned char* base = bytes.data();
  ASSERT_EQ(std::memcmp(base, contents.data(), contents.size()), 0);
  bytes.view(0, size_t(20) << 20).dropPages(base, size_t(20) << 20);
  EXPECT_FALSE(resident(base + (size_t(10) << 20)));
  EXPECT_EQ(std::memcmp(base, contents.data(), contents.size()), 0);
  // Reads around single bytes, block by block (8 blocks fill a batch): from the mapping's start.
  const size_t block = PageRelease::kFolioBytes;
  for (size_t b = 10; b < 18; ++b) bytes.dropPagesAround(base + b * block + 12345);
  EXPECT_FALSE(resident(base + 10 * block));
  EXPECT_FALSE(resident(base + 18 * block - 1));
  EXPECT_EQ(std::memcmp(base, contents.data(), contents.size()), 0);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rotkey::io
