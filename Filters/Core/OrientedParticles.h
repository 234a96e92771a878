#ifndef vesselmorph_OrientedParticles_h
#define vesselmorph_OrientedParticles_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace vesselmorph
{
/** @brief Parameters of the oriented-particles simulation. */
struct ParticleParameters
{
  int iterations = 4;      // shape-matching rounds per time step
  double stiffness = 0.8;  // fraction of the way to the goal per round, (0, 1]
  double damping = 0.2;    // fraction of the velocity removed per step, [0, 1]
  /** Radius of each particle's ellipsoid (a sphere), relative to the mean neighbour distance. */
  double particleSize = 0.3;
  /**
   * A particle at rest sleeps (is not simulated) until a step would move it by more than this,
   * relative to the mean neighbour distance, or turn it by more than this many radians; 0
   * simulates every particle from the first step.
   */
  double sleepTolerance = 1e-8;
};

/**
 * @class OrientedParticles
 * @brief Oriented Particles (Mueller & Chentanez 2011) on the centerline's control points.
 *
 * Every particle and its neighbours (two along a branch, three at a junction) form a
 * shape-matching cluster (Mueller et al. 2005): each round finds the rotation that best maps
 * the cluster's rest shape onto its current positions — the particles' own orientations enter
 * the moment matrix, so a straight, 3-point cluster still has a defined twist — and moves each
 * member toward its goal by the stiffness. Pinned particles and the dragged handle keep the
 * positions they are given. Deterministic: the same inputs give the same result.
 *
 * A drag moves a small part of a large tree: the particles start asleep, exactly at rest, and a
 * cluster whose members all sleep is not matched (at rest it is its own goal). A sleeping
 * particle wakes, for good, once its clusters would move or turn it by more than the sleep
 * tolerance; the handle wakes when it is first held.
 */
class OrientedParticles
{
public:
  OrientedParticles(std::vector<Eigen::Vector3d> rest, std::vector<std::vector<int>> neighbours,
    std::vector<bool> pinned, const ParticleParameters& parameters);

  /** One time step with particle `handle` (-1 for none) held at `handlePosition`. */
  void step(int handle, const Eigen::Vector3d& handlePosition);

  const std::vector<Eigen::Vector3d>& positions() const { return Positions; }
  const std::vector<Eigen::Vector3d>& rest() const { return Rest; }
  const std::vector<Eigen::Vector3d>& velocities() const { return Velocities; }
  /** Each particle's rotation from its rest orientation. */
  const std::vector<Eigen::Matrix3d>& rotations() const { return Rotations; }
  /** Sets the current state (for tests and to resume). */
  void setState(std::vector<Eigen::Vector3d> positions, std::vector<Eigen::Vector3d> velocities,
    std::vector<Eigen::Matrix3d> rotations);
  /** Kinetic energy 1/2 sum |v|^2 (unit masses). */
  double kineticEnergy() const;
  /** Whether particle i has woken (every one after setState, or with no sleep tolerance). */
  bool awake(size_t i) const { return Awake[i] != 0; }

private:
  /**
   * The first `count` awake clusters' best rotations onto `current`, each found from its last
   * one (in, out: both forms, in awake-cluster order), and their centres there; `ellipsoids`:
   * the particles' part of each one's moment matrix.
   */
  void matchClusters(size_t count, const std::vector<Eigen::Vector3d>& current,
    const std::vector<Eigen::Matrix3d>& ellipsoids, std::vector<Eigen::Quaterniond>& matchedQ,
    std::vector<Eigen::Matrix3d>& matched, std::vector<Eigen::Vector3d>& centres) const;
  /** Wakes particle i for good: the clusters it is in are matched from now on. */
  void wake(int i);

  std::vector<Eigen::Vector3d> Rest;
  // Cluster i: particle i and its neighbours, members [ClusterStart[i], ClusterStart[i + 1]).
  std::vector<int> ClusterStart;
  std::vector<int> Members;
  std::vector<Eigen::Vector3d> RestOffsets; // of each member from its cluster's rest centre
  std::vector<int> Memberships; // how many clusters each particle is in (at least its own)
  // The clusters particle i is in: InClusters[InClustersStart[i] .. InClustersStart[i + 1]).
  std::vector<int> InClustersStart;
  std::vector<int> InClusters;
  std::vector<bool> Pinned;
  ParticleParameters Parameters;
  double SphereTerm = 0.0; // a^2 / 5: the moment of a unit-mass sphere of radius a
  double SleepDistance = 0.0; // the sleep tolerance times the mean neighbour distance
  std::vector<Eigen::Vector3d> Positions;
  std::vector<Eigen::Vector3d> Velocities;
  std::vector<Eigen::Matrix3d> Rotations;
  std::vector<Eigen::Quaterniond> Orientations; // the same rotations as unit quaternions (Newton's state)
  std::vector<char> Awake; // 0: asleep, exactly at rest (zero velocity, no rotation)
  std::vector<int> AwakeClusters; // those with a member awake, in the order they woke
  std::vector<char> ClusterAwake;
};

/** The rotation of the polar decomposition of A (nearest proper rotation). */
Eigen::Matrix3d polarRotation(const Eigen::Matrix3d& A);

/**
 * The same rotation, found by Newton's method on the rotations from `near` (a rotation close
 * to it, e.g. the last one found for a slowly changing A): two or three steps instead of the
 * eigen-decomposition. Falls back to polarRotation(A) when `near` is not in the basin of the
 * maximum of tr(R^T A) (a step longer than half a radian, an indefinite Hessian, no convergence).
 */
Eigen::Matrix3d polarRotation(const Eigen::Matrix3d& A, const Eigen::Matrix3d& near);

/**
 * The same for `count` matrices A, faster than one by one: the rotations near them in, theirs
 * out, each as a unit quaternion Q and its matrix R.
 */
void polarRotations(const Eigen::Matrix3d* A, Eigen::Quaterniond* Q, Eigen::Matrix3d* R, size_t count);
}

#endif
