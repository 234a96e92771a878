#include "ZeroDSolver.h"
#include "ZeroDBlocks.h"
#include "ZeroDSparseSystem.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

namespace vesselmorph::zerod
{

int Result::variableIndex(const std::string& name) const
{
  auto it = std::find(variableNames.begin(), variableNames.end(), name);
  return it == variableNames.end() ? -1 : static_cast<int>(it - variableNames.begin());
}

const Result::VesselVariables* Result::findVessel(const std::string& name) const
{
  for (const auto& vessel : vessels)
  {
    if (vessel.name == name)
    {
      return &vessel;
    }
  }
  return nullptr;
}

namespace
{

/// @brief Solution and its time derivative at one time.
struct State
{
  Eigen::VectorXd y;
  Eigen::VectorXd ydot;
};

/// @brief The model as blocks connected by nodes, with global variable/equation numbering.
struct Network
{
  std::vector<std::unique_ptr<Block>> blocks;
  std::vector<Block*> nonlinearBlocks;
  std::vector<std::string> variableNames;
  std::vector<Result::VesselVariables> vessels;
  /// (flow, pressure) variables at each vessel's boundary cap, for cycle-to-cycle error.
  std::vector<std::pair<int, int>> caps;
  double largestWindkesselTimeConstant = 0.0;
  bool hasWindkessel = false;

