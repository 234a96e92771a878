// Unit tests of the Oriented Particles core and of skinning.
#include "IdealizedVessel.h"
#include "Tortuosity.h"

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <random>

using namespace vesselmorph;

namespace
{
struct Chain
{
  std::vector<Eigen::Vector3d> rest;
  std::vector<std::vector<int>> neighbours;
};

/** A gently curved chain of n particles, one unit apart. */
Chain chain(int n)
{
  Chain c;
  for (int i = 0; i < n; ++i)
  {
    c.rest.emplace_back(0.05 * i * i, 0.0, static_cast<double>(i));
    c.neighbours.push_back({});
    if (i > 0)
    {
      c.neighbours[i].push_back(i - 1);
      c.neighbours[i - 1].push_back(i);
    }
  }
  return c;
}

/** The rotation nearest A by a Jacobi SVD: U diag(1, 1, det) V^T. */
Eigen::Matrix3d nearestRotationBySvd(const Eigen::Matrix3d& A)
{
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  if ((U * svd.matrixV().transpose()).determinant() < 0.0)
  {
    U.col(2) *= -1.0;
  }
  return U * svd.matrixV().transpose();
}

Eigen::Matrix3d someRotation()
{
  return Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
}

double maxError(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b)
{
  double e = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    e = std::max(e, (a[i] - b[i]).norm());
  }
  return e;
}
}

TEST(OrientedParticles, PolarRotationIsTheNearestRotation)
{
  // Against a Jacobi SVD (U diag(1, 1, det) V^T): random matrices, near-rotations, reflections
  // and nearly singular ones; the result is a rotation and reaches the same tr(R^T A).
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 3000; ++i)
  {
    Eigen::Matrix3d A;
    for (int k = 0; k < 9; ++k)
    {
      A(k / 3, k % 3) = g(rng);
    }
    if (i % 3 == 0)
    {
      const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
      A = q.toRotationMatrix() * (Eigen::Matrix3d::Identity() + 0.01 * A);
    }
    if (i % 5 == 0)
    {
      A.col(i % 3) *= 1e-9;
    }
    const Eigen::Matrix3d expected = nearestRotationBySvd(A);
    const Eigen::Vector3d singularValues = Eigen::JacobiSVD<Eigen::Matrix3d>(A).singularValues();
    const Eigen::Matrix3d R = polarRotation(A);
    ASSERT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12) << i;
    ASSERT_NEAR(R.determinant(), 1.0, 1e-12) << i;
    ASSERT_NEAR(R.cwiseProduct(A).sum(), expected.cwiseProduct(A).sum(), 1e-12 * (1.0 + A.norm())) << i;
    if (singularValues(1) > 1e-3 * singularValues(0))
    {
      ASSERT_NEAR((R - expected).norm(), 0.0, 1e-9) << i; // unique when the two strongest axes are
    }
  }
  EXPECT_TRUE(polarRotation(Eigen::Matrix3d::Zero()).isIdentity());
  EXPECT_TRUE(polarRotation(2.0 * Eigen::Matrix3d::Identity()).isApprox(Eigen::Matrix3d::Identity(), 1e-14));
}

