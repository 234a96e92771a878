#include "OrientedParticles.h"

#include "Lanes.h"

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
 * Newton's method for the polar rotation of A from a rotation near it, for four matrices at
 * once, each in its own lane of the arrays (the processor overlaps the lanes' chains of
 * dependent arithmetic, or runs them in its vector units): maximises f(R) = tr(R^T A). With
 * B = R^T A, f(R exp([w]x)) ~ tr B + g.w - w^T H w / 2, g = 2 axial(skew B), H = tr(B) I - sym(B);
 * the step is w = H^-1 g. A positive definite H at the converged R marks the maximum over the
 * rotations (every other critical point is a saddle or a minimum), so the result is the closed
 * form's. A lane stops once converged or out of the maximum's basin (a step longer than half a
 * radian, an indefinite Hessian); a lane not converged takes the closed form.
 */
constexpr int LaneCount = 4;
constexpr int MaxNewtonSteps = 5;

// (Which lanes converged, bit l for lane l: only theirs are written, the caller takes the closed
// form for the others.)
VESSELMORPH_AVX_CLONES int newtonLanes(const Eigen::Matrix3d* const A[LaneCount],
  Eigen::Quaterniond* const Q[LaneCount], Eigen::Matrix3d* const R[LaneCount])
{
  Lanes a[9], r[9], qw, qx, qy, qz; // one matrix's value in each lane
  for (int l = 0; l < LaneCount; ++l)
  {
    qw[l] = Q[l]->w(), qx[l] = Q[l]->x(), qy[l] = Q[l]->y(), qz[l] = Q[l]->z();
    for (int k = 0; k < 9; ++k)
    {
      a[k][l] = (*A[l])(k / 3, k % 3);
      r[k][l] = (*R[l])(k / 3, k % 3);
    }
  }
  LaneMask going = { -1, -1, -1, -1 }, converged = { 0, 0, 0, 0 };
  for (int step = 0; step < MaxNewtonSteps && anyLane(going); ++step)
  {
    // B = R^T A.
    Lanes b[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        b[i][j] = r[i] * a[j] + r[3 + i] * a[3 + j] + r[6 + i] * a[6 + j];
      }
    }
    const Lanes b00 = b[0][0], b01 = b[0][1], b02 = b[0][2], b10 = b[1][0], b11 = b[1][1], b12 = b[1][2],
                b20 = b[2][0], b21 = b[2][1], b22 = b[2][2];
    const Lanes g0 = b21 - b12, g1 = b02 - b20, g2 = b10 - b01;
    const Lanes t = b00 + b11 + b22;
    const Lanes h00 = t - b00, h11 = t - b11, h22 = t - b22;
    const Lanes h01 = -0.5 * (b01 + b10), h02 = -0.5 * (b02 + b20), h12 = -0.5 * (b12 + b21);
    const Lanes c00 = h11 * h22 - h12 * h12, c01 = h02 * h12 - h01 * h22, c02 = h01 * h12 - h02 * h11;
    const Lanes det = h00 * c00 + h01 * c01 + h02 * c02;
    const Lanes c11 = h00 * h22 - h02 * h02, c12 = h01 * h02 - h00 * h12, c22 = h00 * h11 - h01 * h01;
    const Lanes inverse = 1.0 / det;
    const Lanes w0 = (c00 * g0 + c01 * g1 + c02 * g2) * inverse, w1 = (c01 * g0 + c11 * g1 + c12 * g2) * inverse,
                w2 = (c02 * g0 + c12 * g1 + c22 * g2) * inverse;
    const Lanes length2 = w0 * w0 + w1 * w1 + w2 * w2;
    // (Sylvester's criterion: the leading minors positive)
    const LaneMask moves = going & (h00 > 0.0) & (c00 > 0.0) & (det > 0.0) & (length2 < 0.25);
    // exp([w]x) to second order, as a unit quaternion: R stays a rotation to rounding.
    const Lanes x = 0.5 * w0, y = 0.5 * w1, z = 0.5 * w2;
    Lanes nw = qw - qx * x - qy * y - qz * z, nx = qw * x + qx + qy * z - qz * y, ny = qw * y + qy + qz * x - qx * z,
          nz = qw * z + qz + qx * y - qy * x;
    const Lanes unit = 1.0 / lanesSqrt(nw * nw + nx * nx + ny * ny + nz * nz);
    nw *= unit, nx *= unit, ny *= unit, nz *= unit;
    const Lanes tx = 2.0 * nx, ty = 2.0 * ny, tz = 2.0 * nz;
    const Lanes twx = tx * nw, twy = ty * nw, twz = tz * nw, txx = tx * nx, txy = ty * nx, txz = tz * nx,
                tyy = ty * ny, tyz = tz * ny, tzz = tz * nz;
    const Lanes turned[9] = { 1.0 - (tyy + tzz), txy - twz, txz + twy, txy + twz, 1.0 - (txx + tzz), tyz - twx,
      txz - twy, tyz + twx, 1.0 - (txx + tyy) };
    for (int k = 0; k < 9; ++k)
    {
      r[k] = moves ? turned[k] : r[k];
    }
    qw = moves ? nw : qw, qx = moves ? nx : qx, qy = moves ? ny : qy, qz = moves ? nz : qz;
    // Newton's error after a step is of order |w|^2.
    converged = converged | (moves & (length2 < 1e-16));
    going = moves & (length2 >= 1e-16);
  }
  int done = 0;
  for (int l = 0; l < LaneCount; ++l)
  {
    if (converged[l])
    {
      for (int k = 0; k < 9; ++k)
      {
        (*R[l])(k / 3, k % 3) = r[k][l];
      }
      *Q[l] = Eigen::Quaterniond(qw[l], qx[l], qy[l], qz[l]);
      done |= 1 << l;
    }
  }
  return done;
}
}

