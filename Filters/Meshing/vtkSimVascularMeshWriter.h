/**
 * @class vtkSimVascularMeshWriter
 * @brief Writes a tetrahedral mesh as SimVascular's `mesh-complete` folder, ready for svSolver/svFSI.
 *
 * Input 0: the volume mesh (vtkUnstructuredGrid of tetrahedra, e.g. output 0 of
 * vtkVolumeMeshFilter). Input 1 (optional): its boundary surface, triangles with cell array
 * `ModelFaceID` whose points coincide with points of the volume mesh (output 1 of
 * vtkVolumeMeshFilter, or the surface it meshed); without it the boundary and its face ids come
 * from the volume mesh's 4-component cell array `BoundaryFaceID` (as vtkVolumeMeshFilter writes
 * it), which is not written to the .vtu. FileName is the folder to write, conventionally
 * `.../mesh-complete`; it is created when missing and holds
 *
 * - `mesh-complete.mesh.vtu`: the volume mesh with `GlobalNodeID` (points) and
 *   `GlobalElementID`, `ModelRegionID` (cells), all 1-based: node k is point k-1;
 * - `mesh-complete.exterior.vtp`: the boundary, triangles turned to face outward, with
 *   `GlobalNodeID` of each point in the volume mesh, `GlobalElementID` of the tetrahedron each
 *   face bounds and `ModelFaceID`;
 * - `walls_combined.vtp`: the wall faces of the exterior;
 * - `mesh-surfaces/<face name>.vtp`: one file per ModelFaceID, same arrays.
 *
 * Face names and types come from the SimVascular model file (`.mdl`, `<face id= name= type=>`)
 * when ModelFileName is set; otherwise planar faces are caps `cap_<id>` and the others walls
 * `wall_<id>`. Each file is written under a temporary name, and all are renamed only once every one is
 * written: a reader never sees a partial file, and a failed write leaves the previous files intact. Files are VTK XML with inline binary data (readable by every VTK 9 reader,
 * Debian's included).
 */
#ifndef vtkSimVascularMeshWriter_h
#define vtkSimVascularMeshWriter_h

#include "VesselMorphMeshingModule.h"

#include "vtkWriter.h"

#include <string>

class VESSELMORPHMESHING_EXPORT vtkSimVascularMeshWriter : public vtkWriter
{
public:
  static vtkSimVascularMeshWriter* New();
  vtkTypeMacro(vtkSimVascularMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The folder to write (e.g. `/path/to/mesh-complete`). */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** Optional SimVascular model file (`.mdl`) naming the faces; empty: `wall_<id>` / `cap_<id>`. */
  vtkSetStringMacro(ModelFileName);
  vtkGetStringMacro(ModelFileName);
  ///@}

protected:
  vtkSimVascularMeshWriter();
  ~vtkSimVascularMeshWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  char* ModelFileName = nullptr;

private:
  vtkSimVascularMeshWriter(const vtkSimVascularMeshWriter&) = delete;
  void operator=(const vtkSimVascularMeshWriter&) = delete;
};

#endif
