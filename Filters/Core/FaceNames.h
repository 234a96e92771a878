#ifndef vesselmorph_FaceNames_h
#define vesselmorph_FaceNames_h

#include "SurfaceBinding.h"

#include <istream>
#include <map>
#include <string>

namespace vesselmorph
{
enum class FaceType
{
  Wall,
  Cap,
  Unknown
};

/** @brief The name and type SimVascular gives one ModelFaceID. */
struct FaceName
{
  std::string name;
  FaceType type = FaceType::Unknown;
};

/** Face names by ModelFaceID. */
using FaceNames = std::map<int, FaceName>;

/**
 * The faces of a SimVascular model file (`.mdl`, XML): every `<face id= name= type=>` element,
 * type "wall" or "cap" (empty or absent: unknown). Throws InputError naming the line for a face
 * without an integer id or a name, a name with white space, a repeated id or name, an unknown
 * type, an unterminated tag, or a file that names no face.
 */
FaceNames readModelFaceNames(std::istream& in);

/**
 * The faces of a SimVascular `.vtp.facenames` file (Tcl): lines `set gPolyDataFaceNames(<id>)
 * {<name>}` (or gOCCTFaceNames); `global` lines, other `set` lines and `#` comments are skipped.
 * As SimVascular does, names starting with "wall" are walls, with "cap" caps. Throws InputError
 * as readModelFaceNames does, and for any other line.
 */
FaceNames readFaceNamesFile(std::istream& in);

/** Reads `path` as a `.mdl` file or, for any other name, as a `.facenames` file. Throws InputError. */
FaceNames readFaceNames(const std::string& path);

/** @brief The cap face that closes one end of the vessel tree. */
struct EndFace
{
  int faceId = -1;
  std::string name;
  Vec3 centroid = Vec3::Zero();
};

/**
 * Names the tree's ends after the cap faces closing them, by geometry: each cap face (named a
 * cap, or of unknown type and found planar at an end by detectCaps) goes to the tree end nearest
 * its area-weighted centroid. Returns the cap face of every matched end, by tree node. Throws
 * InputError when the surface has no face ids, a named cap is not on the surface, no end lies
 * within two cap radii of a cap (the centerlines do not reach it), two ends are about equally
 * near a cap, or two caps are nearest to the same end.
 */
std::map<int, EndFace> matchCapsToEnds(const VesselTree& tree, const SurfaceMesh& mesh, const FaceNames& names);
}

#endif
