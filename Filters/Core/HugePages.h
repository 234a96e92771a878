#ifndef vesselmorph_HugePages_h
#define vesselmorph_HugePages_h

#include <cstddef>
#include <vector>

namespace vesselmorph
{
/**
 * Asks the kernel to back the 2 MiB-aligned part of [data, data + bytes) with transparent huge
 * pages (Linux, where they are on "madvise"; nothing elsewhere). Call it before the memory is
 * first written: a fresh 4 KiB page can cost ~12 µs on virtual machines (3 ms a megabyte), a
 * huge page a fraction of that per byte, and large first-run buffers are mostly that cost.
 */
void adviseHugePages(const void* data, std::size_t bytes);

/** Capacity for n elements, advised as above before any is written (for large arrays). */
template <class T>
void reserveHuge(std::vector<T>& values, std::size_t n)
{
  values.reserve(n);
  adviseHugePages(values.data(), values.capacity() * sizeof(T));
}
}

#endif