  int size() const { return static_cast<int>(variableNames.size()); }
};

double cardiacPeriodOf(const Model& model)
{
  auto seriesPeriod = [](const ParameterMap& parameters) -> std::optional<double> {
    for (const auto& [key, value] : parameters)
    {
      if (value.isTimeSeries() && value.values.size() > 1)
      {
        return value.times.back() - value.times.front();
      }
    }
    return std::nullopt;
  };
  if (model.closedLoopHeart)
  {
    return model.closedLoopHeart->cardiacPeriod;
  }
  for (const auto& vessel : model.vessels)
  {
    if (auto period = seriesPeriod(vessel.parameters))
      return *period;
  }
  for (const auto& bc : model.boundaryConditions)
  {
    if (auto period = seriesPeriod(bc.parameters))
      return *period;
  }
  // validateModel() guarantees all periods agree with simulation_parameters.cardiac_period.
  return model.simulation.cardiacPeriod.value_or(1.0);
}

bool isVesselOutput(const std::string& type)
{
  return type == "BloodVessel" || type == "BloodVesselCRL" || type == "ChamberSphere" ||
    type == "LinearElastanceChamber" || type == "PiecewiseValve";
}

/// (upstream, downstream) block pairs in svZeroDSolver's order; each becomes a node.
std::vector<std::pair<std::string, std::string>> listConnections(const Model& model)
{
  std::vector<std::pair<std::string, std::string>> connections;
  for (const auto& vessel : model.vessels)
  {
    if (!vessel.inletBoundary.empty())
      connections.emplace_back(vessel.inletBoundary, vessel.name);
    if (!vessel.outletBoundary.empty())
      connections.emplace_back(vessel.name, vessel.outletBoundary);
  }
  for (const auto& bc : model.boundaryConditions)
  {
    if (bc.coupledBlock.empty() || bc.coupledBlock == "ClosedLoopHeartAndPulmonary")
      continue; // the heart's outlet_blocks connect the latter
    if (bc.coupledAtInlet)
      connections.emplace_back(bc.name, bc.coupledBlock);
    else
      connections.emplace_back(bc.coupledBlock, bc.name);
  }
  for (const auto& junction : model.junctions)
  {
    for (const auto& inlet : junction.inlets)
      connections.emplace_back(inlet, junction.name);
    for (const auto& outlet : junction.outlets)
      connections.emplace_back(junction.name, outlet);
  }
  if (model.closedLoopHeart)
  {
    connections.emplace_back("J_heart_inlet", "CLH");
    for (const auto& bc : model.boundaryConditions)
    {
      const bool returnsToHeart = bc.type == "ClosedLoopRCR" ? bc.closedLoopOutlet
                                                             : bc.type.rfind("ClosedLoop", 0) == 0;
      if (returnsToHeart)
        connections.emplace_back(bc.name, "J_heart_inlet");
    }
    connections.emplace_back("CLH", "J_heart_outlet");
    for (const auto& outlet : model.closedLoopHeart->outletBlocks)
      connections.emplace_back("J_heart_outlet", outlet);
  }
  for (const auto& valve : model.valves)
  {
    connections.emplace_back(valve.upstream, valve.name);
    connections.emplace_back(valve.name, valve.downstream);
  }
  return connections;
}

/// Every block needs the connections its equations assume.
void checkConnectivity(
  const Model& model, const Network& net, const std::vector<std::string>& types)
{
  for (size_t b = 0; b < net.blocks.size(); ++b)
  {
    const Block& block = *net.blocks[b];
    const size_t ins = block.inletNodes.size();
    const size_t outs = block.outletNodes.size();
    const std::string& type = types[b];
    const bool isJunction = type == "NORMAL_JUNCTION" || type == "BloodVesselJunction" ||
      type == "resistive_junction";
    const bool isTerminal = b >= model.vessels.size() &&
      b < model.vessels.size() + model.boundaryConditions.size() &&
      type.rfind("ClosedLoop", 0) != 0;
    if (isTerminal && ins + outs != 1)
    {
      throw InputError("Boundary condition '" + block.name() + "' is connected to " +
        std::to_string(ins + outs) + " blocks; it needs exactly one");
    }
    if (isJunction && (ins == 0 || outs == 0))
    {
      throw InputError("Junction '" + block.name() + "' needs at least one inlet and one outlet");
    }
    if (!isTerminal && !isJunction && (ins != 1 || outs != 1))
    {
      throw InputError("Block '" + block.name() + "' has " + std::to_string(ins) +
        " inlet and " + std::to_string(outs) +
        " outlet connections; it needs exactly one of each (boundary condition or junction)");
    }
  }
}

Network buildNetwork(const Model& model, double period)
{
  Network net;
  std::map<std::string, Block*> byName;
  std::vector<std::string> types;
  auto add = [&](const std::string& type, const std::string& name, const ParameterMap& params,
               const std::optional<ActivationFunction>& activation) {
    net.blocks.push_back(createBlock(type, name, params, activation, period));
    byName[name] = net.blocks.back().get();
    types.push_back(type);
  };
  const std::optional<ActivationFunction> none;
  for (const auto& vessel : model.vessels)
  {
    add(vessel.type, vessel.name, vessel.parameters, none);
  }
  for (const auto& bc : model.boundaryConditions)
  {
    add(bc.type, bc.name, bc.parameters, none);
    if (bc.type == "RCR")
    {
      net.hasWindkessel = true;
      const double tau = bc.parameters.at("Rd").values.front() *
        bc.parameters.at("C").values.front();
      net.largestWindkesselTimeConstant = std::max(net.largestWindkesselTimeConstant, tau);
    }
  }
  for (const auto& junction : model.junctions)
  {
    add(junction.type, junction.name, junction.parameters, none);
  }
  if (model.closedLoopHeart)
  {
    add("ClosedLoopHeartAndPulmonary", "CLH", model.closedLoopHeart->parameters, none);
    add("NORMAL_JUNCTION", "J_heart_inlet", {}, none);
    add("NORMAL_JUNCTION", "J_heart_outlet", {}, none);
  }
  for (const auto& valve : model.valves)
  {
    add(valve.type, valve.name, valve.parameters, none);
  }
  for (const auto& chamber : model.chambers)
  {
    add(chamber.type, chamber.name, chamber.parameters, chamber.activation);
  }

  const auto connections = listConnections(model);
  for (size_t n = 0; n < connections.size(); ++n)
  {
    const auto& [upstream, downstream] = connections[n];
    byName.at(upstream)->outletNodes.push_back(static_cast<int>(n));
    byName.at(downstream)->inletNodes.push_back(static_cast<int>(n));
    net.variableNames.push_back("flow:" + upstream + ":" + downstream);
    net.variableNames.push_back("pressure:" + upstream + ":" + downstream);
  }
  auto flowOf = [](int node) { return 2 * node; };
  auto pressureOf = [](int node) { return 2 * node + 1; };

  checkConnectivity(model, net, types);

  int equations = 0;
  for (size_t b = 0; b < net.blocks.size(); ++b)
  {
    Block& block = *net.blocks[b];
    std::vector<int> variables;
    for (const auto& nodes : { block.inletNodes, block.outletNodes })
    {
      for (int node : nodes)
      {
        variables.push_back(pressureOf(node));
        variables.push_back(flowOf(node));
      }
    }
    for (const auto& internal : block.internalVariableNames())
    {
      variables.push_back(net.size());
      net.variableNames.push_back(internal + ":" + block.name());
    }
    std::vector<int> blockEquations(block.numberOfEquations());
    for (auto& equation : blockEquations)
    {
      equation = equations++;
    }
    block.assignDofs(std::move(variables), std::move(blockEquations));
    if (block.hasSolutionTerms())
    {
      net.nonlinearBlocks.push_back(&block);
    }
    if (isVesselOutput(types[b]))
    {
      const int in = block.inletNodes.front();
      const int out = block.outletNodes.front();
      net.vessels.push_back(
        { block.name(), flowOf(in), flowOf(out), pressureOf(in), pressureOf(out) });
    }
  }
  linkClosedLoopCoronaries(net.blocks);
  if (equations != net.size())
  {
    throw InputError("The 0D model is not well posed: " + std::to_string(equations) +
      " equations for " + std::to_string(net.size()) +
      " unknowns (check boundary conditions and connections)");
  }

  // svZeroDSolver checks the outlet cap of vessels with an outlet boundary, else the inlet cap.
  for (size_t v = 0; v < model.vessels.size(); ++v)
  {
    const Block& block = *net.blocks[v];
    if (!model.vessels[v].outletBoundary.empty())
    {
      const int node = block.outletNodes.front();
      net.caps.emplace_back(flowOf(node), pressureOf(node));
    }
    else if (!model.vessels[v].inletBoundary.empty())
    {
      const int node = block.inletNodes.front();
      net.caps.emplace_back(flowOf(node), pressureOf(node));
    }
  }
  return net;
}

State initialState(const Model& model, const Network& net)
{
  const InitialCondition& ic = model.initialCondition;
  State state{ Eigen::VectorXd::Zero(net.size()), Eigen::VectorXd::Zero(net.size()) };
  std::map<std::string, int> index;
  for (int i = 0; i < net.size(); ++i)
  {
    index[net.variableNames[i]] = i;
    const std::string& name = net.variableNames[i];
    if (ic.pressureAll && (name.rfind("pressure:", 0) == 0 || name.rfind("P_c:", 0) == 0))
    {
      state.y[i] = *ic.pressureAll;
    }
    else if (ic.flowAll && name.rfind("flow:", 0) == 0)
    {
      state.y[i] = *ic.flowAll;
    }
  }
  // Names matching no variable are ignored, as svZeroDSolver does (its own inputs carry some).
  auto assign = [&](const std::map<std::string, double>& values, Eigen::VectorXd& target) {
    for (const auto& [name, value] : values)
    {
      if (auto it = index.find(name); it != index.end())
      {
        target[it->second] = value;
      }
    }
  };
  assign(ic.y, state.y);
  assign(ic.ydot, state.ydot);
  return state;
}

/**
 * @brief Generalized-α time stepper with Newton iterations (svZeroDSolver's scheme).
 *
 * Owns the system for one phase (steady or unsteady), because blocks may assemble
 * different equations in each.
 */
class Integrator
{
public:
  Integrator(Network& net, double timeStep, const SimulationParameters& sim)
    : net_(net)
    , system_(net.size())
    , timeStep_(timeStep)
    , alphaM_(0.5 * (3.0 - sim.rhoInfinity) / (1.0 + sim.rhoInfinity))
    , alphaF_(1.0 / (1.0 + sim.rhoInfinity))
    , gamma_(0.5 + alphaM_ - alphaF_)
    , tolerance_(sim.absoluteTolerance)
    , maxIterations_(sim.maximumNonlinearIterations)
    , chordNewton_(std::all_of(net.nonlinearBlocks.begin(), net.nonlinearBlocks.end(),
        [](const Block* block) { return !block->switches(); }))
  {
    recordPattern();
    system_.finishPattern();
    for (auto& block : net_.blocks)
    {
      block->assembleConstant(system_);
    }
  }

