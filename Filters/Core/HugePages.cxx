#include "HugePages.h"

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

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

namespace
{
constexpr std::size_t Huge = std::size_t(1) << 21;
constexpr std::size_t HugeFrom = std::size_t(1) << 20;
std::size_t wholeHugePages(std::size_t bytes)
{
  return (bytes + Huge - 1) / Huge * Huge;
}

/**
 * @brief Blocks released lately, kept resident for the next allocations of their size (a new
 * model's arrays are the sizes of the last one's): a few, and at most a bounded total.
 */
class ReleasedBlocks
{
public:
  void* take(std::size_t bytes)
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    for (auto block = Blocks.begin(); block != Blocks.end(); ++block)
    {
      if (block->second == bytes)
      {
        void* data = block->first;
        Total -= bytes;
        Blocks.erase(block);
        return data;
      }
    }
    return nullptr;
  }
  void keep(void* data, std::size_t bytes)
  {
    std::vector<void*> dropped;
    {
      const std::lock_guard<std::mutex> lock(Mutex);
      Blocks.emplace_back(data, bytes);
      Total += bytes;
      while (Blocks.size() > MaxBlocks || Total > MaxBytes)
      {
        dropped.push_back(Blocks.front().first); // the oldest
        Total -= Blocks.front().second;
        Blocks.erase(Blocks.begin());
      }
    }
    for (void* block : dropped)
    {
      std::free(block);
    }
  }

private:
  static constexpr std::size_t MaxBlocks = 16;
  static constexpr std::size_t MaxBytes = std::size_t(128) << 20; // (what stays resident after a model is gone)
  std::mutex Mutex;
  std::vector<std::pair<void*, std::size_t>> Blocks; // oldest first
  std::size_t Total = 0;
};

// Never destroyed: arrays in other static objects may be released after it would be.
ReleasedBlocks& released()
{
  static auto* blocks = new ReleasedBlocks;
  return *blocks;
}
}

void* allocateHuge(std::size_t bytes)
{
  if (bytes < HugeFrom)
  {
    return ::operator new(bytes);
  }
  const std::size_t whole = wholeHugePages(bytes);
  if (void* data = released().take(whole))
  {
    return data;
  }
  void* data = std::aligned_alloc(Huge, whole);
  if (!data)
  {
    throw std::bad_alloc();
  }
  adviseHugePages(data, whole);
  return data;
}

void releaseHuge(void* data, std::size_t bytes) noexcept
{
  if (bytes < HugeFrom)
  {
    ::operator delete(data);
  }
  else if (data)
  {
    released().keep(data, wholeHugePages(bytes));
  }
}
}
