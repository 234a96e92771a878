// libFuzzer target: svZeroDSolver JSON input must give a model or a clear exception, never a crash.
#include "ZeroDJson.h"
#include "ZeroDModel.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const auto model = vesselmorph::zerod::parseModelText(std::string(reinterpret_cast<const char*>(data), size));
    vesselmorph::zerod::validateModel(model);
  }
  catch (const std::runtime_error&) // InputError and its kin: the message is the answer
  {
  }
  return 0;
}