  /// Advances `state` from `time` by one time step (in place, reusing buffers).
  void step(State& state, double time)
  {
    old_.y = state.y;
    old_.ydot = state.ydot;
    const State& old = old_;
    State& next = state; // predictor: same y, consistent ẏ
    next.ydot *= 1.0 - 1.0 / gamma_;
    const double stageTime = time + alphaF_ * timeStep_;
    for (auto& block : net_.blocks)
    {
      block->updateParameters(stageTime);
      block->assembleTime(system_, stageTime);
    }
    double previousResidual = 0.0;
    for (int iteration = 0;; ++iteration)
    {
      yStage_ = old.y + (next.y - old.y) * alphaF_;
      ydotStage_ = old.ydot + (next.ydot - old.ydot) * alphaM_;
      for (Block* block : net_.nonlinearBlocks)
      {
        block->assembleSolution(system_, yStage_, ydotStage_);
      }
      system_.residual(yStage_, ydotStage_, residual_);
      const double maxResidual = residual_.cwiseAbs().maxCoeff();
      if (maxResidual < tolerance_)
      {
        return;
      }
      if (!std::isfinite(maxResidual) || iteration == maxIterations_ - 1)
      {
        std::ostringstream message;
        message << "Newton iterations did not converge at time " << time << " (residual "
                << maxResidual << " after " << iteration + 1
                << " iterations; absolute_tolerance " << tolerance_ << ")";
        throw SolverError(message.str());
      }
      // Chord Newton: keep the last factorization while it still reduces the residual fast;
      // refactorize when convergence slows and for the second half of the iterations.
      // Switching blocks make the converged state depend on the iteration path, so they
      // always get svZeroDSolver's full Newton steps.
      const bool reuseFactorization = chordNewton_ && iteration < maxIterations_ / 2 &&
        (iteration == 0 || maxResidual < 0.1 * previousResidual);
      previousResidual = maxResidual;
      system_.solve(
        alphaM_, alphaF_ * gamma_ * timeStep_, residual_, increment_, reuseFactorization);
      for (Block* block : net_.nonlinearBlocks)
      {
        block->postSolve(next.y);
      }
      next.ydot += increment_;
      next.y += increment_ * (gamma_ * timeStep_);
    }
  }

private:
  /// Runs every assembly once into the recording system to collect the sparsity pattern.
  void recordPattern()
  {
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(net_.size());
    for (auto& block : net_.blocks)
    {
      block->updateParameters(0.0);
      block->assembleConstant(system_);
      block->assembleTime(system_, 0.0);
    }
    // All blocks, also linear ones: their (zero) solution entries belong to svZeroDSolver's
    // pattern, so the LU sees the same structure as svZeroDSolver's.
    for (auto& block : net_.blocks)
    {
      block->assembleSolution(system_, ones, ones);
    }
  }

