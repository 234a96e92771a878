#include "SelfIntersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <utility>

namespace vesselmorph
{
namespace meshing
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
}

SelfIntersectionReport findSelfIntersections(const std::vector<Point>& points, const std::vector<Triangle>& triangles)
{
  SelfIntersectionReport report;
  report.intersecting.assign(triangles.size(), 0);

  std::vector<Kernel::Point_3> soupPoints;
  soupPoints.reserve(points.size());
  for (const auto& p : points)
  {
    soupPoints.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<std::size_t> source; // input triangle of each polygon
  polygons.reserve(triangles.size());
  source.reserve(triangles.size());
  const auto n = static_cast<std::int64_t>(points.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    for (const auto id : tri)
    {
      if (id < 0 || id >= n)
      {
        throw MeshingError("triangle " + std::to_string(t) + " refers to a point that does not exist");
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0])
    {
      continue;
    }
    polygons.push_back({ static_cast<std::size_t>(tri[0]), static_cast<std::size_t>(tri[1]),
      static_cast<std::size_t>(tri[2]) });
    source.push_back(t);
  }
  if (polygons.empty())
  {
    return report;
  }
  // A halfedge mesh needs manifold, consistently oriented faces; reorient (and split
  // non-manifold vertices) only when the soup is not already one. Polygon order is kept.
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
  {
    PMP::orient_polygon_soup(soupPoints, polygons);
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soupPoints, polygons, mesh);
  if (mesh.number_of_faces() != polygons.size())
  {
    throw MeshingError("the surface could not be turned into a halfedge mesh for the self-intersection test");
  }

  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  report.intersectingPairs = static_cast<std::int64_t>(pairs.size());
  for (const auto& [a, b] : pairs)
  {
    report.intersecting[source[static_cast<std::size_t>(a.idx())]] = 1;
    report.intersecting[source[static_cast<std::size_t>(b.idx())]] = 1;
  }
  return report;
}
}
}
