#include "ZeroDSparseSystem.h"
#include "ZeroDModel.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vesselmorph::zerod
{

SparseSystem::SparseSystem(int size)
  : size_(size)
  , jacobian_(size, size)
  , c_(Eigen::VectorXd::Zero(size))
{
}

double& SparseSystem::entry(std::vector<double>& values, int row, int col)
{
  if (recording_)
  {
    recorded_.emplace_back(row, col, 0.0);
    scratch_ = 0.0;
    return scratch_;
  }
  const int* inner = jacobian_.innerIndexPtr();
  const int begin = jacobian_.outerIndexPtr()[col];
  const int end = jacobian_.outerIndexPtr()[col + 1];
  const int* found = std::lower_bound(inner + begin, inner + end, row);
  if (found == inner + end || *found != row)
  {
    // A block wrote outside the entries it declared while the pattern was recorded.
    throw std::logic_error("0D system entry (" + std::to_string(row) + ", " +
      std::to_string(col) + ") is not in the recorded sparsity pattern");
  }
  return values[found - inner];
}

void SparseSystem::finishPattern()
{
  jacobian_.setFromTriplets(recorded_.begin(), recorded_.end());
  jacobian_.makeCompressed();
  recorded_.clear();
  recorded_.shrink_to_fit();
  const size_t nonZeros = static_cast<size_t>(jacobian_.nonZeros());
  e_.assign(nonZeros, 0.0);
  f_.assign(nonZeros, 0.0);
  dCdy_.assign(nonZeros, 0.0);
  dCdydot_.assign(nonZeros, 0.0);
  c_.setZero();
  recording_ = false;
  lu_.analyzePattern(jacobian_);
}

void SparseSystem::residual(
  const Eigen::VectorXd& y, const Eigen::VectorXd& ydot, Eigen::VectorXd& out) const
{
  // Same operation order as svZeroDSolver (−c, then −E·ẏ, then −F·y) for identical rounding.
  out = -c_;
  const int* outer = jacobian_.outerIndexPtr();
  const int* inner = jacobian_.innerIndexPtr();
  for (int col = 0; col < size_; ++col)
  {
    for (int k = outer[col]; k < outer[col + 1]; ++k)
    {
      out[inner[k]] -= e_[k] * ydot[col];
    }
  }
  for (int col = 0; col < size_; ++col)
  {
    for (int k = outer[col]; k < outer[col + 1]; ++k)
    {
      out[inner[k]] -= f_[k] * y[col];
    }
  }
}

void SparseSystem::solve(double ydotCoefficient, double yCoefficient,
  const Eigen::VectorXd& rhs, Eigen::VectorXd& x, bool allowStaleFactorization)
{
  if (allowStaleFactorization && !factorizedValues_.empty())
  {
    x = lu_.solve(rhs);
    return;
  }
  double* values = jacobian_.valuePtr();
  const size_t nonZeros = e_.size();
  for (size_t k = 0; k < nonZeros; ++k)
  {
    values[k] = ydotCoefficient * (e_[k] + dCdydot_[k]) + yCoefficient * (f_[k] + dCdy_[k]);
  }
  const bool unchanged = factorizedValues_.size() == nonZeros &&
    std::equal(values, values + nonZeros, factorizedValues_.begin());
  if (!unchanged)
  {
    lu_.factorize(jacobian_);
    if (lu_.info() != Eigen::Success)
    {
      factorizedValues_.clear();
      throw SolverError("The 0D system is singular; check the model's connections, boundary "
                        "conditions and parameters");
    }
    factorizedValues_.assign(values, values + nonZeros);
  }
  x = lu_.solve(rhs);
}

} // namespace vesselmorph::zerod
