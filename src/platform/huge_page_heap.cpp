#include "rotkey/platform/huge_page_heap.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

namespace rotkey::platform {
namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";

bool namesBigFile(const char* argument) {
  struct stat info {};
  return ::stat(argument, &info) == 0 && S_ISREG(info.st_mode) && static_cast<uint64_t>(info.st_size) >= kHugePageHeapInputBytes;
}

}  // namespace

std::string tunablesWithHugePageHeap(const char* current) {
  const std::string setting = std::string(kTunable) + "=1";
  if (current == nullptr || *current == '\0') return setting;
  // Tunables are name=value pairs joined by ':'.
  const std::string existing = current;
  const std::string name = std::string(kTunable) + "=";
  for (size_t begin = 0; begin < existing.size();) {
    if (existing.compare(begin, name.size(), name) == 0) return "";
    const size_t colon = existing.find(':', begin);
    begin = colon == std::string::npos ? existing.size() : colon + 1;
  }
  return existing + ":" + setting;
}

void restartWithHugePageHeapForBigInputs(int argc, char** argv) {
  const char* current = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = tunablesWithHugePageHeap(current);
  if (tunables.empty()) return;
  bool big = false;
  for (int i = 1; i < argc && !big; ++i) big = namesBigFile(argv[i]);
  if (!big) return;
  const std::string saved = current != nullptr ? current : "";
  if (::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);  // returns only if it failed: carry on as we are
  if (current != nullptr) ::setenv("GLIBC_TUNABLES", saved.c_str(), 1);
  else ::unsetenv("GLIBC_TUNABLES");
}

}  // namespace rotkey::platform
