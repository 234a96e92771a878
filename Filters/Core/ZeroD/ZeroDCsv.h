#pragma once
// CSV output in svZeroDSolver's layouts.

#include "ZeroDSolver.h"

#include <ostream>

namespace vesselmorph::zerod
{

/**
 * @brief Writes a result as svZeroDSolver does, following the result's output options:
 * vessel-based `name,time,flow_in,flow_out,pressure_in,pressure_out` (one row per vessel and
 * time) or variable-based `name,time,y`; `ydot`/`d_*` columns with `derivative`; a single row
 * per vessel or variable with an empty time for `meanOnly`.
 */
void writeCsv(const Result& result, std::ostream& out);

} // namespace vesselmorph::zerod
