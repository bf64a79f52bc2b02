// What rotkey asks of the kernel and the C library about memory, behind one-line calls: the
// only place that knows about mmap, madvise, mallopt and prefetch instructions.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace rotkey::platform {

// A read-only private mapping of the whole of the regular file `path`, and its size; null
// (and nothing left open) when it is not a regular file, is empty, or cannot be mapped. The
// mapping lasts as long as the returned owner. Cost: one open, fstat and mmap.
std::shared_ptr<const void> mapFile(const std::string& path, size_t* size);

// Hands the whole pages inside [data, data + size) of a private read-only mapping back to the
// kernel: read again, they come from the file. Each call interrupts the other cores to flush
// their TLBs, so callers gather ranges first (io::PageRelease).
void releasePages(const void* data, size_t size);

// Asks for [data, data + size) to be backed by 2 MiB pages where the kernel can (transparent
// huge pages): hundreds of page faults for a big buffer instead of tens of thousands. Call it
// before the memory is first touched; it changes nothing else.
void adviseHugePages(const void* data, size_t size);

// Keeps blocks freed by one channel's work for the next instead of handing them back to the
// system (which zeroes them and faults them in again), and maps only blocks of 64 MiB or more
// (whole input and output buffers) on their own, so that freeing those returns them. Call it
// once, first in main.
void keepFreedBlocksForReuse();

// Starts loading the cache line at `address` for a read soon; no effect on what runs.
inline void prefetch(const void* address) {
#if defined(__GNUC__)
  __builtin_prefetch(address);
#else
  (void)address;
#endif
}

// Asks for the element 64 after item k of a pass over `items` (or the last). Each of a
// channel's passes over its keys (reading, the walk, encoding) writes more than the core's
// cache holds, so the next finds most of them gone; 64 keys, 2 KiB, cover a few samples'
// memory latency.
template <typename T>
inline void prefetchAfter(const std::vector<T>& items, size_t k) {
  if (!items.empty()) prefetch(&items[std::min(k + 64, items.size() - 1)]);
}

}  // namespace rotkey::platform
