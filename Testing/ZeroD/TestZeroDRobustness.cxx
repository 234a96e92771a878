// Mutated inputs must never crash or leak other exceptions: every outcome is a result, an
// InputError or a SolverError.

#include "ZeroDJson.h"
#include "ZeroDSolver.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>

using namespace vesselmorph::zerod;
using vesselmorph::InputError;
using nlohmann::json;

namespace
{

json bifurcation()
{
  return json::parse(R"({
    "simulation_parameters": {"number_of_cardiac_cycles": 2,
      "number_of_time_pts_per_cardiac_cycle": 5, "steady_initial": true},
    "vessels": [
      {"vessel_id": 0, "vessel_name": "trunk", "zero_d_element_type": "BloodVessel",
       "zero_d_element_values": {"R_poiseuille": 100.0, "C": 1e-4, "L": 1.0,
                                 "stenosis_coefficient": 0.5},
       "boundary_conditions": {"inlet": "INFLOW"}},
      {"vessel_id": 1, "vessel_name": "left", "zero_d_element_type": "BloodVessel",
       "zero_d_element_values": {"R_poiseuille": 100.0},
       "boundary_conditions": {"outlet": "RCR"}},
      {"vessel_id": 2, "vessel_name": "right", "zero_d_element_type": "BloodVessel",
       "zero_d_element_values": {"R_poiseuille": 100.0},
       "boundary_conditions": {"outlet": "COR"}}],
    "junctions": [{"junction_name": "J0", "junction_type": "NORMAL_JUNCTION",
                   "inlet_vessels": [0], "outlet_vessels": [1, 2]}],
    "boundary_conditions": [
      {"bc_name": "INFLOW", "bc_type": "FLOW",
       "bc_values": {"Q": [1.0, 5.0, 1.0], "t": [0.0, 0.5, 1.0]}},
      {"bc_name": "RCR", "bc_type": "RCR",
       "bc_values": {"Rp": 100.0, "C": 1e-4, "Rd": 1000.0, "Pd": 0.0}},
      {"bc_name": "COR", "bc_type": "CORONARY",
       "bc_values": {"Ra1": 100.0, "Ra2": 100.0, "Rv1": 100.0, "Ca": 1e-4, "Cc": 1e-4,
                     "Pim": [0.0, 10.0], "t": [0.0, 1.0], "P_v": 0.0}}]
  })");
}

/// Calls `visit` with a pointer to every value in the document, depth first.
void forEachValue(const json& document, const std::function<void(const json::json_pointer&)>& visit,
  const json::json_pointer& at = json::json_pointer())
{
  visit(at);
  const json& value = document.at(at);
  if (value.is_object())
  {
    for (const auto& [key, child] : value.items())
      forEachValue(document, visit, at / key);
  }
  else if (value.is_array())
  {
    for (size_t i = 0; i < value.size(); ++i)
      forEachValue(document, visit, at / i);
  }
}

} // namespace

TEST(ZeroDRobustness, MutatedInputsOnlyRaiseModelErrors)
{
  const json original = bifurcation();
  const std::vector<json> replacements = { json(), json("text"), json(-1.0), json(0.0),
    json(1e300), json(3), json::array(), json::array({ 1.0 }), json::object(), json(true) };
  int mutations = 0;
  forEachValue(original, [&](const json::json_pointer& at) {
    std::vector<json> variants;
    for (const auto& replacement : replacements)
    {
      json mutated = original;
      mutated[at] = replacement;
      variants.push_back(std::move(mutated));
    }
    if (!at.empty() && original.at(at.parent_pointer()).is_object())
    {
      json without = original;
      without[at.parent_pointer()].erase(at.back());
      variants.push_back(std::move(without));
    }
    for (const auto& input : variants)
    {
      ++mutations;
      try
      {
        solve(parseModel(input));
      }
      catch (const InputError&)
      {
      }
      catch (const SolverError&)
      {
      }
      catch (const std::exception& error)
      {
        ADD_FAILURE() << "mutation at " << at.to_string() << " raised " << error.what();
      }
    }
  });
  EXPECT_GT(mutations, 300);
}
