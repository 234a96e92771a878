#include "vtkSimVascularMeshWriter.h"

#include "FaceNames.h"
#include "InputError.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSimVascularMeshWriter);

namespace
{
namespace fs = std::filesystem;

struct WriteError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Face
{
  std::string name;
  bool wall = true;
};

using FaceKey = std::array<vtkIdType, 3>;
struct FaceKeyHash
{
  std::size_t operator()(const FaceKey& k) const
  {
    return std::hash<vtkIdType>()(k[0]) ^ (std::hash<vtkIdType>()(k[1]) * 0x9E3779B97F4A7C15ull) ^
      (std::hash<vtkIdType>()(k[2]) * 0xC2B2AE3D27D4EB4Full);
  }
};

FaceKey sortedKey(vtkIdType a, vtkIdType b, vtkIdType c)
{
  FaceKey k = { a, b, c };
  std::sort(k.begin(), k.end());
  return k;
}

vtkSmartPointer<vtkIntArray> intArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

std::map<int, Face> readModelFile(const std::string& path)
{
  std::map<int, Face> faces;
  try
  {
    for (const auto& [id, face] : vesselmorph::readFaceNames(path))
    {
      faces[id] = { face.name, face.type != vesselmorph::FaceType::Cap };
    }
  }
  catch (const vesselmorph::InputError& e)
  {
    throw WriteError(e.what());
  }
  for (const auto& [id, face] : faces)
  {
    if (face.name.find_first_of("/\\") != std::string::npos || face.name == "." || face.name == "..")
    {
      throw WriteError("face name '" + face.name + "' in " + path + " cannot be a file name");
    }
  }
  return faces;
}

/** Caps are planar: every triangle faces within a few degrees of the face's mean normal. */
bool isPlanar(vtkPolyData* exterior, const std::vector<vtkIdType>& cells)
{
  std::vector<std::array<double, 3>> normals;
  double mean[3] = { 0, 0, 0 };
  vtkNew<vtkIdList> ids;
  for (const vtkIdType c : cells)
  {
    exterior->GetCellPoints(c, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      exterior->GetPoint(ids->GetId(k), p[k]);
    }
    const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    std::array<double, 3> n = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len == 0.0)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      mean[k] += n[k]; // area-weighted
      n[k] /= len;
    }
    normals.push_back(n);
  }
  const double len = std::sqrt(mean[0] * mean[0] + mean[1] * mean[1] + mean[2] * mean[2]);
  if (normals.empty() || len == 0.0)
  {
    return false;
  }
  const double cosTolerance = std::cos(5.0 * M_PI / 180.0);
  return std::all_of(normals.begin(), normals.end(), [&](const std::array<double, 3>& n) {
    return (n[0] * mean[0] + n[1] * mean[1] + n[2] * mean[2]) / len >= cosTolerance;
  });
}

/** The given cells of a surface with only the points they use, point and cell arrays kept. */
vtkSmartPointer<vtkPolyData> subset(vtkPolyData* surface, const std::vector<vtkIdType>& cells)
{
  std::vector<vtkIdType> newId(surface->GetNumberOfPoints(), -1);
  std::vector<vtkIdType> oldId;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  for (const vtkIdType c : cells)
  {
    surface->GetCellPoints(c, ids);
    vtkIdType tri[3];
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType& n = newId[ids->GetId(k)];
      if (n < 0)
      {
        n = static_cast<vtkIdType>(oldId.size());
        oldId.push_back(ids->GetId(k));
      }
      tri[k] = n;
    }
    polys->InsertNextCell(3, tri);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(surface->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(oldId.size()));
  for (std::size_t i = 0; i < oldId.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), surface->GetPoint(oldId[i]));
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetPointData()->CopyAllocate(surface->GetPointData(), static_cast<vtkIdType>(oldId.size()));
  for (std::size_t i = 0; i < oldId.size(); ++i)
  {
    out->GetPointData()->CopyData(surface->GetPointData(), oldId[i], static_cast<vtkIdType>(i));
  }
  out->GetCellData()->CopyAllocate(surface->GetCellData(), static_cast<vtkIdType>(cells.size()));
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    out->GetCellData()->CopyData(surface->GetCellData(), cells[i], static_cast<vtkIdType>(i));
  }
  return out;
}

/**
 * The boundary recorded on the tetrahedra by vtkVolumeMeshFilter: cell array BoundaryFaceID,
 * component k the ModelFaceID of the face opposite vertex k (-1 inside).
 */
