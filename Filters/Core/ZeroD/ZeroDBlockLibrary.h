#pragma once
// Shared helpers of the block implementations (internal to the 0D solver).

#include "ZeroDBlockTypes.h"
#include "ZeroDBlocks.h"

#include <memory>
#include <optional>
#include <string>

namespace vesselmorph::zerod
{

/// @brief Reads parameters by name, with the catalogue's defaults for optional ones.
class ParameterReader
{
public:
  ParameterReader(const std::string& type, const ParameterMap& parameters)
    : spec_(*findBlockType(type))
    , parameters_(parameters)
  {
  }

  ParameterValue operator[](const std::string& name) const
  {
    auto it = parameters_.find(name);
    if (it != parameters_.end())
    {
      return it->second;
    }
    const ParameterSpec* parameter = spec_.find(name);
    return ParameterValue(parameter ? parameter->defaultValue : 0.0);
  }

private:
  const BlockTypeSpec& spec_;
  const ParameterMap& parameters_;
};

/// Local variable indices of a block with one inlet and one outlet node.
enum TwoPort
{
  P_IN = 0,
  Q_IN = 1,
  P_OUT = 2,
  Q_OUT = 3
};

// Block families; each returns nullptr for a type it does not implement.

/// BloodVessel, BloodVesselCRL, BloodVesselRC and the junctions.
std::unique_ptr<Block> createVesselBlock(
  const std::string& type, const std::string& name, const ParameterReader& p, double period);

/// FLOW, PRESSURE, RESISTANCE, RCR, CORONARY, CORONARY_VAR_RES.
std::unique_ptr<Block> createBoundaryBlock(
  const std::string& type, const std::string& name, const ParameterReader& p, double period);

/// Closed-loop heart and its boundary conditions, valves and chambers.
std::unique_ptr<Block> createHeartBlock(const std::string& type, const std::string& name,
  const ParameterReader& p, double period, const std::optional<ActivationFunction>& activation);

} // namespace vesselmorph::zerod