Eigen::Matrix3d polarRotation(const Eigen::Matrix3d& A, const Eigen::Matrix3d& near)
{
  Eigen::Quaterniond Q(near);
  Eigen::Matrix3d R = near;
  polarRotations(&A, &Q, &R, 1);
  return R;
}

void polarRotations(const Eigen::Matrix3d* A, Eigen::Quaterniond* Q, Eigen::Matrix3d* R, size_t count)
{
  for (size_t first = 0; first < count; first += LaneCount)
  {
    // A last, partial group repeats its last matrix in the spare lanes, on copies.
    Eigen::Quaterniond spareQ[LaneCount];
    Eigen::Matrix3d spareR[LaneCount];
    const Eigen::Matrix3d* lanesA[LaneCount];
    Eigen::Quaterniond* lanesQ[LaneCount];
    Eigen::Matrix3d* lanesR[LaneCount];
    for (size_t l = 0; l < LaneCount; ++l)
    {
      const size_t i = std::min(first + l, count - 1);
      const bool spare = first + l >= count;
      lanesA[l] = &A[i];
      lanesQ[l] = spare ? &(spareQ[l] = Q[i]) : &Q[i];
      lanesR[l] = spare ? &(spareR[l] = R[i]) : &R[i];
    }
    const int converged = newtonLanes(lanesA, lanesQ, lanesR);
    for (int l = 0; l < LaneCount; ++l)
    {
      if (!(converged & (1 << l)))
      {
        *lanesR[l] = polarRotation(*lanesA[l]);
        *lanesQ[l] = Eigen::Quaterniond(*lanesR[l]);
      }
    }
  }
}

