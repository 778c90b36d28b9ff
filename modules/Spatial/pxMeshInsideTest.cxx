// SPDX-License-Identifier: GPL-3.0-or-later
// The one CGAL translation unit of Parallax::Spatial.
#include "pxMeshInsideTest.h"

#include "pxError.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <sstream>
#include <unordered_map>

namespace parallax
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

struct PointKey
{
  std::array<std::uint64_t, 3> Bits;
  bool operator==(const PointKey& o) const { return this->Bits == o.Bits; }
};

struct PointKeyHash
{
  std::size_t operator()(const PointKey& k) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint64_t b : k.Bits)
    {
      h ^= b + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h);
  }
};

PointKey keyOf(const double* p)
{
  PointKey key{};
  for (int i = 0; i < 3; ++i)
  {
    double v = p[i] == 0.0 ? 0.0 : p[i]; // -0 and +0 are the same point
    std::memcpy(&key.Bits[static_cast<std::size_t>(i)], &v, sizeof(double));
  }
  return key;
}

std::string pointText(const std::vector<double>& pts, std::int64_t i)
{
  std::ostringstream s;
  const auto k = static_cast<std::size_t>(i) * 3;
  s << "(" << pts[k] << ", " << pts[k + 1] << ", " << pts[k + 2] << ")";
  return s.str();
}
} // namespace

TriangleMesh mergeCoincidentPoints(const TriangleMesh& mesh)
{
  TriangleMesh out;
  std::unordered_map<PointKey, std::int64_t, PointKeyHash> index;
  index.reserve(mesh.numberOfPoints());
  std::vector<std::int64_t> map(mesh.numberOfPoints());
  for (std::size_t i = 0; i < mesh.numberOfPoints(); ++i)
  {
    const double* p = &mesh.Points[3 * i];
    auto inserted = index.emplace(keyOf(p), static_cast<std::int64_t>(out.numberOfPoints()));
    if (inserted.second)
    {
      out.Points.insert(out.Points.end(), p, p + 3);
    }
    map[i] = inserted.first->second;
  }
  out.Triangles.reserve(mesh.Triangles.size());
  for (std::size_t t = 0; t < mesh.numberOfTriangles(); ++t)
  {
    const std::int64_t a = map[static_cast<std::size_t>(mesh.Triangles[3 * t])];
    const std::int64_t b = map[static_cast<std::size_t>(mesh.Triangles[3 * t + 1])];
    const std::int64_t c = map[static_cast<std::size_t>(mesh.Triangles[3 * t + 2])];
    if (a != b && b != c && a != c)
    {
      out.Triangles.insert(out.Triangles.end(), { a, b, c });
    }
  }
  return out;
}

std::string closedSurfaceProblem(const TriangleMesh& mesh)
{
  if (mesh.numberOfTriangles() == 0)
  {
    return "the surface has no triangles";
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  edges.reserve(mesh.Triangles.size());
  for (std::size_t t = 0; t < mesh.numberOfTriangles(); ++t)
  {
    for (int e = 0; e < 3; ++e)
    {
      std::int64_t a = mesh.Triangles[3 * t + static_cast<std::size_t>(e)];
      std::int64_t b = mesh.Triangles[3 * t + static_cast<std::size_t>((e + 1) % 3)];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  std::size_t boundary = 0;
  std::size_t nonManifold = 0;
  std::pair<std::int64_t, std::int64_t> firstBoundary{ -1, -1 };
  std::pair<std::int64_t, std::int64_t> firstNonManifold{ -1, -1 };
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    const std::size_t uses = j - i;
    if (uses == 1)
    {
      if (boundary++ == 0)
      {
        firstBoundary = edges[i];
      }
    }
    else if (uses > 2)
    {
      if (nonManifold++ == 0)
      {
        firstNonManifold = edges[i];
      }
    }
    i = j;
  }
  std::ostringstream s;
  if (boundary > 0)
  {
    s << "the surface is not closed: " << boundary << " boundary edge" << (boundary == 1 ? "" : "s")
      << " (one from " << pointText(mesh.Points, firstBoundary.first) << " to "
      << pointText(mesh.Points, firstBoundary.second) << ")";
    return s.str();
  }
  if (nonManifold > 0)
  {
    s << "the surface is not a 2-manifold: " << nonManifold << " edge"
      << (nonManifold == 1 ? " is" : "s are") << " shared by more than two triangles (one from "
      << pointText(mesh.Points, firstNonManifold.first) << " to "
      << pointText(mesh.Points, firstNonManifold.second) << ")";
    return s.str();
  }
  return "";
}

struct MeshInsideTest::Impl
{
  Mesh Surface;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> Side;
};

MeshInsideTest::MeshInsideTest(const TriangleMesh& mesh, const std::string& subject)
  : P(new Impl)
{
  const std::string problem = closedSurfaceProblem(mesh);
  if (!problem.empty())
  {
    throw Error(subject, problem);
  }
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(mesh.numberOfPoints());
  for (std::size_t i = 0; i < mesh.numberOfPoints(); ++i)
  {
    vertices.push_back(this->P->Surface.add_vertex(
      Point(mesh.Points[3 * i], mesh.Points[3 * i + 1], mesh.Points[3 * i + 2])));
  }
  for (std::size_t t = 0; t < mesh.numberOfTriangles(); ++t)
  {
    const auto f =
      this->P->Surface.add_face(vertices[static_cast<std::size_t>(mesh.Triangles[3 * t])],
        vertices[static_cast<std::size_t>(mesh.Triangles[3 * t + 1])],
        vertices[static_cast<std::size_t>(mesh.Triangles[3 * t + 2])]);
    if (f == Mesh::null_face())
    {
      throw Error(subject,
        "the surface is not an oriented 2-manifold: triangle " + std::to_string(t) +
          " cannot be joined to its neighbours (inconsistent orientation or a non-manifold "
          "vertex)");
    }
  }
  this->P->Side = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, Kernel>>(this->P->Surface);
}

MeshInsideTest::~MeshInsideTest() = default;

MeshInsideTest::Side MeshInsideTest::side(const double point[3]) const
{
  const CGAL::Bounded_side s = (*this->P->Side)(Point(point[0], point[1], point[2]));
  if (s == CGAL::ON_BOUNDED_SIDE)
  {
    return Side::Inside;
  }
  if (s == CGAL::ON_UNBOUNDED_SIDE)
  {
    return Side::Outside;
  }
  return Side::Boundary;
}
} // namespace parallax
