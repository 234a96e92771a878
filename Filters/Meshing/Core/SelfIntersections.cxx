#include "SelfIntersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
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

/**
 * Do two triangles that share vertices (by index) intersect beyond what they share? The test of
 * CGAL's self_intersections for neighbours, on the original indices: after a non-manifold vertex
 * or edge is split for the halfedge mesh, CGAL sees neighbours there as strangers and reports
 * their contact.
 */
bool neighboursIntersect(const std::vector<Kernel::Point_3>& p, const Triangle& f, const Triangle& g)
{
  int shared = 0;
  for (const auto a : f)
  {
    shared += std::count(g.begin(), g.end(), a) > 0;
  }
  if (shared == 3)
  {
    return true; // the same triangle twice
  }
  const Kernel kernel;
  if (shared == 2)
  {
    // Shared edge (a, b): they overlap only when coplanar with the third vertices on the same side.
    int k = 0;
    while (std::count(g.begin(), g.end(), f[k]) > 0)
    {
      ++k;
    }
    const auto r = f[k], a = f[(k + 1) % 3], b = f[(k + 2) % 3];
    std::int64_t s = g[0];
    for (const auto v : g)
    {
      if (v != a && v != b)
      {
        s = v;
      }
    }
    return CGAL::coplanar(p[a], p[b], p[r], p[s]) && CGAL::coplanar_orientation(p[a], p[b], p[r], p[s]) == CGAL::POSITIVE;
  }
  // Shared vertex: they intersect when the edge of one opposite the vertex meets the other.
  int i = 0, j = 0;
  while (std::count(g.begin(), g.end(), f[i]) == 0)
  {
    ++i;
  }
  while (g[j] != f[i])
  {
    ++j;
  }
  const Kernel::Triangle_3 tf(p[f[0]], p[f[1]], p[f[2]]), tg(p[g[0]], p[g[1]], p[g[2]]);
  const Kernel::Segment_3 sf(p[f[(i + 1) % 3]], p[f[(i + 2) % 3]]), sg(p[g[(j + 1) % 3]], p[g[(j + 2) % 3]]);
  const auto doIntersect = kernel.do_intersect_3_object();
  return doIntersect(tf, sg) || doIntersect(tg, sf);
}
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
  const bool split = !PMP::is_polygon_soup_a_polygon_mesh(polygons);
  if (split)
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
  for (const auto& [a, b] : pairs)
  {
    const std::size_t ta = source[static_cast<std::size_t>(a.idx())];
    const std::size_t tb = source[static_cast<std::size_t>(b.idx())];
    const Triangle &f = triangles[ta], &g = triangles[tb];
    const bool neighbours = std::any_of(f.begin(), f.end(), [&](std::int64_t v) {
      return std::count(g.begin(), g.end(), v) > 0;
    });
    // Split neighbours were tested as strangers: test them again as neighbours.
    if (split && neighbours && !neighboursIntersect(soupPoints, f, g))
    {
      continue;
    }
    report.intersectingPairs++;
    report.intersecting[ta] = 1;
    report.intersecting[tb] = 1;
  }
  return report;
}
}
}
