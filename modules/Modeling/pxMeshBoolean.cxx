// SPDX-License-Identifier: GPL-3.0-or-later
// The one CGAL translation unit of Parallax::Modeling: conversion between vtkPolyData and
// CGAL::Surface_mesh, the checks of the inputs and the corefinement.
#include "pxMeshBoolean.h"

#include "pxError.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstring>
#include <functional>
#include <future>
#include <iterator>
#include <list>
#include <mutex>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace parallax
{
namespace
{
// Exact predicates everywhere; the corefinement's new points are exact constructions by
// default (EPECK, lazy exact), or doubles (EPICK) in the fast mode.
using FastMesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
using ExactMesh = CGAL::Surface_mesh<CGAL::Exact_predicates_exact_constructions_kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct PositionHash
{
  size_t operator()(const std::array<double, 3>& p) const noexcept
  {
    size_t h = 1469598103934665603ull;
    for (double c : p)
    {
      c = c == 0.0 ? 0.0 : c; // -0 and +0 are the same position
      unsigned long long bits = 0;
      std::memcpy(&bits, &c, sizeof bits);
      h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return h;
  }
};

std::string plural(size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/** vtkPolyData polygons -> Surface_mesh (points merged by exact position, fan-triangulated). */
template<class Mesh>
Mesh toSurfaceMesh(vtkPolyData* polyData, const std::string& name)
{
  if (!polyData || !polyData->GetPoints() || !polyData->GetPolys() ||
      polyData->GetNumberOfPolys() == 0)
  {
    throw Error(name, "mesh has no polygons (a closed surface mesh is needed)");
  }
  Mesh mesh;
  const vtkIdType n = polyData->GetNumberOfPoints();
  using Size = typename Mesh::size_type;
  mesh.reserve(static_cast<Size>(n), static_cast<Size>(3 * n), static_cast<Size>(2 * n));
  using Vertex = typename Mesh::Vertex_index;
  std::unordered_map<std::array<double, 3>, Vertex, PositionHash> byPosition;
  byPosition.reserve(static_cast<size_t>(n));
  std::vector<Vertex> vertexOf(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    std::array<double, 3> p;
    polyData->GetPoint(i, p.data());
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw Error(name, "point " + std::to_string(i) + " has a non-finite coordinate");
    }
    auto found = byPosition.find(p);
    if (found == byPosition.end())
    {
      found = byPosition.emplace(p, mesh.add_vertex(typename Mesh::Point(p[0], p[1], p[2]))).first;
    }
    vertexOf[static_cast<size_t>(i)] = found->second;
  }

  vtkIdType cellIndex = 0;
  size_t dropped = 0;
  auto iter = vtk::TakeSmartPointer(polyData->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cellIndex)
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    iter->GetCurrentCell(size, ids);
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      const Vertex a = vertexOf[static_cast<size_t>(ids[0])];
      const Vertex b = vertexOf[static_cast<size_t>(ids[k])];
      const Vertex c = vertexOf[static_cast<size_t>(ids[k + 1])];
      if (a == b || b == c || a == c)
      {
        ++dropped; // repeated corner after merging: a zero-area sliver of a polygon strip
        continue;
      }
      if (mesh.add_face(a, b, c) == Mesh::null_face())
      {
        throw Error(name,
          "mesh is not a consistently oriented 2-manifold (polygon " + std::to_string(cellIndex) +
            " would give an edge more than two triangles or flip the orientation)");
      }
    }
  }
  (void)dropped;
  if (mesh.number_of_faces() == 0)
  {
    throw Error(name, "mesh has no triangles");
  }
  // Vertices used by no triangle (e.g. the centre point of some sources) are dropped.
  std::vector<Vertex> isolated;
  for (Vertex v : mesh.vertices())
  {
    if (mesh.is_isolated(v))
    {
      isolated.push_back(v);
    }
  }
  for (Vertex v : isolated)
  {
    mesh.remove_vertex(v);
  }
  if (!isolated.empty())
  {
    mesh.collect_garbage();
  }
  return mesh;
}

template<class Mesh>
vtkSmartPointer<vtkPolyData> toPolyData(Mesh& mesh)
{
  if (mesh.has_garbage())
  {
    mesh.collect_garbage();
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.number_of_vertices()));
  auto* raw = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
  for (auto v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    double* out = raw + 3 * static_cast<size_t>(v.idx());
    out[0] = CGAL::to_double(p.x());
    out[1] = CGAL::to_double(p.y());
    out[2] = CGAL::to_double(p.z());
  }
  const auto faces = static_cast<vtkIdType>(mesh.number_of_faces());
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(faces + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * faces);
  vtkIdType f = 0;
  for (auto face : mesh.faces())
  {
    offsets->SetValue(f, 3 * f);
    vtkIdType k = 3 * f;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(face), mesh))
    {
      connectivity->SetValue(k++, static_cast<vtkIdType>(v.idx()));
    }
    ++f;
  }
  offsets->SetValue(faces, 3 * faces);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  result->SetPolys(polys);
  return result;
}

