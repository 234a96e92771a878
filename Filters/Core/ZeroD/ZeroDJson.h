#pragma once
// Reader for svZeroDSolver's JSON input format.

#include "ZeroDModel.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace vesselmorph::zerod
{

/**
 * @brief Builds a Model from svZeroDSolver JSON (`simulation_parameters`, `vessels`,
 * `junctions`, `boundary_conditions`, `valves`, `chambers`, `initial_condition`, ...).
 *
 * Unknown top-level keys (e.g. calibration data) are ignored; unknown block parameters are
 * errors. The result is validated with validateModel().
 * @throws InputError naming the offending key or block.
 */
Model parseModel(const nlohmann::json& input);

/// Parses JSON text; malformed JSON raises InputError with the parser's position.
Model parseModelText(const std::string& text);

/// Reads and parses a JSON file.
Model readModelFile(const std::string& path);

/**
 * @brief svZeroDSolver JSON for a model (e.g. one built from centerlines), readable by
 * svZeroDSolver and by parseModel(). Junctions list `inlet_vessels`/`outlet_vessels` by id when
 * they join only vessels with ids, else `inlet_blocks`/`outlet_blocks` by name.
 */
nlohmann::json toJson(const Model& model);

/// Writes toJson(model) to a file (indented).
void writeModelFile(const Model& model, const std::string& path);

} // namespace vesselmorph::zerod
