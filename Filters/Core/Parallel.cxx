#include "Parallel.h"

#include <atomic>

namespace vesselmorph
{
namespace
{
void sequential(std::size_t n, const RangeBody& body)
{
  body(0, n);
}

std::atomic<ParallelFor> Implementation{ &sequential };
}

void setParallelFor(ParallelFor implementation)
{
  Implementation = implementation ? implementation : &sequential;
}

void parallelFor(std::size_t n, const RangeBody& body)
{
  if (n > 0)
  {
    Implementation.load()(n, body);
  }
}
}
