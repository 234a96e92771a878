#include "ZeroDModelBuilder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace vesselmorph::zerod
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/** Arc-length pieces of a branch, alternating healthy and narrowed. */
std::vector<std::pair<double, double>> pieces(const Branch& branch, double threshold, std::vector<bool>& stenotic)
{
  const auto& r = branch.radius;
  // Relative to the branch's typical (median) radius: junction bulges do not count as healthy.
  std::vector<double> sorted = r;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double level = std::sqrt(1.0 - threshold) * sorted[sorted.size() / 2]; // area threshold, as a radius
  std::vector<std::pair<double, double>> result;
  stenotic.clear();
  double start = 0.0;
  bool narrowed = r.front() < level;
  for (size_t i = 1; i < r.size(); ++i)
  {
    const bool now = r[i] < level;
    if (now != narrowed)
    {
      // The crossing point between samples i-1 and i.
      const double w = (level - r[i - 1]) / (r[i] - r[i - 1]);
      const double s = branch.arc[i - 1] + w * (branch.arc[i] - branch.arc[i - 1]);
      if (s > start)
      {
        result.push_back({ start, s });
        stenotic.push_back(narrowed);
      }
      start = s;
      narrowed = now;
    }
  }
  result.push_back({ start, branch.length() });
  stenotic.push_back(narrowed);
  return result;
}
}

Waveform readFlowFile(std::istream& in)
{
  Waveform w;
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#')
    {
      continue;
    }
    std::istringstream fields(line);
    double t, q;
    std::string rest;
    if (!(fields >> t >> q) || (fields >> rest) || !std::isfinite(t) || !std::isfinite(q))
    {
      throw InputError("flow file line " + std::to_string(number) + ": expected two numbers, time and flow: \"" +
        line + "\"");
    }
    if (!w.times.empty() && !(t > w.times.back()))
    {
      throw InputError("flow file line " + std::to_string(number) + ": time " + std::to_string(t) +
        " does not increase (previous " + std::to_string(w.times.back()) + ")");
    }
    w.times.push_back(t);
    w.flows.push_back(q);
  }
  if (w.times.size() < 2)
  {
    throw InputError("flow file has " + std::to_string(w.times.size()) + " rows: at least two are needed");
  }
  return w;
}

Waveform physiologicalWaveform(double mean, double period, int points)
{
  if (!(period > 0.0) || points < 3)
  {
    throw InputError("the inflow waveform needs a positive period and at least 3 points");
  }
  Waveform w;
  double sum = 0.0;
  for (int k = 0; k < points; ++k)
  {
    const double tau = static_cast<double>(k) / (points - 1);
    const double q = k == points - 1 ? w.flows.front()
                                     : 0.3 + 2.5 * std::exp(-std::pow((tau - 0.18) / 0.08, 2)) -
        0.25 * std::exp(-std::pow((tau - 0.42) / 0.04, 2));
    w.times.push_back(tau * period);
    w.flows.push_back(q);
    if (k > 0)
    {
      sum += 0.5 * (w.flows[k - 1] + q) * (w.times[k] - w.times[k - 1]);
    }
  }
  for (double& q : w.flows)
  {
    q *= mean * period / sum;
  }
  return w;
}

