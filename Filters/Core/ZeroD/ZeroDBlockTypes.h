#pragma once
// Catalogue of the svZeroDSolver block types this solver implements: which section of the
// input they belong to and which parameters they take. Shared by the JSON reader (to know
// how to read each value) and the model validation.

#include "ZeroDModel.h"

#include <string>
#include <vector>

namespace vesselmorph::zerod
{

/// @brief The input section a block type may appear in.
enum class BlockCategory
{
  Vessel,
  Junction,
  BoundaryCondition,
  Chamber,
  Valve,
  Heart
};

/// @brief How a parameter is given in the input.
enum class ParameterKind
{
  Scalar, ///< a number
  Series, ///< a number or an array with a matching time array "t"
  List,   ///< an array without times (per-outlet values)
  Text    ///< a non-numeric entry (block names, flags): not a model parameter
};

/// @brief One input parameter of a block type.
struct ParameterSpec
{
  std::string name;
  ParameterKind kind = ParameterKind::Scalar;
  bool optional = false;
  double defaultValue = 0.0;
  bool nonNegative = false; ///< resistances, capacitances, inductances
  bool positive = false;    ///< values the equations divide by or scale with
};

/// @brief A block type and its parameters.
struct BlockTypeSpec
{
  std::string type;
  BlockCategory category;
  std::vector<ParameterSpec> parameters;

  const ParameterSpec* find(const std::string& parameterName) const;
};

/// The implemented block type called `type`, or nullptr.
const BlockTypeSpec* findBlockType(const std::string& type);

/// True for block types svZeroDSolver defines but this solver does not implement.
bool isKnownUnsupportedBlockType(const std::string& type);

/// Human-readable category name ("boundary condition", "vessel", ...).
std::string categoryName(BlockCategory category);

} // namespace vesselmorph::zerod
