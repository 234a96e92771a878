#include "OrientedParticles.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <utility>

namespace vesselmorph
{
Eigen::Matrix3d polarRotation(const Eigen::Matrix3d& A)
{
  // R = U V^T from the eigenvectors V of A^T A (closed form, about 4x faster than a Jacobi SVD):
  // U's two strongest axes are A's images of V's, the third completes a right-handed frame, so
  // that a reflecting A flips its weakest axis and R stays a rotation.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(A.transpose() * A); // eigenvalues ascending
  Eigen::Matrix3d V = eigen.eigenvectors();
  if (V.determinant() < 0.0)
  {
    V.col(0) *= -1.0;
  }
  Eigen::Vector3d strongest = A * V.col(2);
  if (!(strongest.norm() > 0.0))
  {
    return Eigen::Matrix3d::Identity(); // A = 0: no rotation is better than another
  }
  strongest.normalize();
  Eigen::Vector3d second = A * V.col(1);
  second -= second.dot(strongest) * strongest;
  if (!(second.norm() > 1e-12 * (A * V.col(2)).norm()))
  {
    second = strongest.unitOrthogonal(); // rank 1: any completion is as good
  }
  second.normalize();
  Eigen::Matrix3d U;
  U.col(2) = strongest;
  U.col(1) = second;
  U.col(0) = second.cross(strongest);
  return U * V.transpose();
}

namespace
{
/**
 * @brief Newton's method for the polar rotation of A from a rotation near it: maximises
 * f(R) = tr(R^T A). With B = R^T A, f(R exp([w]x)) ~ tr B + g.w - w^T H w / 2, g = 2 axial(skew B),
 * H = tr(B) I - sym(B); the step is w = H^-1 g. A positive definite H at the converged R marks
 * the maximum over the rotations (every other critical point is a saddle or a minimum), so the
 * result is the closed form's.
 */
class PolarNewton
{
public:
  PolarNewton(const Eigen::Matrix3d& A, const Eigen::Matrix3d& near)
    : A(A)
    , Q(near)
    , R(near)
  {
  }
  /** One step; false once converged or out of the maximum's basin (then the closed form is used). */
  bool step()
  {
    const Eigen::Matrix3d B = R.transpose() * A;
    const Eigen::Vector3d g(B(2, 1) - B(1, 2), B(0, 2) - B(2, 0), B(1, 0) - B(0, 1));
    const double t = B.trace();
    const double h00 = t - B(0, 0), h11 = t - B(1, 1), h22 = t - B(2, 2);
    const double h01 = -0.5 * (B(0, 1) + B(1, 0)), h02 = -0.5 * (B(0, 2) + B(2, 0)),
                 h12 = -0.5 * (B(1, 2) + B(2, 1));
    const double c00 = h11 * h22 - h12 * h12, c01 = h02 * h12 - h01 * h22, c02 = h01 * h12 - h02 * h11;
    const double det = h00 * c00 + h01 * c01 + h02 * c02;
    if (!(h00 > 0.0 && c00 > 0.0 && det > 0.0)) // Sylvester's criterion (leading minors)
    {
      return false;
    }
    const double c11 = h00 * h22 - h02 * h02, c12 = h01 * h02 - h00 * h12, c22 = h00 * h11 - h01 * h01;
    const Eigen::Vector3d w = Eigen::Vector3d(c00 * g(0) + c01 * g(1) + c02 * g(2),
                                c01 * g(0) + c11 * g(1) + c12 * g(2), c02 * g(0) + c12 * g(1) + c22 * g(2)) /
      det;
    const double length2 = w.squaredNorm();
    if (!(length2 < 0.25))
    {
      return false;
    }
    // exp([w]x) to second order, as a unit quaternion: R stays a rotation to rounding.
    Q = (Q * Eigen::Quaterniond(1.0, 0.5 * w(0), 0.5 * w(1), 0.5 * w(2))).normalized();
    R = Q.toRotationMatrix();
    Converged = length2 < 1e-16; // Newton's error after a step is of order |w|^2
    return !Converged;
  }
  Eigen::Matrix3d result() const { return Converged ? R : polarRotation(A); }

private:
  const Eigen::Matrix3d& A;
  Eigen::Quaterniond Q;
  Eigen::Matrix3d R;
  bool Converged = false;
};

constexpr int MaxNewtonSteps = 5;
}

Eigen::Matrix3d polarRotation(const Eigen::Matrix3d& A, const Eigen::Matrix3d& near)
{
  PolarNewton newton(A, near);
  for (int k = 0; k < MaxNewtonSteps && newton.step(); ++k)
  {
  }
  return newton.result();
}

void polarRotations(const Eigen::Matrix3d& A1, const Eigen::Matrix3d& A2, Eigen::Matrix3d& R1, Eigen::Matrix3d& R2)
{
  // Two independent chains of dependent arithmetic, stepped together so that the processor
  // overlaps them.
  PolarNewton first(A1, R1), second(A2, R2);
  bool firstGoing = true, secondGoing = true;
  for (int k = 0; k < MaxNewtonSteps && (firstGoing || secondGoing); ++k)
  {
    firstGoing = firstGoing && first.step();
    secondGoing = secondGoing && second.step();
  }
  R1 = first.result();
  R2 = second.result();
}

OrientedParticles::OrientedParticles(std::vector<Eigen::Vector3d> rest, std::vector<std::vector<int>> neighbours,
  std::vector<bool> pinned, const ParticleParameters& parameters)
  : Rest(std::move(rest))
  , Pinned(std::move(pinned))
  , Parameters(parameters)
{
  const size_t n = Rest.size();
  Clusters.resize(n);
  double spacing = 0.0;
  int links = 0;
  for (size_t i = 0; i < n; ++i)
  {
    Clusters[i].push_back(static_cast<int>(i));
    for (int j : neighbours[i])
    {
      Clusters[i].push_back(j);
      spacing += (Rest[j] - Rest[i]).norm();
      ++links;
    }
  }
  spacing = links > 0 ? spacing / links : 1.0;
  const double a = Parameters.particleSize * spacing;
  SphereTerm = a * a / 5.0;
  Positions = Rest;
  Velocities.assign(n, Eigen::Vector3d::Zero());
  Rotations.assign(n, Eigen::Matrix3d::Identity());
}

void OrientedParticles::setState(std::vector<Eigen::Vector3d> positions, std::vector<Eigen::Vector3d> velocities,
  std::vector<Eigen::Matrix3d> rotations)
{
  Positions = std::move(positions);
  Velocities = std::move(velocities);
  Rotations = std::move(rotations);
}

double OrientedParticles::kineticEnergy() const
{
  double e = 0.0;
  for (const auto& v : Velocities)
  {
    e += 0.5 * v.squaredNorm();
  }
  return e;
}

Eigen::Matrix3d OrientedParticles::momentMatrix(int i, const std::vector<Eigen::Vector3d>& current,
  Eigen::Vector3d& centre, Eigen::Vector3d& restCentre) const
{
  const auto& cluster = Clusters[i];
  centre.setZero();
  restCentre.setZero();
  for (int j : cluster)
  {
    centre += current[j];
    restCentre += Rest[j];
  }
  centre /= static_cast<double>(cluster.size());
  restCentre /= static_cast<double>(cluster.size());
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  for (int j : cluster)
  {
    // Point term plus the particle's own ellipsoid (Mueller & Chentanez 2011, eq. 9).
    A += (current[j] - centre) * (Rest[j] - restCentre).transpose() + SphereTerm * Rotations[j];
  }
  return A;
}

void OrientedParticles::matchClusters(const std::vector<Eigen::Vector3d>& current,
  std::vector<Eigen::Matrix3d>& matched, std::vector<Eigen::Vector3d>& centres,
  std::vector<Eigen::Vector3d>& restCentres) const
{
  const size_t n = current.size();
  for (size_t i = 0; i + 1 < n; i += 2)
  {
    const Eigen::Matrix3d A1 = momentMatrix(static_cast<int>(i), current, centres[i], restCentres[i]);
    const Eigen::Matrix3d A2 = momentMatrix(static_cast<int>(i + 1), current, centres[i + 1], restCentres[i + 1]);
    polarRotations(A1, A2, matched[i], matched[i + 1]);
  }
  if (n % 2 == 1)
  {
    const Eigen::Matrix3d A = momentMatrix(static_cast<int>(n - 1), current, centres[n - 1], restCentres[n - 1]);
    matched[n - 1] = polarRotation(A, matched[n - 1]);
  }
}

void OrientedParticles::step(int handle, const Eigen::Vector3d& handlePosition)
{
  const size_t n = Positions.size();
  std::vector<Eigen::Vector3d> predicted(n);
  for (size_t i = 0; i < n; ++i)
  {
    predicted[i] = Pinned[i] ? Positions[i] : Eigen::Vector3d(Positions[i] + Velocities[i]);
  }
  if (handle >= 0)
  {
    predicted[handle] = handlePosition;
  }
  auto fixed = [&](size_t i) { return Pinned[i] || static_cast<int>(i) == handle; };
  std::vector<Eigen::Vector3d> shift(n), centres(n), restCentres(n);
  std::vector<int> count(n);
  // Each cluster's rotation changes little from round to round: the last one starts the next.
  std::vector<Eigen::Matrix3d> matched = Rotations;
  for (int round = 0; round < Parameters.iterations; ++round)
  {
    matchClusters(predicted, matched, centres, restCentres);
    std::fill(shift.begin(), shift.end(), Eigen::Vector3d::Zero());
    std::fill(count.begin(), count.end(), 0);
    for (size_t i = 0; i < n; ++i)
    {
      for (int j : Clusters[i])
      {
        const Eigen::Vector3d goal = centres[i] + matched[i] * (Rest[j] - restCentres[i]);
        shift[j] += goal - predicted[j];
        ++count[j];
      }
    }
    // Jacobi-style: average the goals of all clusters a particle belongs to (order-independent).
    for (size_t i = 0; i < n; ++i)
    {
      if (!fixed(i) && count[i] > 0)
      {
        predicted[i] += Parameters.stiffness * shift[i] / static_cast<double>(count[i]);
      }
    }
  }
  matchClusters(predicted, matched, centres, restCentres);
  for (size_t i = 0; i < n; ++i)
  {
    Velocities[i] = fixed(i) ? Eigen::Vector3d::Zero()
                             : Eigen::Vector3d((1.0 - Parameters.damping) * (predicted[i] - Positions[i]));
    Positions[i] = predicted[i];
  }
  Rotations = std::move(matched);
}
}
