#ifndef vesselmorph_SharedArray_h
#define vesselmorph_SharedArray_h

#include "HugePages.h"

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

namespace vesselmorph
{
/** @brief A read-only view of contiguous elements: of a std::vector, a SharedArray or raw memory. */
template <class T>
class ArrayView
{
public:
  ArrayView() = default;
  ArrayView(const T* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  template <class Allocator>
  ArrayView(const std::vector<T, Allocator>& values)
    : Data(values.data())
    , Size(values.size())
  {
  }
  const T* data() const { return Data; }
  std::size_t size() const { return Size; }
  bool empty() const { return Size == 0; }
  const T& operator[](std::size_t i) const { return Data[i]; }
  const T* begin() const { return Data; }
  const T* end() const { return Data + Size; }
  const T& front() const { return Data[0]; }
  const T& back() const { return Data[Size - 1]; }

protected:
  const T* Data = nullptr;
  std::size_t Size = 0;
};

/**
 * @brief An array that owns its elements, or borrows memory kept alive by a keeper (a VTK array
 * read without copying it). Copies of a borrowed array borrow too; writing to one copies the
 * elements into its own storage first, so borrowed memory is never written.
 */
template <class T>
class SharedArray : public ArrayView<T>
{
public:
  SharedArray() = default;
  SharedArray(HugeVector<T> values)
    : Owned(std::move(values))
  {
    point();
  }
  SharedArray(const std::vector<T>& values)
    : Owned(values.begin(), values.end())
  {
    point();
  }
  SharedArray(std::initializer_list<T> values)
    : Owned(values)
  {
    point();
  }
  /** Borrows `size` elements at `data`, valid while `keeper` lives. */
  static SharedArray borrow(const T* data, std::size_t size, std::shared_ptr<const void> keeper)
  {
    SharedArray array;
    array.Keeper = std::move(keeper);
    array.Data = data;
    array.Size = size;
    return array;
  }

  SharedArray(const SharedArray& other)
    : Owned(other.Owned)
    , Keeper(other.Keeper)
  {
    other.Keeper ? (void)(Data = other.Data, Size = other.Size) : point();
  }
  SharedArray(SharedArray&& other) noexcept
    : Owned(std::move(other.Owned))
    , Keeper(std::move(other.Keeper))
  {
    Keeper ? (void)(Data = other.Data, Size = other.Size) : point();
    other.Owned.clear();
    other.Keeper.reset();
    other.point();
  }
  SharedArray& operator=(SharedArray other) noexcept
  {
    swap(other);
    return *this;
  }
  void swap(SharedArray& other) noexcept
  {
    Owned.swap(other.Owned);
    Keeper.swap(other.Keeper);
    std::swap(Data, other.Data);
    std::swap(Size, other.Size);
    if (!Keeper)
    {
      point();
    }
    if (!other.Keeper)
    {
      other.point();
    }
  }

  // Writing (to the array's own storage; reading never copies).
  void push_back(const T& value) { own().push_back(value), point(); }
  template <class... Args>
  void emplace_back(Args&&... args)
  {
    own().emplace_back(std::forward<Args>(args)...), point();
  }
  void resize(std::size_t size) { own().resize(size), point(); }
  void assign(std::size_t size, const T& value) { own().assign(size, value), point(); }
  void append(std::size_t count, const T& value) { own().insert(Owned.end(), count, value), point(); }
  void clear() { own().clear(), point(); }

private:
  HugeVector<T>& own()
  {
    if (Keeper)
    {
      Owned.assign(Data, Data + Size);
      Keeper.reset();
      point();
    }
    return Owned;
  }
  void point()
  {
    Data = Owned.data();
    Size = Owned.size();
  }

  using ArrayView<T>::Data;
  using ArrayView<T>::Size;
  HugeVector<T> Owned;
  std::shared_ptr<const void> Keeper; // set while borrowing
};
}

#endif