OrientedParticles::OrientedParticles(std::vector<Eigen::Vector3d> rest, std::vector<std::vector<int>> neighbours,
  std::vector<bool> pinned, const ParticleParameters& parameters)
  : Rest(std::move(rest))
  , Pinned(std::move(pinned))
  , Parameters(parameters)
{
  const size_t n = Rest.size();
  double spacing = 0.0;
  int links = 0;
  ClusterStart.push_back(0);
  for (size_t i = 0; i < n; ++i)
  {
    Members.push_back(static_cast<int>(i));
    for (int j : neighbours[i])
    {
      Members.push_back(j);
      spacing += (Rest[j] - Rest[i]).norm();
      ++links;
    }
    ClusterStart.push_back(static_cast<int>(Members.size()));
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int m = ClusterStart[i]; m < ClusterStart[i + 1]; ++m)
    {
      centre += Rest[Members[m]];
    }
    centre /= static_cast<double>(ClusterStart[i + 1] - ClusterStart[i]);
    for (int m = ClusterStart[i]; m < ClusterStart[i + 1]; ++m)
    {
      RestOffsets.push_back(Rest[Members[m]] - centre);
    }
  }
  Memberships.assign(n, 0);
  for (int j : Members)
  {
    ++Memberships[j];
  }
  InClustersStart.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i)
  {
    InClustersStart[i + 1] = InClustersStart[i] + Memberships[i];
  }
  InClusters.resize(Members.size());
  std::vector<int> filled(InClustersStart.begin(), InClustersStart.end() - 1);
  for (size_t i = 0; i < n; ++i)
  {
    for (int m = ClusterStart[i]; m < ClusterStart[i + 1]; ++m)
    {
      InClusters[filled[Members[m]]++] = static_cast<int>(i);
    }
  }
  spacing = links > 0 ? spacing / links : 1.0;
  const double a = Parameters.particleSize * spacing;
  SphereTerm = a * a / 5.0;
  SleepDistance = Parameters.sleepTolerance * spacing;
  Positions = Rest;
  Velocities.assign(n, Eigen::Vector3d::Zero());
  Rotations.assign(n, Eigen::Matrix3d::Identity());
  Orientations.assign(n, Eigen::Quaterniond::Identity());
  Awake.assign(n, 0);
  ClusterAwake.assign(n, 0);
  if (!(Parameters.sleepTolerance > 0.0)) // no sleeping: every particle simulated
  {
    for (size_t i = 0; i < n; ++i)
    {
      wake(static_cast<int>(i));
    }
  }
}

void OrientedParticles::setState(std::vector<Eigen::Vector3d> positions, std::vector<Eigen::Vector3d> velocities,
  std::vector<Eigen::Matrix3d> rotations)
{
  Positions = std::move(positions);
  Velocities = std::move(velocities);
  Rotations = std::move(rotations);
  Orientations.clear();
  for (const auto& rotation : Rotations)
  {
    Orientations.emplace_back(rotation);
  }
  Awake.assign(Positions.size(), 0);
  ClusterAwake.assign(Positions.size(), 0);
  AwakeClusters.clear();
  for (size_t i = 0; i < Positions.size(); ++i)
  {
    wake(static_cast<int>(i));
  }
}

