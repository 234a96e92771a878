// libFuzzer target: any points and polylines must give a vessel tree or a clear InputError.
// Input layout: a byte n of points, n points of three int8 coordinates (small integers make
// coincident and overlapping paths likely), then polylines as runs of point ids ended by 255,
// then optionally one radius byte per point.
#include "VesselTree.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  vesselmorph::CenterlineInput input;
  const std::size_t n = data[0] % 64;
  std::size_t at = 1;
  for (std::size_t i = 0; i < n && at + 3 <= size; ++i, at += 3)
  {
    input.points.emplace_back(static_cast<std::int8_t>(data[at]), static_cast<std::int8_t>(data[at + 1]),
      static_cast<std::int8_t>(data[at + 2]));
  }
  std::vector<std::int64_t> line;
  for (; at < size && input.lines.size() < 32; ++at)
  {
    if (data[at] == 255)
    {
      input.lines.push_back(line);
      line.clear();
      if (at + 1 < size && data[at + 1] == 254) // radii follow
      {
        at += 2;
        break;
      }
      continue;
    }
    line.push_back(input.points.empty() ? data[at] : data[at] % (input.points.size() + 1));
  }
  if (!line.empty())
  {
    input.lines.push_back(line);
  }
  for (; at < size && input.radius.size() < input.points.size(); ++at)
  {
    input.radius.push_back(0.25 * data[at] - 1.0);
  }
  if (!input.radius.empty() && input.radius.size() != input.points.size())
  {
    input.radius.clear();
  }
  try
  {
    const auto tree = vesselmorph::VesselTree::fromCenterlines(input);
    (void)tree.closestPoint(vesselmorph::Vec3(1.0, 2.0, 3.0));
  }
  catch (const vesselmorph::InputError&)
  {
  }
  return 0;
}
