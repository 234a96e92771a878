/**
 * @file vtkVesselMorphPieces.h
 * @brief The pieces of a surface split across the processes of a vtkMultiProcessController
 * (module-internal, not wrapped).
 */
#ifndef vtkVesselMorphPieces_h
#define vtkVesselMorphPieces_h

#include "Pieces.h"
#include "SurfaceBinding.h"

#include "vtkType.h"

#include <utility>
#include <vector>

class vtkMultiProcessController;

/**
 * @brief Sums, minima and maxima over the processes, and sums at the vertices that pieces share
 * (the vertices of edges that only one triangle of a piece uses, matched across processes by
 * exact position). Constructing it and each call are collective: every process calls them.
 */
class vtkVesselMorphPieces : public vesselmorph::Pieces
{
public:
  vtkVesselMorphPieces(vtkMultiProcessController* controller, const vesselmorph::SurfaceMesh& mesh);

  void sum(std::vector<double>& values) const override;
  void min(std::vector<double>& values) const override;
  void max(std::vector<double>& values) const override;
  void sumShared(vesselmorph::HugeVector<Eigen::Vector3d>& values) const override;
  bool split() const override { return true; }

  /** Whether the flag is set on any process. */
  static bool any(vtkMultiProcessController* controller, bool flag);

private:
  void reduce(std::vector<double>& values, int operation) const;

  vtkMultiProcessController* Controller;
  std::vector<vtkIdType> Border;    // this piece's vertices on its open edges
  std::vector<vtkIdType> Counts;    // doubles each process sends in sumShared (3 per border vertex)
  std::vector<vtkIdType> Offsets;   // where each process's values start in the gathered buffer
  std::vector<std::vector<vtkIdType>> Copies; // per border vertex: gathered offsets of every copy, by process
};

#endif
