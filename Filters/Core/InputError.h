#ifndef vesselmorph_InputError_h
#define vesselmorph_InputError_h

#include <stdexcept>

namespace vesselmorph
{
/**
 * @brief Error in the data handed to VesselMorph: the vessel model's centerlines and surfaces,
 * 0D models and boundary-condition files. The message says what and where.
 */
class InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};
}

#endif