template<class Mesh>
size_t countBorderEdges(const Mesh& mesh)
{
  size_t n = 0;
  for (auto h : mesh.halfedges())
  {
    n += mesh.is_border(h) ? 1 : 0;
  }
  return n;
}

template<class Mesh>
size_t countDegenerate(const Mesh& mesh)
{
  size_t n = 0;
  for (auto f : mesh.faces())
  {
    n += PMP::is_degenerate_triangle_face(f, mesh) ? 1 : 0;
  }
  return n;
}

/** Validates one converted input; reorients it outward. Returns the seconds of the checks. */
/**
 * Remove zero-area triangles (collapsing their short edges, flipping the long edge of caps);
 * returns how many there were. Throws when CGAL cannot remove them all.
 */
size_t repairDegenerate(FastMesh& mesh, const std::string& name)
{
  const size_t degenerate = countDegenerate(mesh);
  if (degenerate == 0)
  {
    return 0;
  }
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  const size_t left = countDegenerate(mesh);
  if (left > 0)
  {
    throw Error(name,
      "mesh has " +
        plural(left, "degenerate (zero-area) triangle", "degenerate (zero-area) triangles") +
        " that could not be removed");
  }
  return degenerate;
}

/** "" or "mesh self-intersects: N pairs of intersecting triangles" (whole-mesh test). */
template<class Mesh>
std::string selfIntersectionProblem(const Mesh& mesh)
{
  if (!PMP::does_self_intersect(mesh))
  {
    return std::string();
  }
  std::vector<std::pair<typename Mesh::Face_index, typename Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  return "mesh self-intersects: " +
         plural(pairs.size(), "pair of intersecting triangles", "pairs of intersecting triangles");
}

template<class Mesh>
bool validateSolid(Mesh& mesh,
  const std::string& name,
  bool checkSelfIntersections,
  size_t& repaired)
{
  const size_t border = countBorderEdges(mesh);
  if (border > 0)
  {
    throw Error(name,
      "mesh is not closed: " + plural(border, "boundary edge", "boundary edges") +
        " (CSG needs a watertight surface)");
  }
  repaired += repairDegenerate(mesh, name);
  if (countBorderEdges(mesh) > 0)
  {
    throw Error(name, "mesh is not closed after removing its degenerate triangles");
  }
  if (checkSelfIntersections)
  {
    const std::string problem = selfIntersectionProblem(mesh);
    if (!problem.empty())
    {
      throw Error(name, problem);
    }
  }
  if (!PMP::is_outward_oriented(mesh))
  {
    PMP::reverse_face_orientations(mesh);
    return true;
  }
  return false;
}

/** The same mesh with its points rounded to doubles; vertex and face order kept. */
FastMesh toFast(ExactMesh& exact)
{
  if (exact.has_garbage())
  {
    exact.collect_garbage();
  }
  FastMesh fast;
  fast.reserve(exact.number_of_vertices(), exact.number_of_edges(), exact.number_of_faces());
  for (auto v : exact.vertices())
  {
    const auto& p = exact.point(v);
    fast.add_vertex(
      FastMesh::Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
  }
  for (auto f : exact.faces())
  {
    std::array<FastMesh::Vertex_index, 3> corners;
    size_t k = 0;
    for (auto v : CGAL::vertices_around_face(exact.halfedge(f), exact))
    {
      corners[k++] = FastMesh::Vertex_index(static_cast<FastMesh::size_type>(v.idx()));
    }
    fast.add_face(corners[0], corners[1], corners[2]);
  }
  return fast;
}

/** The same mesh with exact (Epeck) points; vertex and face order kept. */
ExactMesh toExact(const FastMesh& fast)
{
  ExactMesh exact;
  exact.reserve(fast.number_of_vertices(), fast.number_of_edges(), fast.number_of_faces());
  for (auto v : fast.vertices())
  {
    const auto& p = fast.point(v);
    exact.add_vertex(ExactMesh::Point(p.x(), p.y(), p.z()));
  }
  for (auto f : fast.faces())
  {
    std::array<ExactMesh::Vertex_index, 3> corners;
    size_t k = 0;
    for (auto v : CGAL::vertices_around_face(fast.halfedge(f), fast))
    {
      corners[k++] = ExactMesh::Vertex_index(static_cast<ExactMesh::size_type>(v.idx()));
    }
    exact.add_face(corners[0], corners[1], corners[2]);
  }
  return exact;
}
} // namespace