TEST(OrientedParticles, PolarRotationFromANearbyRotation)
{
  // Newton's method from a rotation near the answer, on a cluster's kind of moment matrix (one
  // strong axis, two weak nearly equal ones, where the closed form through A^T A loses half its
  // digits): the SVD's rotation to 1e-12. For reflections (whose answer turns with the gap
  // between the weak axes) the same maximum of tr(R^T A). From afar it is the closed form.
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  auto randomRotation = [&](double angle) {
    return Eigen::AngleAxisd(angle, Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized()).toRotationMatrix();
  };
  for (int i = 0; i < 2000; ++i)
  {
    Eigen::Matrix3d noise;
    for (int k = 0; k < 9; ++k)
    {
      noise(k / 3, k % 3) = 0.01 * g(rng);
    }
    Eigen::Matrix3d A = randomRotation(3.0 * g(rng)) * (Eigen::Vector3d(1.0, 0.02, 0.02).asDiagonal().toDenseMatrix() + noise);
    if (i % 4 == 0)
    {
      A.col(i % 3) *= -1.0; // det(A) < 0: the weakest axis flips
    }
    const Eigen::Matrix3d expected = nearestRotationBySvd(A);
    const Eigen::Matrix3d R = polarRotation(A, expected * randomRotation(i % 2 ? 1e-3 : 0.1));
    ASSERT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12) << i;
    if (A.determinant() > 0.0)
    {
      ASSERT_NEAR((R - expected).norm(), 0.0, 1e-12) << i;
    }
    else
    {
      ASSERT_NEAR(R.cwiseProduct(A).sum(), expected.cwiseProduct(A).sum(), 1e-12) << i;
    }
    const Eigen::Matrix3d far = expected * randomRotation(2.5);
    EXPECT_EQ(polarRotation(A, far), polarRotation(A)) << i;
    // Several at once (a full group of lanes and a part of one), some from afar: each the same as alone.
    const Eigen::Matrix3d many[5] = { A, A.transpose(), -A, A, 2.0 * A.transpose() };
    Eigen::Matrix3d near[5] = { expected * randomRotation(1e-3), far, expected * randomRotation(0.1), far,
      expected.transpose() };
    Eigen::Matrix3d alone[5];
    for (int k = 0; k < 5; ++k)
    {
      alone[k] = polarRotation(many[k], near[k]);
    }
    Eigen::Quaterniond nearQ[5];
    for (int k = 0; k < 5; ++k)
    {
      nearQ[k] = Eigen::Quaterniond(near[k]);
    }
    polarRotations(many, nearQ, near, 5);
    for (int k = 0; k < 5; ++k)
    {
      EXPECT_EQ(near[k], alone[k]) << i << " " << k;
      // (the quaternion of the closed form's matrix, which is orthonormal to about 1e-12)
      EXPECT_LT((nearQ[k].toRotationMatrix() - alone[k]).norm(), 1e-10) << i << " " << k;
    }
  }
}

TEST(OrientedParticles, RestStateIsAFixedPoint)
{
  const auto c = chain(12);
  OrientedParticles particles(c.rest, c.neighbours, std::vector<bool>(12, false), {});
  for (int k = 0; k < 20; ++k)
  {
    particles.step(-1, Eigen::Vector3d::Zero());
  }
  EXPECT_LT(maxError(particles.positions(), c.rest), 1e-12);
  EXPECT_LT(particles.kineticEnergy(), 1e-24);
}

TEST(OrientedParticles, RigidMotionOfAFreeChainIsKept)
{
  const auto c = chain(10);
  OrientedParticles particles(c.rest, c.neighbours, std::vector<bool>(10, false), {});
  const Eigen::Matrix3d R = someRotation();
  const Eigen::Vector3d t(1.0, -2.0, 0.5);
  std::vector<Eigen::Vector3d> moved;
  for (const auto& x : c.rest)
  {
    moved.push_back(R * x + t);
  }
  particles.setState(moved, std::vector<Eigen::Vector3d>(10, Eigen::Vector3d::Zero()),
    std::vector<Eigen::Matrix3d>(10, R));
  for (int k = 0; k < 10; ++k)
  {
    particles.step(-1, Eigen::Vector3d::Zero());
  }
  EXPECT_LT(maxError(particles.positions(), moved), 1e-9);
  for (const auto& rotation : particles.rotations())
  {
    EXPECT_LT((rotation - R).norm(), 1e-9);
  }
}

TEST(OrientedParticles, PinnedPointsStayAndTheHandleFollows)
{
  const auto c = chain(11);
  std::vector<bool> pinned(11, false);
  pinned[0] = pinned[10] = true;
  OrientedParticles particles(c.rest, c.neighbours, pinned, {});
  const Eigen::Vector3d target = c.rest[5] + Eigen::Vector3d(3.0, 1.0, 0.0);
  for (const auto& p : straightPath(c.rest[5], target, 10))
  {
    particles.step(5, p);
  }
  for (int k = 0; k < 30; ++k) // relax with the handle held
  {
    particles.step(5, target);
  }
  EXPECT_EQ(particles.positions()[0], c.rest[0]);
  EXPECT_EQ(particles.positions()[10], c.rest[10]);
  EXPECT_LT((particles.positions()[5] - target).norm(), 1e-12);
  // The neighbours follow the handle: the chain bends rather than tearing. Pinned at both ends,
  // each half must stretch from about 5 to about 5.9 units: links average about 1.18, the ones
  // next to the constraints stretch most.
  EXPECT_GT(particles.positions()[4].x(), c.rest[4].x() + 1.5);
  for (int i = 0; i < 10; ++i)
  {
    EXPECT_LT((particles.positions()[i + 1] - particles.positions()[i]).norm(), 1.6) << "link " << i;
  }
}

