#pragma once
// Sparse residual/Jacobian storage for E(y)·ẏ + F(y)·y + c(y,t) = 0 with a fixed pattern.

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <vector>

namespace vesselmorph::zerod
{

/**
 * @brief The 0D system's matrices E, F, ∂c/∂y, ∂c/∂ẏ and vector c on one shared sparsity
 * pattern, plus the Newton linear solve.
 *
 * The pattern is recorded once: blocks assemble into a recording system, finishPattern()
 * builds the compressed pattern and runs the LU's symbolic analysis. Afterwards entries are
 * addressed by (row, column) with a short binary search in the column. The numerical
 * factorization is reused while the Jacobian values do not change (linear models) and, on
 * request, for chord Newton steps of nonlinear models.
 */
class SparseSystem
{
public:
  explicit SparseSystem(int size);

  int size() const { return size_; }

  double& E(int row, int col) { return entry(e_, row, col); }
  double& F(int row, int col) { return entry(f_, row, col); }
  double& dCdy(int row, int col) { return entry(dCdy_, row, col); }
  double& dCdydot(int row, int col) { return entry(dCdydot_, row, col); }
  double& C(int row) { return c_[row]; }

  /// Ends pattern recording: builds the pattern and analyzes it for the sparse LU.
  void finishPattern();

  /// residual = −(c + E·ẏ + F·y)
  void residual(const Eigen::VectorXd& y, const Eigen::VectorXd& ydot, Eigen::VectorXd& out) const;

  /// Solves (ydotCoefficient·(E + ∂c/∂ẏ) + yCoefficient·(F + ∂c/∂y))·x = rhs.
  /// With `allowStaleFactorization` an existing factorization is reused even if the matrix
  /// has changed since (chord Newton step); otherwise it is refactorized when changed.
  /// @throws SolverError when the matrix is singular.
  void solve(double ydotCoefficient, double yCoefficient, const Eigen::VectorXd& rhs,
    Eigen::VectorXd& x, bool allowStaleFactorization = false);

private:
  double& entry(std::vector<double>& values, int row, int col);

  int size_;
  bool recording_ = true;
  std::vector<Eigen::Triplet<double>> recorded_;
  double scratch_ = 0.0;

  Eigen::SparseMatrix<double> jacobian_; // holds the pattern; values rewritten per solve
  std::vector<double> e_, f_, dCdy_, dCdydot_;
  Eigen::VectorXd c_;
  std::vector<double> factorizedValues_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
};

} // namespace vesselmorph::zerod
