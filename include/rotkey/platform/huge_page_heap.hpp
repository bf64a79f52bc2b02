// glibc's malloc backs its heap with transparent huge pages only when told so as the process
// starts (the documented tunable GLIBC_TUNABLES=glibc.malloc.hugetlb=1; the usual kernel
// setting, "madvise", gives none otherwise). A big input's work holds its output and each
// channel's blocks on that heap, and in 4 KiB pages 100 MB is 25,000 page faults, and as many
// pages to free at exit (docs/performance.md has what it saves). So for a big input rotkey
// starts itself again, once, with the tunable added.
#pragma once

#include <cstdint>
#include <string>

namespace rotkey::platform {

// An input at least this big is worth the restart (about a millisecond).
constexpr uint64_t kHugePageHeapInputBytes = uint64_t(64) << 20;

// GLIBC_TUNABLES as it should be for the restart: `current` (the variable's value, or null)
// with the huge page tunable added. Empty when `current` sets glibc.malloc.hugetlb already:
// then there is nothing to restart for (and a restarted process does not restart again).
std::string tunablesWithHugePageHeap(const char* current);

// Restarts the process with tunablesWithHugePageHeap when an argument names a regular file of
// kHugePageHeapInputBytes or more; returns if it does not (or cannot: then nothing changed).
// Call it first in main, before anything is read or written.
void restartWithHugePageHeapForBigInputs(int argc, char** argv);

}  // namespace rotkey::platform
