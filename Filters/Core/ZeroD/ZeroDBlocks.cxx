#include "ZeroDBlocks.h"
#include "ZeroDBlockLibrary.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vesselmorph::zerod
{

// ---------------------------------------------------------------------------------------------
// Parameter

Parameter::Parameter(const ParameterValue& input, double cardiacPeriod)
  : period_(cardiacPeriod)
  , periodic_(input.periodic)
{
  values_ = input.values;
  if (values_.size() > 1 && input.isTimeSeries())
  {
    times_ = input.times;
    period_ = times_.back() - times_.front();
  }
  mean_ = std::accumulate(values_.begin(), values_.end(), 0.0) / double(values_.size());
  current_ = evaluate(0.0);
}

double Parameter::evaluate(double time) const
{
  if (times_.empty())
  {
    return values_.front();
  }
  const double t = periodic_
    ? times_.front() + std::fmod(time - times_.front(), period_)
    : std::clamp(time, times_.front(), times_.back());
  auto upper = std::lower_bound(times_.begin(), times_.end(), t);
  size_t k = std::min<size_t>(upper - times_.begin(), times_.size() - 1);
  if (times_[k] == t)
  {
    return values_[k];
  }
  const size_t m = k ? k - 1 : 1; // before the first sample: extrapolate the first segment
  return values_[m] + (values_[k] - values_[m]) / (times_[k] - times_[m]) * (t - times_[m]);
}

void Parameter::update(double time)
{
  if (steady_)
  {
    current_ = steadyOverride_ ? *steadyOverride_ : mean_;
  }
  else
  {
    current_ = evaluate(time);
  }
}

void Parameter::setSteady(bool steady, std::optional<double> steadyOverride)
{
  steady_ = steady;
  steadyOverride_ = steadyOverride;
}

// ---------------------------------------------------------------------------------------------
// Block

Block::Block(std::string name)
  : name_(std::move(name))
{
}

void Block::assignDofs(std::vector<int> variables, std::vector<int> equations)
{
  var_ = std::move(variables);
  eq_ = std::move(equations);
}

void Block::updateParameters(double time)
{
  for (auto& parameter : parameters_)
  {
    parameter.update(time);
  }
}

void Block::setSteady(bool steady)
{
  steady_ = steady;
  for (auto& parameter : parameters_)
  {
    parameter.setSteady(steady);
  }
}

int Block::addParameter(const ParameterValue& input, double cardiacPeriod)
{
  parameters_.emplace_back(input, cardiacPeriod);
  return static_cast<int>(parameters_.size()) - 1;
}
std::unique_ptr<Block> createBlock(const std::string& type, const std::string& name,
  const ParameterMap& parameters, const std::optional<ActivationFunction>& activation,
  double cardiacPeriod)
{
  if (!findBlockType(type))
  {
    throw InputError("Unknown block type '" + type + "' for block '" + name + "'");
  }
  const ParameterReader p(type, parameters);
  if (auto block = createVesselBlock(type, name, p, cardiacPeriod))
    return block;
  if (auto block = createBoundaryBlock(type, name, p, cardiacPeriod))
    return block;
  if (auto block = createHeartBlock(type, name, p, cardiacPeriod, activation))
    return block;
  throw InputError("Block type '" + type + "' is catalogued but has no implementation");
}

} // namespace vesselmorph::zerod