vtkSmartPointer<vtkPolyData> boundaryFromFaceIds(vtkUnstructuredGrid* volume)
{
  vtkDataArray* faceIds = volume->GetCellData()->GetArray("BoundaryFaceID");
  if (!faceIds || faceIds->GetNumberOfComponents() != 4)
  {
    throw WriteError("connect the boundary surface (input 1), or give a volume mesh with a 4-component "
                     "BoundaryFaceID cell array (VolumeMesh output 0)");
  }
  vtkNew<vtkCellArray> triangles;
  auto ids = intArray("ModelFaceID", 0);
  vtkNew<vtkIdList> corners;
  for (vtkIdType e = 0; e < volume->GetNumberOfCells(); ++e)
  {
    volume->GetCellPoints(e, corners);
    for (int k = 0; k < 4; ++k)
    {
      const double id = faceIds->GetComponent(e, k);
      if (id >= 0)
      {
        const vtkIdType tri[3] = { corners->GetId((k + 1) % 4), corners->GetId((k + 2) % 4), corners->GetId((k + 3) % 4) };
        triangles->InsertNextCell(3, tri);
        ids->InsertNextValue(static_cast<int>(std::lround(id)));
      }
    }
  }
  auto boundary = vtkSmartPointer<vtkPolyData>::New();
  boundary->SetPoints(volume->GetPoints());
  boundary->SetPolys(triangles);
  boundary->GetCellData()->AddArray(ids);
  return boundary;
}

/**
 * The folder's files, each written under a temporary name in its own folder and renamed only once
 * all are written: a failure leaves every previous file as it was, and no temporary behind.
 */
class StagedFiles
{
public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles()
  {
    std::error_code ignored;
    for (const auto& file : this->Files)
    {
      if (fs::is_regular_file(file.first, ignored))
      {
        fs::remove(file.first, ignored);
      }
    }
  }

  void write(vtkXMLWriter* writer, vtkDataObject* data, const fs::path& path)
  {
    const fs::path temporary = path.parent_path() / ("." + path.filename().string() + ".part");
    this->Files.emplace_back(temporary, path);
    writer->SetInputData(data);
    writer->SetDataModeToBinary(); // inline: no appended section (see README on Debian's expat)
    writer->SetFileName(temporary.string().c_str());
    // Write() reports success even when the file could not be opened: the error code tells.
    if (!writer->Write() || writer->GetErrorCode() != vtkErrorCode::NoError)
    {
      throw WriteError("cannot write " + path.string());
    }
  }

  void writeSurface(vtkPolyData* surface, const fs::path& path)
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    this->write(writer, surface, path);
  }

  /** Renames every temporary to its file (atomic each on POSIX). */
  void commit()
  {
    while (!this->Files.empty())
    {
      const auto [temporary, path] = this->Files.back();
      std::error_code error;
      fs::rename(temporary, path, error);
      if (error)
      {
        throw WriteError("cannot rename " + temporary.string() + " to " + path.string() + ": " + error.message());
      }
      this->Files.pop_back();
    }
  }

private:
  std::vector<std::pair<fs::path, fs::path>> Files;
};
}

vtkSimVascularMeshWriter::vtkSimVascularMeshWriter()
{
  this->SetNumberOfInputPorts(2);
}

vtkSimVascularMeshWriter::~vtkSimVascularMeshWriter()
{
  this->SetFileName(nullptr);
  this->SetModelFileName(nullptr);
}

int vtkSimVascularMeshWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkSimVascularMeshWriter::WriteData()
{
  auto* volumeIn = vtkUnstructuredGrid::SafeDownCast(this->GetInput(0));
  vtkSmartPointer<vtkPolyData> surfaceIn = vtkPolyData::SafeDownCast(this->GetInput(1));
  try
  {
    if (!this->FileName || !*this->FileName)
    {
      throw WriteError("no FileName (the mesh-complete folder to write)");
    }
    if (!volumeIn || volumeIn->GetNumberOfCells() == 0)
    {
      throw WriteError("needs a tetrahedral mesh (input 0)");
    }
    if (!surfaceIn)
    {
      surfaceIn = boundaryFromFaceIds(volumeIn);
    }
    if (surfaceIn->GetNumberOfPolys() == 0)
    {
      throw WriteError("the boundary surface has no triangles");
    }
    const vtkIdType ntets = volumeIn->GetNumberOfCells();
    for (vtkIdType e = 0; e < ntets; ++e)
    {
      if (volumeIn->GetCellType(e) != VTK_TETRA)
      {
        throw WriteError("the volume mesh has a cell that is not a linear tetrahedron (cell " + std::to_string(e) + ")");
      }
    }
    vtkDataArray* faceIdsIn = surfaceIn->GetCellData()->GetArray("ModelFaceID");
    if (!faceIdsIn || faceIdsIn->GetNumberOfTuples() != surfaceIn->GetNumberOfCells() ||
      surfaceIn->GetNumberOfCells() != surfaceIn->GetNumberOfPolys())
    {
      throw WriteError("the surface needs triangles only and a ModelFaceID cell array");
    }
    std::map<int, Face> faces;
    if (this->ModelFileName && *this->ModelFileName)
    {
      faces = readModelFile(this->ModelFileName);
    }

    // Volume: SimVascular's 1-based numbering, node k is point k - 1.
    vtkNew<vtkUnstructuredGrid> volume;
    volume->ShallowCopy(volumeIn);
    const vtkIdType nnodes = volume->GetNumberOfPoints();
    auto nodeIds = intArray("GlobalNodeID", nnodes);
    for (vtkIdType i = 0; i < nnodes; ++i)
    {
      nodeIds->SetValue(i, static_cast<int>(i + 1));
    }
    auto elementIds = intArray("GlobalElementID", ntets);
    for (vtkIdType e = 0; e < ntets; ++e)
    {
      elementIds->SetValue(e, static_cast<int>(e + 1));
    }
    // New point and cell data objects: the input's arrays are shared, not modified.
    vtkNew<vtkPointData> pointData;
    pointData->ShallowCopy(volumeIn->GetPointData());
    pointData->AddArray(nodeIds);
    volume->GetPointData()->ShallowCopy(pointData);
    vtkNew<vtkCellData> cellData;
    cellData->ShallowCopy(volumeIn->GetCellData());
    cellData->AddArray(elementIds);
    cellData->RemoveArray("BoundaryFaceID"); // recorded in the exterior and face files instead
    if (!cellData->GetArray("ModelRegionID"))
    {
      auto regions = intArray("ModelRegionID", ntets);
      regions->FillValue(1);
      cellData->AddArray(regions);
    }
    volume->GetCellData()->ShallowCopy(cellData);

    // Boundary faces of the tetrahedra (faces of exactly one), with their tetrahedron.
    std::unordered_map<FaceKey, std::pair<int, vtkIdType>, FaceKeyHash> tetFaces;
    tetFaces.reserve(static_cast<std::size_t>(2 * ntets + 16));
    vtkNew<vtkIdList> ids;
    static const int corners[4][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } };
    for (vtkIdType e = 0; e < ntets; ++e)
    {
      volume->GetCellPoints(e, ids);
      for (const auto& f : corners)
      {
        auto& entry = tetFaces[sortedKey(ids->GetId(f[0]), ids->GetId(f[1]), ids->GetId(f[2]))];
        entry.first++;
        entry.second = e;
      }
    }
    vtkIdType boundaryFaceCount = 0;
    for (const auto& [key, entry] : tetFaces)
    {
      boundaryFaceCount += entry.first == 1;
    }

    // Each surface point is a volume point (same coordinates).
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(volume);
    locator->BuildLocator();
    const double tolerance = 1e-9 * std::max(volume->GetLength(), 1e-300);
    const vtkIdType nsurf = surfaceIn->GetNumberOfPoints();
    std::vector<vtkIdType> volumeId(nsurf);
    for (vtkIdType i = 0; i < nsurf; ++i)
    {
      double p[3], q[3];
      surfaceIn->GetPoint(i, p);
      volumeId[i] = locator->FindClosestPoint(p);
      volume->GetPoint(volumeId[i], q);
      if (volumeId[i] < 0 || std::sqrt(vtkMath::Distance2BetweenPoints(p, q)) > tolerance)
      {
        throw WriteError("surface point " + std::to_string(i) + " is not a point of the volume mesh: pass the boundary the mesh was made from");
      }
    }
    const vtkIdType nfaces = surfaceIn->GetNumberOfCells();
    if (nfaces != boundaryFaceCount)
    {
      throw WriteError("the surface has " + std::to_string(nfaces) + " triangles, the volume mesh " +
        std::to_string(boundaryFaceCount) + " boundary faces");
    }
    vtkNew<vtkPolyData> exterior;
    exterior->SetPoints(surfaceIn->GetPoints());
    vtkNew<vtkCellArray> triangles;
    auto exteriorNodeIds = intArray("GlobalNodeID", nsurf);
    for (vtkIdType i = 0; i < nsurf; ++i)
    {
      exteriorNodeIds->SetValue(i, static_cast<int>(volumeId[i] + 1));
    }
    auto faceElements = intArray("GlobalElementID", nfaces);
    auto faceIds = intArray("ModelFaceID", nfaces);
    std::map<int, std::vector<vtkIdType>> cellsOfFace;
    vtkNew<vtkIdList> tetIds;
    vtkIdType flipped = 0;
    for (vtkIdType c = 0; c < nfaces; ++c)
    {
      surfaceIn->GetCellPoints(c, ids);
      if (ids->GetNumberOfIds() != 3)
      {
        throw WriteError("surface cell " + std::to_string(c) + " is not a triangle");
      }
      auto it = tetFaces.find(sortedKey(volumeId[ids->GetId(0)], volumeId[ids->GetId(1)], volumeId[ids->GetId(2)]));
      if (it == tetFaces.end() || it->second.first != 1)
      {
        throw WriteError("surface triangle " + std::to_string(c) + " is not a boundary face of the volume mesh");
      }
      it->second.first = -1; // matched: a second triangle on the same face fails above
      // Outward, as SimVascular's exteriors are: the tetrahedron's fourth vertex behind the face.
      volume->GetCellPoints(it->second.second, tetIds);
      vtkIdType apex = -1;
      for (vtkIdType k = 0; k < 4; ++k)
      {
        const vtkIdType v = tetIds->GetId(k);
        if (v != volumeId[ids->GetId(0)] && v != volumeId[ids->GetId(1)] && v != volumeId[ids->GetId(2)])
        {
          apex = v;
        }
      }
      double p[4][3];
      for (int k = 0; k < 3; ++k)
      {
        volume->GetPoint(volumeId[ids->GetId(k)], p[k]);
      }
      volume->GetPoint(apex, p[3]);
      double u[3], v[3], w[3], n[3];
      vtkMath::Subtract(p[1], p[0], u);
      vtkMath::Subtract(p[2], p[0], v);
      vtkMath::Subtract(p[3], p[0], w);
      vtkMath::Cross(u, v, n);
      if (vtkMath::Dot(n, w) > 0.0)
      {
        const vtkIdType second = ids->GetId(1);
        ids->SetId(1, ids->GetId(2));
        ids->SetId(2, second);
        flipped++;
      }
      triangles->InsertNextCell(ids);
      faceElements->SetValue(c, static_cast<int>(it->second.second + 1));
      const int faceId = static_cast<int>(std::lround(faceIdsIn->GetComponent(c, 0)));
      faceIds->SetValue(c, faceId);
      cellsOfFace[faceId].push_back(c);
    }
    vtkDebugMacro(<< flipped << " of " << nfaces << " surface triangles turned to face outward");
    exterior->SetPolys(triangles);
    exterior->GetPointData()->AddArray(exteriorNodeIds);
    exterior->GetCellData()->AddArray(faceElements);
    exterior->GetCellData()->AddArray(faceIds);

    std::vector<vtkIdType> wallCells;
    std::map<int, Face> named;
    for (const auto& [id, cells] : cellsOfFace)
    {
      Face face;
      if (!faces.empty())
      {
        auto it = faces.find(id);
        if (it == faces.end())
        {
          throw WriteError("ModelFaceID " + std::to_string(id) + " is not a face of " + this->ModelFileName);
        }
        face = it->second;
      }
      else
      {
        face.wall = !isPlanar(exterior, cells);
        face.name = (face.wall ? "wall_" : "cap_") + std::to_string(id);
      }
      if (face.wall)
      {
        wallCells.insert(wallCells.end(), cells.begin(), cells.end());
      }
      named[id] = face;
    }
    if (wallCells.empty())
    {
      throw WriteError("no face is a wall");
    }
    std::sort(wallCells.begin(), wallCells.end());

    const fs::path folder(this->FileName);
    std::error_code error;
    fs::create_directories(folder / "mesh-surfaces", error);
    if (error)
    {
      throw WriteError("cannot create " + (folder / "mesh-surfaces").string() + ": " + error.message());
    }
    StagedFiles files;
    {
      vtkNew<vtkXMLUnstructuredGridWriter> writer;
      files.write(writer, volume, folder / "mesh-complete.mesh.vtu");
    }
    files.writeSurface(subset(exterior, [&] {
      std::vector<vtkIdType> all(nfaces);
      for (vtkIdType c = 0; c < nfaces; ++c)
      {
        all[c] = c;
      }
      return all;
    }()),
      folder / "mesh-complete.exterior.vtp");
    files.writeSurface(subset(exterior, wallCells), folder / "walls_combined.vtp");
    for (const auto& [id, cells] : cellsOfFace)
    {
      files.writeSurface(subset(exterior, cells), folder / "mesh-surfaces" / (named[id].name + ".vtp"));
    }
    files.commit();
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("SimVascular export: " << e.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkSimVascularMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ModelFileName: " << (this->ModelFileName ? this->ModelFileName : "(none)") << "\n";
}
