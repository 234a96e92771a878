// libFuzzer target: SimVascular rcrt.dat and resistance.dat files (and .mdl / .facenames face
// names) must give outlets or a clear exception. The first byte picks the reader.
#include "FaceNames.h"
#include "ZeroDOutlets.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try
  {
    switch (data[0] % 4)
    {
      case 0:
        vesselmorph::zerod::readRcrtFile(in);
        break;
      case 1:
        vesselmorph::zerod::readResistanceFile(in);
        break;
      case 2:
        vesselmorph::readModelFaceNames(in);
        break;
      default:
        vesselmorph::readFaceNamesFile(in);
    }
  }
  catch (const std::runtime_error&)
  {
  }
  return 0;
}