TEST(OrientedParticles, FarParticlesSleepAtRest)
{
  // A long chain pinned every sixth particle, dragged near one end: the pins damp the motion,
  // and the far particles are never moved by more than the sleep tolerance.
  const int n = 120;
  const auto c = chain(n);
  std::vector<bool> pinned(n, false);
  for (int i = 0; i < n; i += 6)
  {
    pinned[i] = true;
  }
  const Eigen::Vector3d target = c.rest[3] + Eigen::Vector3d(1.5, 0.5, 0.0);
  auto drag = [&](double sleepTolerance) {
    ParticleParameters parameters;
    parameters.sleepTolerance = sleepTolerance;
    OrientedParticles particles(c.rest, c.neighbours, pinned, parameters);
    for (const auto& p : straightPath(c.rest[3], target, 40))
    {
      particles.step(3, p);
    }
    for (int k = 0; k < 20; ++k)
    {
      particles.step(3, target);
    }
    return particles;
  };
  const OrientedParticles sleeping = drag(ParticleParameters().sleepTolerance), all = drag(0.0);
  int awake = 0;
  double difference = 0.0, turn = 0.0, sleepersMove = 0.0;
  for (int i = 0; i < n; ++i)
  {
    EXPECT_TRUE(all.awake(i));
    awake += sleeping.awake(i);
    difference = std::max(difference, (sleeping.positions()[i] - all.positions()[i]).norm());
    turn = std::max(turn, (sleeping.rotations()[i] - all.rotations()[i]).norm());
    if (!sleeping.awake(i))
    {
      EXPECT_EQ(sleeping.positions()[i], c.rest[i]) << i;
      EXPECT_EQ(sleeping.velocities()[i], Eigen::Vector3d::Zero()) << i;
      EXPECT_EQ(sleeping.rotations()[i], Eigen::Matrix3d::Identity()) << i;
      sleepersMove = std::max(sleepersMove, (all.positions()[i] - c.rest[i]).norm());
    }
  }
  EXPECT_GT(awake, 10);
  EXPECT_LT(awake, n / 2);
  EXPECT_EQ(sleeping.positions()[3], target);
  EXPECT_GT((all.positions()[2] - c.rest[2]).norm(), 0.3); // the drag did bend the chain
  // The same drag as with every particle simulated, far below the float precision of the output.
  EXPECT_LT(difference, 1e-6);
  EXPECT_LT(turn, 1e-6);
  EXPECT_LT(sleepersMove, 1e-6);
}

TEST(OrientedParticles, DampingRemovesEnergy)
{
  const auto c = chain(15);
  std::mt19937 rng(11);
  std::normal_distribution<double> kick(0.0, 0.3);
  std::vector<Eigen::Vector3d> velocities(15);
  for (auto& v : velocities)
  {
    v = Eigen::Vector3d(kick(rng), kick(rng), kick(rng));
  }
  auto energyAfter = [&](double damping, int steps, bool monotone) {
    ParticleParameters parameters;
    parameters.damping = damping;
    OrientedParticles particles(c.rest, c.neighbours, std::vector<bool>(15, false), parameters);
    particles.setState(c.rest, velocities, std::vector<Eigen::Matrix3d>(15, Eigen::Matrix3d::Identity()));
    double previous = particles.kineticEnergy();
    for (int k = 0; k < steps; ++k)
    {
      particles.step(-1, Eigen::Vector3d::Zero());
      if (monotone)
      {
        EXPECT_LE(particles.kineticEnergy(), previous * (1.0 + 1e-9)) << "step " << k;
      }
      previous = particles.kineticEnergy();
    }
    return previous;
  };
  double initial = 0.0;
  for (const auto& v : velocities)
  {
    initial += 0.5 * v.squaredNorm();
  }
  EXPECT_LT(energyAfter(0.2, 60, true), 1e-3 * initial);
  EXPECT_LT(energyAfter(0.5, 20, true), energyAfter(0.1, 20, false));
}

TEST(OrientedParticles, Deterministic)
{
  const auto c = chain(9);
  std::vector<bool> pinned(9, false);
  pinned[0] = true;
  auto run = [&]() {
    OrientedParticles particles(c.rest, c.neighbours, pinned, {});
    for (const auto& p : straightPath(c.rest[8], c.rest[8] + Eigen::Vector3d(2, 2, 0), 7))
    {
      particles.step(8, p);
    }
    return particles.positions();
  };
  EXPECT_EQ(run(), run());
}

