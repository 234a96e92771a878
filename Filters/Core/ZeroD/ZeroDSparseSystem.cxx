#include "ZeroDSparseSystem.h"
#include "ZeroDModel.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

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
  if (!(allowStaleFactorization && !factorizedValues_.empty()))
  {
    refactorizeIfChanged(ydotCoefficient, yCoefficient);
  }
  substitute(rhs, x);
}

void SparseSystem::refactorizeIfChanged(double ydotCoefficient, double yCoefficient)
{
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
    extractFactors();
  }
}

void SparseSystem::extractFactors()
{
  // SparseLU keeps L in supernodes (whose diagonal blocks also hold U's upper part) and the
  // rest of U in a sparse matrix; both are read through their public views.
  const auto& supernodes = lu_.matrixL().m_mapL;
  const auto& upperOutside = lu_.matrixU().m_mapU;
  lower_ = Factor{};
  upper_ = Factor{};
  diagonal_.assign(size_, 0.0);
  for (int col = 0; col < size_; ++col)
  {
    lower_.start.push_back(static_cast<int>(lower_.row.size()));
    upper_.start.push_back(static_cast<int>(upper_.row.size()));
    using SupernodeIterator = std::decay_t<decltype(supernodes)>::InnerIterator;
    for (SupernodeIterator it(supernodes, col); it; ++it)
    {
      const int row = static_cast<int>(it.row());
      if (row == col)
      {
        diagonal_[col] = it.value();
      }
      else
      {
        Factor& factor = row > col ? lower_ : upper_;
        factor.row.push_back(row);
        factor.value.push_back(it.value());
      }
    }
    using UpperIterator = std::decay_t<decltype(upperOutside)>::InnerIterator;
    for (UpperIterator it(upperOutside, col); it; ++it)
    {
      upper_.row.push_back(static_cast<int>(it.row()));
      upper_.value.push_back(it.value());
    }
  }
  lower_.start.push_back(static_cast<int>(lower_.row.size()));
  upper_.start.push_back(static_cast<int>(upper_.row.size()));
}

void SparseSystem::substitute(const Eigen::VectorXd& rhs, Eigen::VectorXd& x)
{
  // x = Pc⁻¹ · U⁻¹ · L⁻¹ · Pr · rhs, as SparseLU::solve.
  const auto& rowPermutation = lu_.rowsPermutation().indices();
  const auto& colPermutation = lu_.colsPermutation().indices();
  work_.resize(size_);
  for (int i = 0; i < size_; ++i)
  {
    work_[rowPermutation[i]] = rhs[i];
  }
  for (int col = 0; col < size_; ++col)
  {
    const double value = work_[col];
    for (int k = lower_.start[col]; k < lower_.start[col + 1]; ++k)
    {
      work_[lower_.row[k]] -= lower_.value[k] * value;
    }
  }
  for (int col = size_ - 1; col >= 0; --col)
  {
    const double value = work_[col] /= diagonal_[col];
    for (int k = upper_.start[col]; k < upper_.start[col + 1]; ++k)
    {
      work_[upper_.row[k]] -= upper_.value[k] * value;
    }
  }
  x.resize(size_);
  for (int i = 0; i < size_; ++i)
  {
    x[i] = work_[colPermutation[i]];
  }
}

} // namespace vesselmorph::zerod