BooleanOperation parseBooleanOperation(const std::string& name)
{
  std::string n = name;
  std::transform(n.begin(),
    n.end(),
    n.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (n == "union")
  {
    return BooleanOperation::Union;
  }
  if (n == "intersection")
  {
    return BooleanOperation::Intersection;
  }
  if (n == "difference" || n == "minus")
  {
    return BooleanOperation::Difference;
  }
  throw Error(name, "unknown CSG operation (expected union, intersection or difference)");
}

const char* booleanOperationName(BooleanOperation operation)
{
  switch (operation)
  {
    case BooleanOperation::Union:
      return "union";
    case BooleanOperation::Intersection:
      return "intersection";
    case BooleanOperation::Difference:
      return "difference";
  }
  return "union";
}

SolidCheck checkSolid(vtkPolyData* polyData, const std::string& name, bool checkSelfIntersections)
{
  FastMesh mesh = toSurfaceMesh<FastMesh>(polyData, name);
  SolidCheck check;
  check.Triangles = static_cast<vtkIdType>(mesh.number_of_faces());
  check.BoundaryEdges = static_cast<vtkIdType>(countBorderEdges(mesh));
  check.Closed = check.BoundaryEdges == 0;
  if (checkSelfIntersections)
  {
    check.SelfIntersectionsChecked = true;
    check.SelfIntersecting = PMP::does_self_intersect(mesh);
  }
  if (check.Closed)
  {
    check.Volume = PMP::volume(mesh);
  }
  return check;
}

namespace
{
/**
 * Inputs that were converted and validated before, by content (the points' and polygons' raw
 * bytes, compared in full on a hit, so a changed mesh is never taken for a cached one). A hit
 * skips the conversion and the checks: CSG trees and the GUI evaluate the same leaves again
 * and again. At most kCacheEntries meshes and kCacheFaces triangles are kept (least recently
 * used first out).
 */
struct CachedSolid
{
  std::vector<unsigned char> Key;
  FastMesh Mesh;
  size_t Repaired = 0;
  bool SelfIntersectionsChecked = false;
};
constexpr size_t kCacheEntries = 8;
constexpr size_t kCacheFaces = 4000000;
std::mutex cacheMutex;
std::list<CachedSolid>& solidCache()
{
  static std::list<CachedSolid> cache;
  return cache;
}

void appendBytes(std::vector<unsigned char>& key, vtkDataArray* array)
{
  const int type = array ? array->GetDataType() : 0;
  const auto count = static_cast<unsigned long long>(array ? array->GetNumberOfValues() : 0);
  const auto* tag = reinterpret_cast<const unsigned char*>(&type);
  key.insert(key.end(), tag, tag + sizeof type);
  const auto* n = reinterpret_cast<const unsigned char*>(&count);
  key.insert(key.end(), n, n + sizeof count);
  if (array && count > 0)
  {
    const auto* bytes = static_cast<const unsigned char*>(array->GetVoidPointer(0));
    key.insert(key.end(), bytes, bytes + count * static_cast<size_t>(array->GetDataTypeSize()));
  }
}

std::vector<unsigned char> contentKey(vtkPolyData* mesh)
{
  std::vector<unsigned char> key;
  if (!mesh || !mesh->GetPoints() || !mesh->GetPolys())
  {
    return key;
  }
  appendBytes(key, mesh->GetPoints()->GetData());
  appendBytes(key, mesh->GetPolys()->GetOffsetsArray());
  appendBytes(key, mesh->GetPolys()->GetConnectivityArray());
  return key;
}

void rememberSolid(std::vector<unsigned char> key,
  const FastMesh& mesh,
  size_t repaired,
  bool selfIntersectionsChecked)
{
  if (key.empty() || mesh.number_of_faces() > kCacheFaces)
  {
    return;
  }
  std::lock_guard<std::mutex> lock(cacheMutex);
  auto& cache = solidCache();
  cache.push_front({ std::move(key), mesh, repaired, selfIntersectionsChecked });
  size_t faces = 0;
  size_t kept = 0;
  for (auto it = cache.begin(); it != cache.end();)
  {
    faces += it->Mesh.number_of_faces();
    if (++kept > kCacheEntries || faces > kCacheFaces)
    {
      it = cache.erase(it);
    }
    else
    {
      ++it;
    }
  }
}

/** One input, converted, checked closed and free of degenerate triangles, oriented outward. */
struct PreparedSolid
{
  FastMesh Mesh;
  std::vector<unsigned char> Key; ///< content key for the cache (empty: not cached)
  size_t Repaired = 0;
  bool Hit = false;
  /** The whole-mesh self-intersection test is still to do (it runs beside the corefinement). */
  bool NeedsSelfIntersectionTest = false;
};

/** The converted, validated, outward-oriented mesh, from the cache when it was seen before. */
PreparedSolid preparedSolid(vtkPolyData* polyData,
  const std::string& name,
  const BooleanOptions& options)
{
  PreparedSolid solid;
  if (options.CacheInputs)
  {
    solid.Key = contentKey(polyData);
    std::lock_guard<std::mutex> lock(cacheMutex);
    auto& cache = solidCache();
    for (auto it = cache.begin(); it != cache.end(); ++it)
    {
      if ((it->SelfIntersectionsChecked || !options.CheckSelfIntersections) && it->Key == solid.Key)
      {
        cache.splice(cache.begin(), cache, it); // most recently used first
        solid.Repaired = cache.front().Repaired;
        solid.Hit = true;
        solid.Mesh = cache.front().Mesh;
        return solid;
      }
    }
  }
  solid.Mesh = toSurfaceMesh<FastMesh>(polyData, name);
  validateSolid(solid.Mesh, name, false, solid.Repaired);
  solid.NeedsSelfIntersectionTest = options.CheckSelfIntersections;
  if (!solid.NeedsSelfIntersectionTest && options.CacheInputs)
  {
    rememberSolid(solid.Key, solid.Mesh, solid.Repaired, false);
  }
  return solid;
}

template<class Mesh>
BooleanResult run(vtkPolyData* first,
  vtkPolyData* secondMesh,
  BooleanOperation operation,
  const BooleanOptions& options,
  const std::string& nameFirst,
  const std::string& nameSecond)
{
  BooleanResult result;
  auto start = Clock::now();
  // The second input is converted and checked on a second thread while the first is done
  // here (independent meshes; CGAL's filtered predicates keep their rounding mode per thread).
  // The checks use exact predicates on the input doubles: the same answers in both kernels.
  auto secondJob =
    std::async(std::launch::async, [&] { return preparedSolid(secondMesh, nameSecond, options); });
  PreparedSolid pa;
  try
  {
    pa = preparedSolid(first, nameFirst, options);
  }
  catch (...)
  {
    secondJob.wait(); // never leave the thread running on our stack's references
    throw;
  }
  PreparedSolid pb = secondJob.get(); // rethrows the second input's error
  result.CachedInputs = (pa.Hit ? 1 : 0) + (pb.Hit ? 1 : 0);
  result.RepairedInputTriangles = static_cast<vtkIdType>(pa.Repaired + pb.Repaired);
  result.CheckSeconds = secondsSince(start);

  // The whole-mesh self-intersection tests (CGAL's does_self_intersect, about as long as a
  // third of the corefinement) run on a second thread beside the conversion and the
  // corefinement, on meshes the corefinement does not touch; their verdict is waited for
  // before anything is returned, so a self-intersecting input is still an error.
  const bool testA = pa.NeedsSelfIntersectionTest;
  const bool testB = pb.NeedsSelfIntersectionTest;
  FastMesh copyA, copyB; // the corefinement of FastMesh modifies its inputs in place
  if constexpr (std::is_same_v<Mesh, FastMesh>)
  {
    if (testA)
    {
      copyA = pa.Mesh;
    }
    if (testB)
    {
      copyB = pb.Mesh;
    }
  }
  const FastMesh& checkA = std::is_same_v<Mesh, FastMesh> ? copyA : pa.Mesh;
  const FastMesh& checkB = std::is_same_v<Mesh, FastMesh> ? copyB : pb.Mesh;
  auto selfTest = std::async(testA || testB ? std::launch::async : std::launch::deferred,
    [&]
    {
      std::pair<std::string, std::string> problems;
      if (testA)
      {
        problems.first = selfIntersectionProblem(checkA);
      }
      if (testB && problems.first.empty())
      {
        problems.second = selfIntersectionProblem(checkB);
      }
      return problems;
    });
  // Throws the self-intersection error if there is one (after the test has finished).
  auto finishSelfTest = [&]
  {
    const auto problems = selfTest.get();
    if (!problems.first.empty())
    {
      throw Error(nameFirst, problems.first);
    }
    if (!problems.second.empty())
    {
      throw Error(nameSecond, problems.second);
    }
    if (options.CacheInputs)
    {
      if (testA)
      {
        rememberSolid(std::move(pa.Key), checkA, pa.Repaired, true);
      }
      if (testB)
      {
        rememberSolid(std::move(pb.Key), checkB, pb.Repaired, true);
      }
    }
  };

  start = Clock::now();
  Mesh a, b;
  Mesh out;
  bool ok = false;
  try
  {
    if constexpr (std::is_same_v<Mesh, FastMesh>)
    {
      a = std::move(pa.Mesh);
      b = std::move(pb.Mesh);
    }
    else
    {
      a = toExact(pa.Mesh);
      b = toExact(pb.Mesh);
    }
    result.ConvertSeconds += secondsSince(start);

    start = Clock::now();
    const auto np = CGAL::parameters::throw_on_self_intersection(true);
    switch (operation)
    {
      case BooleanOperation::Union:
        ok = PMP::corefine_and_compute_union(a, b, out, np, np);
        break;
      case BooleanOperation::Intersection:
        ok = PMP::corefine_and_compute_intersection(a, b, out, np, np);
        break;
      case BooleanOperation::Difference:
        ok = PMP::corefine_and_compute_difference(a, b, out, np, np);
        break;
    }
    result.CorefineSeconds = secondsSince(start);
  }
  catch (const PMP::Corefinement::Self_intersection_exception&)
  {
    finishSelfTest(); // the whole-mesh message names the input and counts the pairs
    throw Error(nameFirst + " " + booleanOperationName(operation) + " " + nameSecond,
      "an input mesh self-intersects where the two meshes meet");
  }
  catch (...)
  {
    if (selfTest.valid())
    {
      selfTest.wait();
    }
    throw;
  }
  start = Clock::now();
  finishSelfTest();
  result.CheckSeconds += secondsSince(start); // only the wait beyond the corefinement
  if (!ok)
  {
    throw Error(nameFirst + " " + booleanOperationName(operation) + " " + nameSecond,
      "the result would not be a 2-manifold (the inputs touch along an edge or a vertex "
      "only); move one input slightly");
  }

  start = Clock::now();
  // Round to doubles keeping the connectivity; an edge shorter than the rounding collapses to
  // a zero-area triangle, which is removed again.
  FastMesh rounded;
  if constexpr (std::is_same_v<Mesh, FastMesh>)
  {
    rounded = std::move(out);
  }
  else
  {
    rounded = toFast(out);
  }
  if (countDegenerate(rounded) > 0)
  {
    result.RepairedResultTriangles = static_cast<vtkIdType>(countDegenerate(rounded));
    PMP::remove_degenerate_faces(rounded);
    rounded.collect_garbage();
  }
  result.Triangles = static_cast<vtkIdType>(rounded.number_of_faces());
  result.Closed = CGAL::is_closed(rounded);
  result.Volume = rounded.number_of_faces() > 0 ? PMP::volume(rounded) : 0.0;
  result.Mesh = toPolyData(rounded);
  if (options.CheckResult)
  {
    // On the rounded double result, the one that is handed on.
    result.ResultChecked = true;
    result.SelfIntersecting =
      result.Triangles > 0 &&
      PMP::does_self_intersect(toSurfaceMesh<FastMesh>(result.Mesh, "result"));
  }
  result.OutputSeconds = secondsSince(start);
  return result;
}
} // namespace

void clearBooleanInputCache()
{
  std::lock_guard<std::mutex> lock(cacheMutex);
  solidCache().clear();
}

BooleanResult booleanOperation(vtkPolyData* first,
  vtkPolyData* second,
  BooleanOperation operation,
  const BooleanOptions& options,
  const std::string& nameFirst,
  const std::string& nameSecond)
{
  return options.ExactConstructions
           ? run<ExactMesh>(first, second, operation, options, nameFirst, nameSecond)
           : run<FastMesh>(first, second, operation, options, nameFirst, nameSecond);
}
} // namespace parallax