namespace
{
struct Tube
{
  SurfaceMesh mesh;
  VesselTree tree;
  SurfaceBinding binding;
};

Tube tube()
{
  VesselParameters p;
  p.length = 12.0;
  p.resolution = 24;
  const auto c = idealizedCenterline(p);
  Tube t;
  t.mesh = sweptTube(c, p.resolution);
  CenterlineInput input{ c.points, {}, c.radius };
  for (const auto& line : c.lines)
  {
    input.lines.push_back({ line[0], line[1] });
  }
  t.tree = VesselTree::fromCenterlines(input);
  t.binding = SurfaceBinding::bind(t.tree, t.mesh);
  return t;
}
}

TEST(Skinning, WeightsArePartitionsOfUnityAndCapsUseOneBone)
{
  const auto t = tube();
  const auto weights = skinningWeights(t.tree, t.binding, t.mesh.points, 4, 2.0);
  for (size_t i = 0; i < weights.size(); ++i)
  {
    double sum = 0.0;
    for (int j = 0; j < weights.count(i); ++j)
    {
      EXPECT_GE(weights.weight(i, j), 0.0);
      sum += weights.weight(i, j);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    if (t.binding.vertices()[i].cap >= 0)
    {
      EXPECT_EQ(weights.count(i), 1);
    }
    else
    {
      EXPECT_GE(weights.count(i), 1);
      EXPECT_LE(weights.count(i), 4);
    }
  }
}

TEST(Skinning, VerticesMoveContinuouslyAlongTheVessel)
{
  // A line of points on the wall, finely spaced: as each point's set of nearest bones changes, its
  // skinned position must not jump.
  const auto t = tube();
  SurfaceMesh line;
  const double ds = 0.002;
  for (double z = 0.5; z < 11.5; z += ds)
  {
    line.points.emplace_back(1.0, 0.0, z);
  }
  const auto binding = SurfaceBinding::bind(t.tree, line);
  const auto weights = skinningWeights(t.tree, binding, line.points, 4, 2.0);
  std::vector<BoneTransform> bones;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-0.6, 0.6);
  for (const auto& cp : t.tree.controlPoints())
  {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitY()).toRotationMatrix();
    bones.push_back({ cp.position, cp.position + Eigen::Vector3d(angle(rng), 0.0, 0.0), R });
  }
  for (auto method : { SkinningMethod::LinearBlend, SkinningMethod::DualQuaternion })
  {
    const auto moved = skin(line.points, weights, bones, method);
    double largest = 0.0;
    for (size_t i = 1; i < moved.size(); ++i)
    {
      largest = std::max(largest, (moved[i] - moved[i - 1]).norm());
    }
    EXPECT_LT(largest, 20.0 * ds) << "a jump in the skinned surface";
  }
}

TEST(Skinning, RigidBoneMotionMovesVerticesRigidly)
{
  const auto t = tube();
  const auto weights = skinningWeights(t.tree, t.binding, t.mesh.points, 4, 2.0);
  const Eigen::Matrix3d R = someRotation();
  const Eigen::Vector3d shift(0.3, 4.0, -1.0);
  std::vector<BoneTransform> bones;
  for (const auto& cp : t.tree.controlPoints())
  {
    bones.push_back({ cp.position, R * cp.position + shift, R });
  }
  for (auto method : { SkinningMethod::LinearBlend, SkinningMethod::DualQuaternion })
  {
    const auto moved = skin(t.mesh.points, weights, bones, method);
    for (size_t i = 0; i < moved.size(); ++i)
    {
      EXPECT_LT((moved[i] - (R * t.mesh.points[i] + shift)).norm(), 1e-9);
    }
  }
}

