#ifndef vesselmorph_Frames_h
#define vesselmorph_Frames_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace vesselmorph
{
/** Any unit vector perpendicular to the unit vector t. */
inline Eigen::Vector3d perpendicular(const Eigen::Vector3d& t)
{
  const Eigen::Vector3d axis = std::abs(t.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return (axis - axis.dot(t) * t).normalized();
}

/**
 * One step of the double-reflection method (Wang, Juettler, Zheng, Liu 2008) for
 * rotation-minimizing frames: carries the normal r at (x0, t0) to (x1, t1).
 */
inline Eigen::Vector3d transportNormal(const Eigen::Vector3d& x0, const Eigen::Vector3d& t0,
  const Eigen::Vector3d& r, const Eigen::Vector3d& x1, const Eigen::Vector3d& t1)
{
  const Eigen::Vector3d v1 = x1 - x0;
  const double c1 = v1.squaredNorm();
  Eigen::Vector3d rL = r, tL = t0;
  if (c1 > 1e-24)
  {
    rL = r - (2.0 / c1) * v1.dot(r) * v1;
    tL = t0 - (2.0 / c1) * v1.dot(t0) * v1;
  }
  const Eigen::Vector3d v2 = t1 - tL;
  const double c2 = v2.squaredNorm();
  Eigen::Vector3d next = c2 > 1e-24 ? Eigen::Vector3d(rL - (2.0 / c2) * v2.dot(rL) * v2) : rL;
  next -= next.dot(t1) * t1;
  return next.norm() > 1e-12 ? Eigen::Vector3d(next.normalized()) : perpendicular(t1);
}
}

#endif