  Network& net_;
  SparseSystem system_;
  double timeStep_;
  double alphaM_, alphaF_, gamma_;
  double tolerance_;
  int maxIterations_;
  bool chordNewton_;
  State old_;
  Eigen::VectorXd yStage_, ydotStage_, residual_, increment_;
};

/// Relative change of the cycle means of every cap flow and pressure between two cycles.
bool capsConverged(const std::vector<State>& lastTwoCycles, int pointsPerCycle,
  const std::vector<std::pair<int, int>>& caps, double tolerance)
{
  for (const auto& [flow, pressure] : caps)
  {
    for (int variable : { flow, pressure })
    {
      double previous = 0.0;
      double last = 0.0;
      for (int i = 0; i < pointsPerCycle; ++i)
      {
        previous += lastTwoCycles[i].y[variable];
        last += lastTwoCycles[pointsPerCycle - 1 + i].y[variable];
      }
      // As svZeroDSolver: a zero mean gives a non-finite error, which counts as converged.
      const double error = std::abs((last - previous) / previous);
      if (error > tolerance)
      {
        return false;
      }
    }
  }
  return true;
}

/// svZeroDSolver's steady initial condition: 31 steps of T/10 on the steady problem (mean
/// inputs, Windkessel capacitances off, steady coronary equations).
void solveSteadyProblem(Network& net, const SimulationParameters& sim, double period, State& state)
{
  for (auto& block : net.blocks)
    block->setSteady(true);
  const double steadyStep = period / 10.0;
  Integrator steady(net, steadyStep, sim);
  for (int i = 0; i < 31; ++i)
  {
    steady.step(state, steadyStep * i);
  }
  for (auto& block : net.blocks)
    block->setSteady(false);
}

/// Copies the output states into the result's columns.
void storeStates(const std::vector<State>& states, Result& result)
{
  const int columns = static_cast<int>(states.size());
  const int size = static_cast<int>(result.variableNames.size());
  result.y.resize(size, columns);
  result.ydot.resize(size, columns);
  for (int j = 0; j < columns; ++j)
  {
    result.y.col(j) = states[j].y;
    result.ydot.col(j) = states[j].ydot;
  }
}

} // namespace

Result solve(const Model& model)
{
  validateModel(model);
  const SimulationParameters& sim = model.simulation;
  const double period = cardiacPeriodOf(model);
  Network net = buildNetwork(model, period);
  State state = initialState(model, net);

  if (sim.steadyInitial)
  {
    solveSteadyProblem(net, sim, period, state);
  }
  for (auto& block : net.blocks)
  {
    block->setupInitialState(state.y, state.ydot);
  }

  const int pointsPerCycle = sim.timePointsPerCycle;
  const bool checkCaps = sim.useCycleToCycleError && !net.hasWindkessel;
  const double cycleTolerance = sim.cycleToCyclePercentError / 100.0;
  int cycles = sim.numberOfCardiacCycles;
  if (sim.useCycleToCycleError && net.hasWindkessel)
  {
    // Cycles for the slowest Windkessel to settle (Pfaller et al. 2021, eq. 21).
    cycles = std::max(1,
      int(std::ceil(-net.largestWindkesselTimeConstant / period * std::log(cycleTolerance))));
  }
  // svZeroDSolver adds cycles until converged; bounded here so a model that never settles ends.
  const int maximumCycles = 10 * std::max(cycles, 10);
  const int stepsPerCycle = pointsPerCycle - 1;
  const double timeStep = period / double(stepsPerCycle);
  int lastStep = stepsPerCycle * cycles;

  // Ring buffer of the most recent states: one cycle for the output, two for the caps check.
  const int historySize = checkCaps ? 2 * stepsPerCycle + 1 : pointsPerCycle;
  std::vector<State> history(historySize);
  history[0] = state;

  Result result;
  result.variableNames = net.variableNames;
  result.vessels = net.vessels;
  result.meanOnly = sim.outputMeanOnly;
  result.variableBased = sim.outputVariableBased;
  result.derivative = sim.outputDerivative;
  result.cardiacPeriod = period;

  std::vector<double> outputTimes;
  std::vector<State> outputStates;
  if (sim.outputAllCycles)
  {
    outputTimes.push_back(0.0);
    outputStates.push_back(state);
  }

  Integrator integrator(net, timeStep, sim);
  int step = 0;
  while (true)
  {
    for (; step < lastStep; ++step)
    {
      integrator.step(state, timeStep * step);
      history[(step + 1) % historySize] = state;
      if (sim.outputAllCycles && (step + 1) % sim.outputInterval == 0)
      {
        outputTimes.push_back(timeStep * (step + 1));
        outputStates.push_back(state);
      }
    }
    if (!checkCaps)
    {
      break;
    }
    std::vector<State> lastTwoCycles(historySize);
    for (int i = 0; i < historySize; ++i)
    {
      lastTwoCycles[i] = history[(lastStep - 2 * stepsPerCycle + i) % historySize];
    }
    if (capsConverged(lastTwoCycles, pointsPerCycle, net.caps, cycleTolerance))
    {
      break;
    }
    if (cycles >= maximumCycles)
    {
      result.cycleToCycleConverged = false;
      break;
    }
    lastStep += stepsPerCycle;
    ++cycles;
  }
  result.simulatedCycles = cycles;

  if (!sim.outputAllCycles)
  {
    const int firstStep = lastStep - stepsPerCycle;
    for (int s = firstStep; s <= lastStep; s += sim.outputInterval)
    {
      outputTimes.push_back(timeStep * (s - firstStep));
      outputStates.push_back(history[s % historySize]);
    }
  }

  storeStates(outputStates, result);
  result.times = std::move(outputTimes);
  return result;
}

} // namespace vesselmorph::zerod
