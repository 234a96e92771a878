#include "HugePages.h"

#include <cstdint>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace vesselmorph
{
void adviseHugePages(const void* data, std::size_t bytes)
{
#ifdef __linux__
  constexpr std::uintptr_t Huge = std::uintptr_t(1) << 21;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + Huge - 1) & ~(Huge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(Huge - 1);
  if (data && end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // (advice: failure is harmless)
  }
#else
  (void)data;
  (void)bytes;
#endif
}
}
