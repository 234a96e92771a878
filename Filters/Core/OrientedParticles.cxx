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

Eigen::Matrix3d OrientedParticles::matchCluster(int i, const std::vector<Eigen::Vector3d>& current,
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
  return polarRotation(A);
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
  std::vector<Eigen::Vector3d> shift(n);
  std::vector<int> count(n);
  for (int round = 0; round < Parameters.iterations; ++round)
  {
    std::fill(shift.begin(), shift.end(), Eigen::Vector3d::Zero());
    std::fill(count.begin(), count.end(), 0);
    for (size_t i = 0; i < n; ++i)
    {
      Eigen::Vector3d centre, restCentre;
      const Eigen::Matrix3d R = matchCluster(static_cast<int>(i), predicted, centre, restCentre);
      for (int j : Clusters[i])
      {
        const Eigen::Vector3d goal = centre + R * (Rest[j] - restCentre);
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
  std::vector<Eigen::Matrix3d> rotations(n);
  for (size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d centre, restCentre;
    rotations[i] = matchCluster(static_cast<int>(i), predicted, centre, restCentre);
  }
  for (size_t i = 0; i < n; ++i)
  {
    Velocities[i] = fixed(i) ? Eigen::Vector3d::Zero()
                             : Eigen::Vector3d((1.0 - Parameters.damping) * (predicted[i] - Positions[i]));
    Positions[i] = predicted[i];
  }
  Rotations = std::move(rotations);
}
}
