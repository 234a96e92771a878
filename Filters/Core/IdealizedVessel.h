#ifndef vesselmorph_IdealizedVessel_h
#define vesselmorph_IdealizedVessel_h

#include "SurfaceBinding.h"

#include <vector>

namespace vesselmorph
{
/** @brief Shapes of the idealized vessel. */
enum class VesselShape
{
  Straight = 0,
  Curved = 1,
  Bifurcation = 2
};

/** @brief Parameters of an idealized vessel (lengths in model units). */
struct VesselParameters
{
  VesselShape shape = VesselShape::Straight;
  double radius = 1.0;       // inlet (trunk) radius
  double length = 10.0;      // straight and curved: total; bifurcation: trunk length
  double bendAngle = 90.0;   // curved: degrees turned over the length
  double daughterLength = 8.0;
  double bifurcationAngle = 70.0; // degrees between the two daughters
  /** Daughter radius over trunk radius; Murray's law for a symmetric split: 2^(-1/3). */
  double daughterRadiusRatio = 0.7937005259840998;
  int resolution = 32; // points around the circumference
};

/**
 * @brief The centerline of an idealized vessel in SimVascular's layout: one polyline of
 * points per region, with branch / junction ids and the radius per point.
 */
struct IdealizedCenterline
{
  std::vector<Vec3> points;
  std::vector<double> radius;
  std::vector<int> branchId;      // -1 inside the junction
  std::vector<int> bifurcationId; // -1 outside the junction
  std::vector<double> path;       // arc length, restarting in every region
  std::vector<std::array<int, 2>> centerlineId; // 0/1 membership of the (up to) two outlet paths
  std::vector<std::array<std::int64_t, 2>> lines; // two-point lines
};

/** Throws InputError on out-of-range parameters. */
void validate(const VesselParameters& parameters);

IdealizedCenterline idealizedCenterline(const VesselParameters& parameters);

/**
 * Swept tube around a single-branch centerline (straight and curved shapes): rings on
 * rotation-minimizing frames, planar caps. faceIds: wall 1, inlet cap 2, outlet cap 3.
 */
SurfaceMesh sweptTube(const IdealizedCenterline& centerline, int resolution);

/**
 * Signed distance (negative inside) to the bifurcation's lumen: the smooth union of the
 * trunk and daughter tubes, not yet cut at the ends.
 */
double bifurcationDistance(const VesselParameters& parameters, const Vec3& p);

/** @brief A plane cutting one open end of the bifurcation: keep (x - point)·normal <= 0. */
struct EndPlane
{
  Vec3 point;
  Vec3 normal; // outward
};
std::vector<EndPlane> bifurcationEnds(const VesselParameters& parameters);
}

#endif
