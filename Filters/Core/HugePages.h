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
 * Resizes `values` to n elements, all of them `value` (`keep`: only the new ones), memory
 * allocated for them advised as above before it is written (for large arrays).
 */
template <class T>
void resizeHuge(std::vector<T>& values, std::size_t n, const T& value = T(), bool keep = false)
{
  if (values.capacity() < n)
  {
    std::vector<T> larger;
    larger.reserve(n);
    adviseHugePages(larger.data(), n * sizeof(T));
    if (keep)
    {
      larger.assign(values.begin(), values.end());
    }
    values.swap(larger);
  }
  if (keep)
  {
    values.resize(n, value);
  }
  else
  {
    values.assign(n, value);
  }
}
}

#endif
