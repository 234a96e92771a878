#ifndef vesselmorph_Pieces_h
#define vesselmorph_Pieces_h

#include "HugePages.h"

#include <Eigen/Core>

#include <vector>

namespace vesselmorph
{
/**
 * @class Pieces
 * @brief Combines values over the pieces of a surface split across processes (MPI ranks), so
 * that a morph gives each piece exactly what the whole surface would.
 *
 * The morphs call these where a result depends on more than one vertex: the aneurysm's nearest
 * wall vertex and orientation, the normals at vertices shared by pieces, the plane sections
 * re-measured on the centerlines. Every piece must make the same calls in the same order. This
 * base class is the whole surface in one piece: it leaves every value as it is.
 */
class Pieces
{
public:
  virtual ~Pieces() = default;
  /** Element-wise sum, minimum, maximum over the pieces (each passes as many values). */
  virtual void sum(std::vector<double>&) const {}
  virtual void min(std::vector<double>&) const {}
  virtual void max(std::vector<double>&) const {}
  /**
   * At each vertex this piece shares with others, replaces the per-vertex value by its sum
   * over every piece holding the vertex (the same sum, in the same order, on each of them).
   */
  virtual void sumShared(HugeVector<Eigen::Vector3d>&) const {}
  /** Whether the surface is split into more than one piece. */
  virtual bool split() const { return false; }
};
}

#endif