TEST(Skinning, StillBonesKeepTheirVerticesToTheBit)
{
  // Only the bones beyond z = 8 move: the vertices bound to still bones alone stay exactly where
  // they were (a blend of one point is that point only to rounding), the others follow.
  const auto t = tube();
  const auto weights = skinningWeights(t.tree, t.binding, t.mesh.points, 4, 2.0);
  const Eigen::Matrix3d R = someRotation();
  std::vector<BoneTransform> bones;
  std::vector<bool> moving;
  for (const auto& cp : t.tree.controlPoints())
  {
    moving.push_back(cp.position.z() > 8.0);
    bones.push_back(moving.back() ? BoneTransform{ cp.position, cp.position + Eigen::Vector3d(0.5, 0, 0), R }
                                  : BoneTransform{ cp.position, cp.position, Eigen::Matrix3d::Identity() });
  }
  for (auto method : { SkinningMethod::LinearBlend, SkinningMethod::DualQuaternion })
  {
    const auto moved = skin(t.mesh.points, weights, bones, method);
    int kept = 0, followed = 0;
    for (size_t i = 0; i < moved.size(); ++i)
    {
      bool still = true;
      for (int j = 0; j < weights.count(i); ++j)
      {
        still = still && !moving[weights.bone(i, j)];
      }
      if (still)
      {
        EXPECT_EQ(moved[i], t.mesh.points[i]) << i;
        ++kept;
      }
      else
      {
        EXPECT_GT((moved[i] - t.mesh.points[i]).norm(), 1e-3) << i;
        ++followed;
      }
    }
    EXPECT_GT(kept, 100);
    EXPECT_GT(followed, 100);
  }
}

TEST(Tortuosity, HandleErrors)
{
  const auto t = tube();
  std::vector<bool> all(t.tree.controlPoints().size(), true);
  EXPECT_THROW(handleControlPoint(t.tree, all, Eigen::Vector3d(0, 0, 6)), InputError);
  const auto pinned = pinnedControlPoints(t.tree, {});
  // Grabbing the inlet itself would silently drag its neighbour.
  EXPECT_THROW(handleControlPoint(t.tree, pinned, Eigen::Vector3d(0, 0, 0)), InputError);
  EXPECT_THROW(handleControlPoint(t.tree, pinned, Eigen::Vector3d(0, std::nan(""), 0)), InputError);
  const int handle = handleControlPoint(t.tree, pinned, Eigen::Vector3d(0.2, 0, 6.1));
  EXPECT_NEAR(t.tree.controlPoints()[handle].position.z(), 6.0, 1e-9);
  PinOptions bad;
  bad.extra = { 1000 };
  EXPECT_THROW(pinnedControlPoints(t.tree, bad), InputError);
  DragParameters drag;
  drag.handle = handle;
  EXPECT_THROW(simulateDrag(t.tree, pinned, drag), InputError); // no step
}

TEST(Tortuosity, ContinuedDragEqualsTheWholeDragFromRest)
{
  const auto t = tube();
  const auto pinned = pinnedControlPoints(t.tree, {});
  const int handle = handleControlPoint(t.tree, pinned, Eigen::Vector3d(0, 0, 6));
  const Eigen::Vector3d grab = t.tree.controlPoints()[handle].position;
  DragParameters whole;
  whole.handle = handle;
  whole.path = straightPath(grab, grab + Eigen::Vector3d(3, 1, 0), 30);
  const auto expected = simulateDrag(t.tree, pinned, whole);

  // One mouse motion at a time, as the GUI drags: each update only adds one step.
  DragSimulation live(t.tree, pinned, handle, whole.particles);
  std::vector<BoneTransform> bones;
  for (size_t k = 1; k <= whole.path.size(); ++k)
  {
    bones = live.follow({ whole.path.begin(), whole.path.begin() + k }, whole.relaxationSteps);
  }
  double largest = 0.0;
  for (size_t i = 0; i < bones.size(); ++i)
  {
    EXPECT_EQ(bones[i].position, expected[i].position) << "control point " << i;
    EXPECT_EQ(bones[i].rotation, expected[i].rotation) << "control point " << i;
    largest = std::max(largest, (bones[i].position - bones[i].rest).norm());
  }
  EXPECT_GT(largest, 2.0); // the drag did move the chain

  // A path that does not extend the last one starts again from rest.
  DragParameters other = whole;
  other.path = straightPath(grab, grab + Eigen::Vector3d(-2, 0, 0), 10);
  const auto restarted = live.follow(other.path, other.relaxationSteps);
  const auto fresh = simulateDrag(t.tree, pinned, other);
  for (size_t i = 0; i < restarted.size(); ++i)
  {
    EXPECT_EQ(restarted[i].position, fresh[i].position) << "control point " << i;
  }
  EXPECT_TRUE(live.isFor(pinned, handle, whole.particles));
  ParticleParameters stiffer = whole.particles;
  stiffer.stiffness = 0.9;
  EXPECT_FALSE(live.isFor(pinned, handle, stiffer));
}
