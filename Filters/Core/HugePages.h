#ifndef vesselmorph_HugePages_h
#define vesselmorph_HugePages_h

#include <cstddef>
#include <cstdlib>
#include <new>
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

/**
 * @brief A fixed-size array of trivially copyable elements, uninitialised, allocated on a 2 MiB
 * boundary and advised as above: all of it can be huge pages, however small (for large
 * scratch arrays written once).
 */
template <class T>
class HugeBuffer
{
public:
  explicit HugeBuffer(std::size_t n)
    : Size(n)
  {
    constexpr std::size_t Huge = std::size_t(1) << 21;
    const std::size_t bytes = (n * sizeof(T) + Huge - 1) / Huge * Huge;
    Data = static_cast<T*>(bytes > 0 ? std::aligned_alloc(Huge, bytes) : nullptr);
    if (bytes > 0 && !Data)
    {
      throw std::bad_alloc();
    }
    adviseHugePages(Data, bytes);
  }
  ~HugeBuffer() { std::free(Data); }
  HugeBuffer(const HugeBuffer&) = delete;
  HugeBuffer& operator=(const HugeBuffer&) = delete;
  T& operator[](std::size_t i) { return Data[i]; }
  const T& operator[](std::size_t i) const { return Data[i]; }
  std::size_t size() const { return Size; }

private:
  T* Data = nullptr;
  std::size_t Size = 0;
};

/**
 * Memory for `bytes`: from 1 MiB on, on a 2 MiB boundary and in whole 2 MiB, advised as above
 * (all of it can be huge pages); less from operator new. Released by releaseHuge with the
 * same size.
 */
void* allocateHuge(std::size_t bytes);
void releaseHuge(void* data, std::size_t bytes) noexcept;

/** @brief The allocator of HugeVector: allocateHuge and releaseHuge. */
template <class T>
struct HugeAllocator
{
  using value_type = T;
  HugeAllocator() = default;
  template <class U>
  HugeAllocator(const HugeAllocator<U>&) noexcept
  {
  }
  T* allocate(std::size_t n) { return static_cast<T*>(allocateHuge(n * sizeof(T))); }
  void deallocate(T* data, std::size_t n) noexcept { releaseHuge(data, n * sizeof(T)); }
  template <class U>
  bool operator==(const HugeAllocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool operator!=(const HugeAllocator<U>&) const noexcept
  {
    return false;
  }
};

/**
 * @brief A std::vector whose large buffers are huge pages: for arrays of one element a vertex
 * or triangle, which a first run writes fresh (a megabyte of 4 KiB pages costs ~3 ms on a
 * virtual machine, of huge pages ~0.1 ms).
 */
template <class T>
using HugeVector = std::vector<T, HugeAllocator<T>>;
}

#endif
