#include "RegionRemesher.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace vesselmorph
{
namespace meshing
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Vertex = Mesh::Vertex_index;
using Face = Mesh::Face_index;
namespace PMP = CGAL::Polygon_mesh_processing;
}

RemeshedSurface remeshRegion(
  const TriangleSoup& input, const std::vector<std::uint8_t>& region, double targetEdgeLength, int iterations)
{
  const auto nPoints = static_cast<std::int64_t>(input.points.size());
  if (region.size() != input.triangles.size())
  {
    throw MeshingError("the region needs one flag per triangle");
  }
  if (!input.faceIds.empty() && input.faceIds.size() != input.triangles.size())
  {
    throw MeshingError("the face ids need one value per triangle");
  }
  if (!(targetEdgeLength > 0.0) || !std::isfinite(targetEdgeLength) || iterations < 1)
  {
    throw MeshingError("the target edge length must be positive and the iterations at least 1");
  }

  Mesh mesh;
  auto sourcePoint = mesh.add_property_map<Vertex, std::int64_t>("v:source", -1).first;
  auto sourceFace = mesh.add_property_map<Face, std::int64_t>("f:source", -1).first;
  auto patch = mesh.add_property_map<Face, int>("f:patch", 0).first;
  std::vector<Vertex> vertex(input.points.size());
  for (std::int64_t i = 0; i < nPoints; ++i)
  {
    const auto& p = input.points[i];
    vertex[i] = mesh.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
    sourcePoint[vertex[i]] = i;
  }
  std::vector<Face> remeshed;
  for (std::size_t t = 0; t < input.triangles.size(); ++t)
  {
    const auto& tri = input.triangles[t];
    for (const auto id : tri)
    {
      if (id < 0 || id >= nPoints)
      {
        throw MeshingError("triangle " + std::to_string(t) + " refers to a point that does not exist");
      }
    }
    const Face f = mesh.add_face(vertex[tri[0]], vertex[tri[1]], vertex[tri[2]]);
    if (f == Mesh::null_face())
    {
      throw MeshingError("triangle " + std::to_string(t) +
        " makes the surface non-manifold or inconsistently oriented: remeshing needs a manifold, oriented surface");
    }
    sourceFace[f] = static_cast<std::int64_t>(t);
    patch[f] = input.faceIds.empty() ? 0 : input.faceIds[t];
    if (region[t])
    {
      remeshed.push_back(f);
    }
  }

  // Constrained: the region's border, face-id borders and the surface's border. Their vertices are
  // fixed too, so nothing outside the region moves.
  auto constrainedEdge = mesh.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
  auto constrainedVertex = mesh.add_property_map<Vertex, bool>("v:constrained", false).first;
  double longestConstraint = 0.0;
  for (const auto e : mesh.edges())
  {
    const auto h = mesh.halfedge(e);
    const Face a = mesh.face(h), b = mesh.face(mesh.opposite(h));
    const bool border = a == Mesh::null_face() || b == Mesh::null_face();
    const bool inA = !border && region[sourceFace[a]], inB = !border && region[sourceFace[b]];
    if (border || inA != inB || patch[a] != patch[b])
    {
      constrainedEdge[e] = true;
      constrainedVertex[mesh.source(h)] = constrainedVertex[mesh.target(h)] = true;
      if (inA || inB || (border && ((a != Mesh::null_face() && region[sourceFace[a]]) ||
                                     (b != Mesh::null_face() && region[sourceFace[b]]))))
      {
        longestConstraint = std::max(longestConstraint, std::sqrt(CGAL::to_double(
          CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))))));
      }
    }
  }
  for (const auto v : mesh.vertices())
  {
    // Vertices outside the region stay; CGAL only touches the region's faces, this makes it explicit.
    bool outside = false;
    for (const auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
    {
      outside = outside || (f != Mesh::null_face() && !region[sourceFace[f]]);
    }
    constrainedVertex[v] = constrainedVertex[v] || outside;
  }
  if (longestConstraint > 2.0 * targetEdgeLength)
  {
    // CGAL's warning: protected edges longer than twice the target may make remeshing cascade.
    throw MeshingError("the region's border has edges of length " + std::to_string(longestConstraint) +
      ", more than twice the target edge length " + std::to_string(targetEdgeLength) + ": raise the target");
  }

  if (!remeshed.empty())
  {
    PMP::isotropic_remeshing(remeshed, targetEdgeLength, mesh,
      CGAL::parameters::number_of_iterations(static_cast<unsigned int>(iterations))
        .edge_is_constrained_map(constrainedEdge)
        .vertex_is_constrained_map(constrainedVertex)
        .protect_constraints(true)
        .face_patch_map(patch));
  }
  mesh.collect_garbage();

  // Kept points in input order, then the new ones; kept triangles in input order, then new ones.
  RemeshedSurface out;
  std::vector<std::int64_t> index(mesh.number_of_vertices(), -1);
  std::vector<std::pair<std::int64_t, Vertex>> kept;
  std::vector<Vertex> added;
  for (const auto v : mesh.vertices())
  {
    if (sourcePoint[v] >= 0)
    {
      kept.push_back({ sourcePoint[v], v });
    }
    else
    {
      added.push_back(v);
    }
  }
  std::sort(kept.begin(), kept.end());
  auto emit = [&](Vertex v, std::int64_t source) {
    const auto& p = mesh.point(v);
    index[v.idx()] = static_cast<std::int64_t>(out.surface.points.size());
    out.surface.points.push_back({ p.x(), p.y(), p.z() });
    out.sourcePoint.push_back(source);
  };
  for (const auto& [source, v] : kept)
  {
    emit(v, source);
  }
  for (const auto v : added)
  {
    emit(v, -1);
  }
  std::vector<std::pair<std::int64_t, Face>> keptFaces;
  std::vector<Face> addedFaces;
  for (const auto f : mesh.faces())
  {
    // A face CGAL did not touch keeps its source; a new one has none (splits copy the property).
    const std::int64_t source = sourceFace[f];
    if (source >= 0 && !region[source])
    {
      keptFaces.push_back({ source, f });
    }
    else
    {
      addedFaces.push_back(f);
    }
  }
  std::sort(keptFaces.begin(), keptFaces.end());
  auto emitFace = [&](Face f, std::int64_t source) {
    Triangle tri;
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      tri[k++] = index[v.idx()];
    }
    out.surface.triangles.push_back(tri);
    out.surface.faceIds.push_back(patch[f]);
    out.sourceTriangle.push_back(source);
  };
  for (const auto& [source, f] : keptFaces)
  {
    emitFace(f, source);
  }
  for (const auto f : addedFaces)
  {
    emitFace(f, -1);
  }
  if (input.faceIds.empty())
  {
    out.surface.faceIds.clear();
  }
  return out;
}
}
}
