// libFuzzer target: SimVascular .flow files must give a waveform or a clear exception.
#include "ZeroDModelBuilder.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try
  {
    vesselmorph::zerod::readFlowFile(in);
  }
  catch (const std::runtime_error&)
  {
  }
  return 0;
}