void OrientedParticles::wake(int i)
{
  if (Awake[i])
  {
    return;
  }
  Awake[i] = 1;
  for (int k = InClustersStart[i]; k < InClustersStart[i + 1]; ++k)
  {
    const int c = InClusters[k];
    if (!ClusterAwake[c])
    {
      ClusterAwake[c] = 1;
      AwakeClusters.push_back(c);
    }
  }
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

void OrientedParticles::matchClusters(size_t count, const std::vector<Eigen::Vector3d>& current,
  const std::vector<Eigen::Matrix3d>& ellipsoids, std::vector<Eigen::Quaterniond>& matchedQ,
  std::vector<Eigen::Matrix3d>& matched, std::vector<Eigen::Vector3d>& centres) const
{
  std::vector<Eigen::Matrix3d> moments(count);
  for (size_t k = 0; k < count; ++k)
  {
    const int i = AwakeClusters[k];
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int m = ClusterStart[i]; m < ClusterStart[i + 1]; ++m)
    {
      centre += current[Members[m]];
    }
    centre /= static_cast<double>(ClusterStart[i + 1] - ClusterStart[i]);
    // Point terms plus the particles' own ellipsoids (Mueller & Chentanez 2011, eq. 9), summed
    // in scalars (registers: Eigen's 3x3 sums went through the stack, in pieces the processor
    // could not forward).
    double a[9];
    std::copy_n(ellipsoids[k].data(), 9, a); // column-major: a[3 c + r] is A(r, c)
    for (int m = ClusterStart[i]; m < ClusterStart[i + 1]; ++m)
    {
      const Eigen::Vector3d d = current[Members[m]] - centre;
      const Eigen::Vector3d& o = RestOffsets[m];
      for (int c = 0; c < 3; ++c)
      {
        a[3 * c] += d.x() * o[c], a[3 * c + 1] += d.y() * o[c], a[3 * c + 2] += d.z() * o[c];
      }
    }
    std::copy_n(a, 9, moments[k].data());
    centres[k] = centre;
  }
  polarRotations(moments.data(), matchedQ.data(), matched.data(), count);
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
    wake(handle);
  }
  auto fixed = [&](size_t i) { return Pinned[i] || static_cast<int>(i) == handle; };
  const double moveWakes = SleepDistance * SleepDistance;
  const double turnWakes = Parameters.sleepTolerance * Parameters.sleepTolerance;
  // Per awake cluster, in their order: the particles' part of its moment matrix (their
  // ellipsoids turn only between time steps) and its rotation, each round's starting the next.
  std::vector<Eigen::Matrix3d> ellipsoids, matched;
  std::vector<Eigen::Quaterniond> matchedQ;
  std::vector<Eigen::Vector3d> centres;
  ellipsoids.reserve(n), matched.reserve(n), matchedQ.reserve(n), centres.reserve(n);
  auto matchAwakeClusters = [&]() {
    for (size_t k = matched.size(); k < AwakeClusters.size(); ++k)
    {
      const int i = AwakeClusters[k];
      Eigen::Matrix3d ellipsoid = Eigen::Matrix3d::Zero();
      for (int m = ClusterStart[i]; m < ClusterStart[i + 1]; ++m)
      {
        ellipsoid += SphereTerm * Rotations[Members[m]];
      }
      ellipsoids.push_back(ellipsoid);
      matched.push_back(Rotations[i]);
      matchedQ.push_back(Orientations[i]);
    }
    const size_t count = matched.size();
    centres.resize(count);
    matchClusters(count, predicted, ellipsoids, matchedQ, matched, centres);
    for (size_t k = 0; k < count; ++k)
    {
      if (!Awake[AwakeClusters[k]] && (matched[k] - Eigen::Matrix3d::Identity()).squaredNorm() > turnWakes)
      {
        wake(AwakeClusters[k]);
      }
    }
    return count;
  };
  std::vector<Eigen::Vector3d> shift(n);
  for (int round = 0; round < Parameters.iterations; ++round)
  {
    const size_t count = matchAwakeClusters();
    std::fill(shift.begin(), shift.end(), Eigen::Vector3d::Zero());
    for (size_t k = 0; k < count; ++k)
    {
      const int i = AwakeClusters[k];
      for (int m = ClusterStart[i]; m < ClusterStart[i + 1]; ++m)
      {
        const int j = Members[m];
        shift[j] += centres[k] + matched[k] * RestOffsets[m] - predicted[j];
      }
    }
    // Jacobi-style: average the goals of all clusters a particle belongs to (order-independent).
    for (size_t i = 0; i < n; ++i)
    {
      if (fixed(i))
      {
        continue;
      }
      const Eigen::Vector3d move = Parameters.stiffness * shift[i] / static_cast<double>(Memberships[i]);
      if (!Awake[i] && move.squaredNorm() > moveWakes)
      {
        wake(static_cast<int>(i));
      }
      if (Awake[i])
      {
        predicted[i] += move;
      }
    }
  }
  const size_t count = matchAwakeClusters();
  for (size_t k = 0; k < count; ++k)
  {
    const int i = AwakeClusters[k];
    if (Awake[i])
    {
      Rotations[i] = matched[k];
      Orientations[i] = matchedQ[k];
    }
  }
  for (size_t i = 0; i < n; ++i)
  {
    if (Awake[i])
    {
      Velocities[i] = fixed(i) ? Eigen::Vector3d::Zero()
                               : Eigen::Vector3d((1.0 - Parameters.damping) * (predicted[i] - Positions[i]));
      Positions[i] = predicted[i];
    }
  }
}
}
