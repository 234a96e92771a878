#ifndef vesselmorph_Parallel_h
#define vesselmorph_Parallel_h

#include <cstddef>
#include <functional>

namespace vesselmorph
{
/** Work on the items [begin, end). */
using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;
/** Runs `body` over [0, n) in chunks, possibly on several threads. */
using ParallelFor = void (*)(std::size_t n, const RangeBody& body);

/**
 * Sets how the core's loops over points run; sequential until set. The VTK layer installs
 * vtkSMPTools here so that the core's loops follow VTK's SMP backend and thread settings
 * without the core depending on VTK.
 */
void setParallelFor(ParallelFor implementation);

/** Runs body over [0, n); bodies must only write to their own items. */
void parallelFor(std::size_t n, const RangeBody& body);
}

#endif