BuiltModel buildFromTree(const VesselTree& tree, const BuilderOptions& o)
{
  if (!tree.hasRadius())
  {
    throw InputError("the centerlines carry no radius or section area: the 0D model needs the lumen size");
  }
  if (!(o.density > 0.0 && o.viscosity > 0.0 && o.totalResistance > 0.0 && o.lengthScale > 0.0))
  {
    throw InputError("density, viscosity, total resistance and length scale must be positive");
  }
  if (!(o.totalCompliance >= 0.0))
  {
    throw InputError("total compliance must not be negative");
  }
  if (o.inflowTimes.size() != o.inflowValues.size())
  {
    throw InputError("the inflow waveform has " + std::to_string(o.inflowTimes.size()) + " times for " +
      std::to_string(o.inflowValues.size()) + " flows");
  }
  BuiltModel built;
  Model& model = built.model;
  model.simulation.numberOfCardiacCycles = std::max(1, o.cardiacCycles);
  model.simulation.timePointsPerCycle = std::max(2, o.pointsPerCycle);
  model.simulation.steadyInitial = true;

  const auto& branches = tree.branches();
  std::vector<std::vector<int>> branchSegments(branches.size());
  for (size_t b = 0; b < branches.size(); ++b)
  {
    std::vector<bool> stenotic;
    const auto spans = pieces(branches[b], o.stenosisThreshold, stenotic);
    for (size_t k = 0; k < spans.size(); ++k)
    {
      const double begin = spans[k].first, end = spans[k].second;
      const double l = (end - begin) * o.lengthScale;
      if (l <= 0.0)
      {
        continue;
      }
      // Areas over the segment (model units converted to cm).
      auto areaAt = [&](double s) {
        const double r = tree.radius(static_cast<int>(b), s) * o.lengthScale;
        return Pi * r * r;
      };
      // As: the smallest area in the segment; A0: the healthy area, the largest within one
      // segment length on either side (a narrowed segment starts where the area has already fallen).
      double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
      const auto& arc = branches[b].arc;
      const double reach = end - begin;
      for (size_t i = 0; i < arc.size(); ++i)
      {
        if (arc[i] >= begin - reach && arc[i] <= end + reach)
        {
          largest = std::max(largest, areaAt(arc[i]));
        }
        if (arc[i] > begin && arc[i] < end)
        {
          smallest = std::min(smallest, areaAt(arc[i]));
        }
      }
      largest = std::max({ largest, areaAt(begin), areaAt(end) });
      smallest = std::min({ smallest, areaAt(begin), areaAt(end) });
      const double r = std::sqrt(0.5 * (areaAt(begin) + areaAt(end)) / Pi);
      const double R = 8.0 * o.viscosity * l / (Pi * std::pow(r, 4));
      const double L = o.density * l / (Pi * r * r);
      const double stiffness = o.k1 * std::exp(o.k2 * r) + o.k3;
      const double C = 3.0 * l * Pi * r * r / (2.0 * stiffness);
      const double S = o.stenosisKt * o.density / (2.0 * largest * largest) * std::pow(largest / smallest - 1.0, 2);
      Segment segment;
      segment.name = "branch" + std::to_string(b) + "_seg" + std::to_string(branchSegments[b].size());
      segment.branch = static_cast<int>(b);
      segment.begin = begin;
      segment.end = end;
      segment.stenotic = stenotic[k];
      Vessel vessel = Vessel::bloodVessel(segment.name, R, C, L, S);
      vessel.length = l;
      branchSegments[b].push_back(static_cast<int>(model.vessels.size()));
      model.vessels.push_back(vessel);
      built.segments.push_back(segment);
    }
  }
  // Segments of a branch in series; branches joined at the tree's junctions.
  for (size_t b = 0; b < branches.size(); ++b)
  {
    const auto& ids = branchSegments[b];
    for (size_t k = 1; k < ids.size(); ++k)
    {
      model.junctions.push_back(Junction::normal("J_" + model.vessels[ids[k]].name,
        { model.vessels[ids[k - 1]].name }, { model.vessels[ids[k]].name }));
    }
  }
  for (size_t n = 0; n < tree.nodes().size(); ++n)
  {
    const auto& node = tree.nodes()[n];
    if (!node.isJunction())
    {
      continue;
    }
    std::vector<std::string> inlets, outlets;
    for (int b : node.branches)
    {
      if (branchSegments[b].empty())
      {
        continue;
      }
      if (branches[b].endNode == static_cast<int>(n))
      {
        inlets.push_back(model.vessels[branchSegments[b].back()].name);
      }
      else
      {
        outlets.push_back(model.vessels[branchSegments[b].front()].name);
      }
    }
    model.junctions.push_back(Junction::normal("J_node" + std::to_string(n), inlets, outlets));
  }
  // Inlet and outlets.
  auto endName = [&](int node, const std::string& fallback) {
    const auto name = o.endNames.find(node);
    return name == o.endNames.end() ? fallback : name->second;
  };
  const auto& first = branchSegments[0];
  if (first.empty())
  {
    throw InputError("the inlet branch has zero length");
  }
  built.inlet = endName(branches[0].startNode, "INFLOW");
  model.vessels[first.front()].inletBoundary = built.inlet;
  model.boundaryConditions.push_back(o.inflowTimes.empty()
      ? BoundaryCondition::steadyFlow(built.inlet, o.inflow)
      : BoundaryCondition::flow(built.inlet, o.inflowTimes, o.inflowValues));
  double murray = 0.0; // sum of r^3 over the outlets without a given condition
  struct Outlet
  {
    int vessel, node;
    double radius;
  };
  std::vector<Outlet> outlets;
  for (size_t b = 0; b < branches.size(); ++b)
  {
    const int node = branches[b].endNode;
    if (tree.nodes()[node].isEnd() && !branchSegments[b].empty())
    {
      const double r = tree.radius(static_cast<int>(b), branches[b].length()) * o.lengthScale;
      outlets.push_back({ branchSegments[b].back(), node, r });
      murray += o.outletConditions.count(node) ? 0.0 : r * r * r;
    }
  }
  for (const auto& given : o.outletConditions)
  {
    if (std::none_of(outlets.begin(), outlets.end(), [&](const Outlet& outlet) { return outlet.node == given.first; }))
    {
      throw InputError("the boundary condition " + given.second.name + " is given for tree node " +
        std::to_string(given.first) + ", which is not an outlet");
    }
  }
  for (const auto& outlet : outlets)
  {
    const std::string name = endName(outlet.node, "OUTLET_" + model.vessels[outlet.vessel].name);
    model.vessels[outlet.vessel].outletBoundary = name;
    const auto given = o.outletConditions.find(outlet.node);
    if (given != o.outletConditions.end())
    {
      BoundaryCondition bc = given->second;
      bc.name = name;
      auto pim = bc.parameters.find("Pim");
      if (bc.type == "CORONARY" && pim != bc.parameters.end() && !pim->second.isTimeSeries())
      {
        // svZeroDSolver reads Pim as a time series only: a constant one spans the cycle.
        const double period = o.inflowTimes.empty() ? 1.0 : o.inflowTimes.back() - o.inflowTimes.front();
        const double value = pim->second.values.at(0);
        pim->second = ParameterValue({ 0.0, period }, { value, value });
      }
      model.boundaryConditions.push_back(bc);
    }
    else
    {
      // Parallel resistances R_i = R_total * sum(r^3) / r_i^3 add up to R_total.
      const double r3 = std::pow(outlet.radius, 3);
      const double resistance = o.totalResistance * murray / r3;
      model.boundaryConditions.push_back(o.totalCompliance > 0.0
          ? BoundaryCondition::rcr(
              name, 0.09 * resistance, o.totalCompliance * r3 / murray, 0.91 * resistance, o.distalPressure)
          : BoundaryCondition::resistance(name, resistance, o.distalPressure));
    }
    built.outlets.push_back(name);
    built.outletNodes.push_back(outlet.node);
  }
  return built;
}
}
