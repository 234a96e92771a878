#ifndef vesselmorph_LumenMorphs_h
#define vesselmorph_LumenMorphs_h

#include "MeshTopology.h"
#include "Pieces.h"
#include "SurfaceBinding.h"

#include <vector>

namespace vesselmorph
{
/** @brief A point of the tree given by branch and arc length. */
struct TreePoint
{
  int branch = -1;
  double s = 0.0;
};

/**
 * @brief Arc-length distances along the tree from one point to any other (through the
 * junctions), for profiles that follow the vessel rather than space.
 */
class TreeDistance
{
public:
  TreeDistance(const VesselTree& tree, TreePoint origin);
  double operator()(TreePoint p) const;

private:
  const VesselTree& Tree;
  TreePoint Origin;
  std::vector<double> FromStart, FromEnd; // node distances from the origin branch's two ends
};

enum class StenosisProfile
{
  Gaussian = 0,
  Cosine = 1
};

/** @brief A stenosis: centre on the tree, percent area reduction, width sigma, profile. */
struct StenosisParameters
{
  TreePoint center;
  double areaReduction = 50.0; // percent, 0 <= p < 100
  double width = 1.0;          // sigma, along the centerline
  StenosisProfile profile = StenosisProfile::Gaussian;
};

/**
 * Lumen scale factor at arc-length distance u from the stenosis centre: sqrt(1 - p/100) at
 * the centre, exactly 1 beyond 4 sigma (Gaussian, shifted to reach zero there) or beyond
 * 2 sigma (raised cosine). Scaling a cross-section about its centerline point by f scales
 * its area by f^2, whatever its shape.
 */
double stenosisScale(double u, const StenosisParameters& p);

/** Throws InputError for parameters out of range. */
void validate(const StenosisParameters& p);

/** New wall positions: each wall vertex moves toward its centerline projection. Caps stay. */
std::vector<Vec3> applyStenosis(const VesselTree& tree, const SurfaceBinding& binding,
  const SurfaceMesh& mesh, const StenosisParameters& p);

/** @brief An aneurysm: sphere of influence (centre, radius R), falloff exponent, height. */
struct AneurysmParameters
{
  Vec3 center = Vec3::Zero();
  double radius = 1.0;   // R
  double exponent = 2.0; // lambda
  double height = 0.5;   // largest outward displacement
};

void validate(const AneurysmParameters& p);

/**
 * New wall positions: vertices within R of the centre move along their smoothed,
 * area-weighted normal by height * w / w_max with w = (1 - |x - c| / R)^lambda, w_max the
 * weight of the wall vertex nearest the centre. Caps stay.
 */
std::vector<Vec3> applyAneurysm(const SurfaceBinding& binding, const SurfaceMesh& mesh,
  const AneurysmParameters& p, const Pieces& pieces = Pieces());

/** Area-weighted vertex normals, then `smoothing` rounds of averaging over each 1-ring. */
std::vector<Vec3> vertexNormals(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
  int smoothing = 0, const Pieces& pieces = Pieces());

/** Triangles whose normal turns by more than 90 degrees from `before` to `after`. */
int invertedTriangles(const SurfaceMesh& mesh, const std::vector<Vec3>& after);

/**
 * @brief Each wall triangle's arc-length span on each branch it touches, sorted: the triangles
 * that a section plane normal to the centerline can cut at a place are those spanning it.
 * Built once per surface binding.
 */
class SectionIndex
{
public:
  SectionIndex(const VesselTree& tree, const SurfaceBinding& binding, const SurfaceMesh& mesh);
  /** The triangles of `branch` whose span contains s (within `margin`). */
  void triangles(int branch, double s, double margin, std::vector<int>& out) const;

private:
  struct Span
  {
    double begin, end;
    int triangle;
    bool operator<(const Span& other) const { return begin < other.begin; }
  };
  std::vector<std::vector<Span>> Spans;
  std::vector<double> Widest;
};

/**
 * Lumen area at tree places: the plane section normal to the centerline of the wall triangles of
 * the place's branch that span it; NaN where that section is not closed (inside junctions, where
 * the wall belongs to several branches, or past the ends).
 */
std::vector<double> sectionAreas(const VesselTree& tree, const SectionIndex& index, const SurfaceMesh& mesh,
  const std::vector<TreePoint>& where);

/**
 * @brief How the lumen changed at each centerline point: the ratios of the plane section normal
 * to the centerline (cut from the wall triangles of the same branch that span that place)
 * after and before.
 */
struct SectionChange
{
  double radiusScale = 1.0; // nearest wall distance in the section
  double areaScale = 1.0;   // section area
};
std::vector<SectionChange> sectionChanges(const VesselTree& tree, const SurfaceBinding& binding,
  const SectionIndex& index, const std::vector<TreeLocation>& where, const SurfaceMesh& mesh,
  const std::vector<Vec3>& after, const Pieces& pieces = Pieces());
}

#endif
