// SPDX-License-Identifier: GPL-3.0-or-later
// The one CGAL translation unit of Parallax::Modeling: conversion between vtkPolyData and
// CGAL::Surface_mesh, the checks of the inputs and the corefinement.
//
// Two implementations of the conversions and of the whole-mesh self-intersection test give the
// same answers. The direct one (default) reads the VTK arrays once, merges points in an open
// addressing table, writes the Surface_mesh connectivity straight from halfedge arrays, copies
// meshes between kernels index by index and finds candidate triangle pairs for the
// self-intersection test in a bounding-volume hierarchy, deciding each pair with CGAL's exact
// predicates, except the pairs of neighbours inside an umbrella certified to project one to one.
// CGAL's generic one (Surface_mesh::add_face, does_self_intersect; selected by
// BooleanOptions::ReferenceImplementation) is kept for the tests and benchmarks, and it is the
// fallback for every mesh the direct builder does not take (open, non-manifold, ...), so the
// error messages are the same.
#include "pxMeshBoolean.h"

#include "pxError.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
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
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <functional>
#include <future>
#include <iterator>
#include <limits>
#include <list>
#include <mutex>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace parallax
{
namespace
{
// Exact predicates everywhere; the corefinement's new points are exact constructions by
// default (EPECK, lazy exact), or doubles (EPICK) in the fast mode.
using FastKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FastMesh = CGAL::Surface_mesh<FastKernel::Point_3>;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
using VertexIndex = CGAL::SM_Vertex_index;
using HalfedgeIndex = CGAL::SM_Halfedge_index;
using FaceIndex = CGAL::SM_Face_index;
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

/** CPU time of the calling thread (robust against other processes on a loaded machine). */
double threadCpuSeconds()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/** Appends one BooleanStage per lap: the thread CPU seconds since the last lap. */
class StageClock
{
public:
  StageClock(std::vector<BooleanStage>& stages, int thread)
    : Stages(stages)
    , Thread(thread)
    , Last(threadCpuSeconds())
  {
  }
  void lap(const char* name)
  {
    const double now = threadCpuSeconds();
    this->Stages.push_back({ name, this->Thread, now - this->Last });
    this->Last = now;
  }

private:
  std::vector<BooleanStage>& Stages;
  int Thread;
  double Last;
};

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
    // Final mix (splitmix64): coordinates read from floats have 29 zero low mantissa bits, and
    // the open addressing table indexes by the low bits.
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebull;
    h ^= h >> 31;
    return h;
  }
};

std::string plural(size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void checkInput(vtkPolyData* polyData, const std::string& name)
{
  if (!polyData || !polyData->GetPoints() || !polyData->GetPolys() ||
      polyData->GetNumberOfPolys() == 0)
  {
    throw Error(name, "mesh has no polygons (a closed surface mesh is needed)");
  }
}

[[noreturn]] void throwBadPointId(const std::string& name,
  vtkIdType polygon,
  vtkIdType id,
  vtkIdType points)
{
  throw Error(name,
    "polygon " + std::to_string(polygon) + " refers to point " + std::to_string(id) +
      ", but the mesh has " + plural(static_cast<size_t>(points), "point", "points"));
}

[[noreturn]] void throwNotManifold(const std::string& name, size_t polygon)
{
  throw Error(name,
    "mesh is not a consistently oriented 2-manifold (polygon " + std::to_string(polygon) +
      " would give an edge more than two triangles or flip the orientation)");
}

/** Removes the vertices no triangle uses (every builder does, so the meshes agree). */
template<class Mesh>
void removeIsolatedVertices(Mesh& mesh)
{
  std::vector<typename Mesh::Vertex_index> isolated;
  for (auto v : mesh.vertices())
  {
    if (mesh.is_isolated(v))
    {
      isolated.push_back(v);
    }
  }
  for (auto v : isolated)
  {
    mesh.remove_vertex(v);
  }
  if (!isolated.empty())
  {
    mesh.collect_garbage();
  }
}

/**
 * CGAL's generic way (the reference): vtkPolyData polygons -> Surface_mesh with add_face
 * (points merged by exact position, fan-triangulated).
 */
template<class Mesh>
Mesh toSurfaceMeshReference(vtkPolyData* polyData, const std::string& name)
{
  checkInput(polyData, name);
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
  auto iter = vtk::TakeSmartPointer(polyData->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cellIndex)
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    iter->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (ids[k] < 0 || ids[k] >= n)
      {
        throwBadPointId(name, cellIndex, ids[k], n);
      }
    }
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      const Vertex a = vertexOf[static_cast<size_t>(ids[0])];
      const Vertex b = vertexOf[static_cast<size_t>(ids[k])];
      const Vertex c = vertexOf[static_cast<size_t>(ids[k + 1])];
      if (a == b || b == c || a == c)
      {
        continue; // repeated corner after merging: a zero-area sliver of a polygon strip
      }
      if (mesh.add_face(a, b, c) == Mesh::null_face())
      {
        throwNotManifold(name, static_cast<size_t>(cellIndex));
      }
    }
  }
  if (mesh.number_of_faces() == 0)
  {
    throw Error(name, "mesh has no triangles");
  }
  // Vertices used by no triangle (e.g. the centre point of some sources) are dropped.
  removeIsolatedVertices(mesh);
  return mesh;
}

/** The points (merged by exact position) and triangles of a vtkPolyData, as plain arrays. */
struct TriangleArrays
{
  std::vector<double> Points;     ///< x y z of the merged points, in order of first occurrence
  std::vector<uint32_t> Corners;  ///< three merged point indices per triangle
  std::vector<uint32_t> Polygons; ///< the input polygon of each triangle (for messages)
  size_t points() const { return this->Points.size() / 3; }
  size_t triangles() const { return this->Corners.size() / 3; }
};

/** The input coordinates as doubles, without a virtual call per point for float or double. */
std::vector<double> readCoordinates(vtkPoints* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<double> xyz(3 * static_cast<size_t>(n));
  vtkDataArray* data = points->GetData();
  if (auto* d = vtkDoubleArray::SafeDownCast(data))
  {
    std::copy(d->GetPointer(0), d->GetPointer(0) + xyz.size(), xyz.begin());
  }
  else if (auto* f = vtkFloatArray::SafeDownCast(data))
  {
    std::copy(f->GetPointer(0), f->GetPointer(0) + xyz.size(), xyz.begin());
  }
  else
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->GetPoint(i, xyz.data() + 3 * static_cast<size_t>(i));
    }
  }
  return xyz;
}

/** Merges the points (open addressing on the exact position) and fan-triangulates. */
TriangleArrays readTriangles(vtkPolyData* polyData, const std::string& name)
{
  checkInput(polyData, name);
  const vtkIdType n = polyData->GetNumberOfPoints();
  if (static_cast<unsigned long long>(n) >= kNone / 4)
  {
    throw Error(name, "mesh has too many points for CSG (" + std::to_string(n) + ")");
  }
  const std::vector<double> xyz = readCoordinates(polyData->GetPoints());
  TriangleArrays arrays;
  arrays.Points.reserve(xyz.size());
  std::vector<uint32_t> mergedOf(static_cast<size_t>(n));
  size_t capacity = 16;
  while (capacity < 2 * static_cast<size_t>(n))
  {
    capacity *= 2;
  }
  std::vector<uint32_t> table(capacity, kNone);
  const PositionHash hash;
  for (size_t i = 0; i < static_cast<size_t>(n); ++i)
  {
    const std::array<double, 3> p = { xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] };
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw Error(name, "point " + std::to_string(i) + " has a non-finite coordinate");
    }
    size_t slot = hash(p) & (capacity - 1);
    for (;; slot = (slot + 1) & (capacity - 1))
    {
      const uint32_t m = table[slot];
      if (m == kNone)
      {
        table[slot] = static_cast<uint32_t>(arrays.points());
        mergedOf[i] = table[slot];
        arrays.Points.insert(arrays.Points.end(), p.begin(), p.end());
        break;
      }
      const double* q = arrays.Points.data() + 3 * static_cast<size_t>(m);
      if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2])
      {
        mergedOf[i] = m;
        break;
      }
    }
  }

  vtkCellArray* polys = polyData->GetPolys();
  auto visit = [&](const auto* offsets, const auto* connectivity)
  {
    const vtkIdType cells = polys->GetNumberOfCells();
    arrays.Corners.reserve(3 * static_cast<size_t>(offsets[cells] - offsets[0]));
    arrays.Polygons.reserve(static_cast<size_t>(offsets[cells] - offsets[0]));
    for (vtkIdType c = 0; c < cells; ++c)
    {
      const auto begin = offsets[c];
      const auto size = static_cast<vtkIdType>(offsets[c + 1] - begin);
      const auto* ids = connectivity + begin;
      for (vtkIdType k = 0; k < size; ++k)
      {
        if (ids[k] < 0 || ids[k] >= n)
        {
          throwBadPointId(name, c, static_cast<vtkIdType>(ids[k]), n);
        }
      }
      for (vtkIdType k = 1; k + 1 < size; ++k)
      {
        const uint32_t a = mergedOf[static_cast<size_t>(ids[0])];
        const uint32_t b = mergedOf[static_cast<size_t>(ids[k])];
        const uint32_t d = mergedOf[static_cast<size_t>(ids[k + 1])];
        if (a == b || b == d || a == d)
        {
          continue; // repeated corner after merging: a zero-area sliver of a polygon strip
        }
        arrays.Corners.insert(arrays.Corners.end(), { a, b, d });
        arrays.Polygons.push_back(static_cast<uint32_t>(c));
      }
    }
  };
  if (polys->IsStorage64Bit())
  {
    visit(
      polys->GetOffsetsArray64()->GetPointer(0), polys->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    visit(
      polys->GetOffsetsArray32()->GetPointer(0), polys->GetConnectivityArray32()->GetPointer(0));
  }
  if (arrays.Corners.empty())
  {
    throw Error(name, "mesh has no triangles");
  }
  return arrays;
}

/** add_face on the arrays: the fallback for what buildClosedManifold does not take. */
template<class Mesh>
Mesh buildGeneric(const TriangleArrays& arrays, const std::string& name)
{
  Mesh mesh;
  using Size = typename Mesh::size_type;
  mesh.reserve(static_cast<Size>(arrays.points()),
    static_cast<Size>(3 * arrays.points()),
    static_cast<Size>(arrays.triangles()));
  for (size_t v = 0; v < arrays.points(); ++v)
  {
    const double* p = arrays.Points.data() + 3 * v;
    mesh.add_vertex(typename Mesh::Point(p[0], p[1], p[2]));
  }
  for (size_t t = 0; t < arrays.triangles(); ++t)
  {
    const uint32_t* c = arrays.Corners.data() + 3 * t;
    if (mesh.add_face(VertexIndex(c[0]), VertexIndex(c[1]), VertexIndex(c[2])) == Mesh::null_face())
    {
      throwNotManifold(name, arrays.Polygons[t]);
    }
  }
  removeIsolatedVertices(mesh);
  return mesh;
}

/**
 * Writes the Surface_mesh connectivity straight from halfedge arrays (no per-face search) when
 * the triangles form a closed, consistently oriented 2-manifold: every directed edge occurs
 * once and has its opposite, and the triangles around every point form one fan. Returns false
 * otherwise (then buildGeneric decides, with its error messages).
 */
template<class Mesh>
bool buildClosedManifold(const TriangleArrays& arrays, Mesh& mesh)
{
  const size_t nv = arrays.points();
  const size_t nh = arrays.Corners.size(); // halfedge slot s = 3 t + k: corner k -> k + 1
  if (nh >= kNone / 2)
  {
    return false;
  }
  const uint32_t* corner = arrays.Corners.data();
  auto next = [](uint32_t s) { return s % 3 == 2 ? s - 2 : s + 1; };
  auto prev = [](uint32_t s) { return s % 3 == 0 ? s + 2 : s - 1; };
  auto target = [&](uint32_t s) { return corner[next(s)]; };
  // Outgoing slots per point (counting sort by source).
  std::vector<uint32_t> first(nv + 1, 0);
  for (size_t s = 0; s < nh; ++s)
  {
    ++first[corner[s] + 1];
  }
  for (size_t v = 0; v < nv; ++v)
  {
    first[v + 1] += first[v];
  }
  // The outgoing slots of each point and, beside them, their targets (searched below without
  // going back to the triangles).
  std::vector<uint32_t> outgoing(nh);
  std::vector<uint32_t> outTarget(nh);
  {
    std::vector<uint32_t> fill(first.begin(), first.end() - 1);
    for (uint32_t t = 0; t < nh; t += 3)
    {
      for (uint32_t k = 0; k < 3; ++k)
      {
        const uint32_t i = fill[corner[t + k]]++;
        outgoing[i] = t + k;
        outTarget[i] = corner[t + (k == 2 ? 0 : k + 1)];
      }
    }
  }
  std::vector<uint32_t> opposite(nh, kNone);
  for (uint32_t u = 0; u < nv; ++u)
  {
    for (uint32_t o = first[u]; o < first[u + 1]; ++o)
    {
      const uint32_t s = outgoing[o];
      const uint32_t w = outTarget[o];
      for (uint32_t i = first[u]; i < first[u + 1]; ++i)
      {
        if (i != o && outTarget[i] == w)
        {
          return false; // the same directed edge twice: flipped orientation or a third triangle
        }
      }
      uint32_t found = kNone;
      for (uint32_t i = first[w]; i < first[w + 1]; ++i)
      {
        if (outTarget[i] == u)
        {
          if (found != kNone)
          {
            return false; // the edge has more than two triangles
          }
          found = outgoing[i];
        }
      }
      if (found == kNone)
      {
        return false; // a boundary edge
      }
      opposite[s] = found;
    }
  }
  // One fan per point: rotating around it visits all its outgoing slots.
  for (size_t v = 0; v < nv; ++v)
  {
    const uint32_t degree = first[v + 1] - first[v];
    if (degree == 0)
    {
      continue;
    }
    const uint32_t start = outgoing[first[v]];
    uint32_t s = start;
    uint32_t steps = 0;
    do
    {
      s = opposite[prev(s)];
      ++steps;
    } while (s != start && steps <= degree);
    if (steps != degree)
    {
      return false;
    }
  }
  // Halfedge numbers: edges in the order of their first slot, as add_face numbers them.
  std::vector<uint32_t> halfedge(nh, kNone);
  uint32_t edges = 0;
  for (uint32_t s = 0; s < nh; ++s)
  {
    if (halfedge[s] == kNone)
    {
      halfedge[s] = 2 * edges;
      halfedge[opposite[s]] = 2 * edges + 1;
      ++edges;
    }
  }
  using Size = typename Mesh::size_type;
  const size_t nf = arrays.triangles();
  // All elements at once (one resize per property array, as Surface_mesh::join does), not
  // one push_back per element and property.
  mesh.resize(static_cast<Size>(nv), static_cast<Size>(edges), static_cast<Size>(nf));
  for (size_t v = 0; v < nv; ++v)
  {
    const double* p = arrays.Points.data() + 3 * v;
    mesh.point(VertexIndex(static_cast<uint32_t>(v))) = typename Mesh::Point(p[0], p[1], p[2]);
  }
  for (uint32_t s = 0; s < nh; ++s)
  {
    const HalfedgeIndex h(halfedge[s]);
    const VertexIndex v(target(s));
    mesh.set_target(h, v);
    mesh.set_face(h, FaceIndex(s / 3));
    mesh.set_next(h, HalfedgeIndex(halfedge[next(s)]));
    mesh.set_halfedge(v, h);
  }
  for (size_t f = 0; f < nf; ++f)
  {
    mesh.set_halfedge(FaceIndex(static_cast<uint32_t>(f)), HalfedgeIndex(halfedge[3 * f]));
  }
  removeIsolatedVertices(mesh);
  return true;
}

/** vtkPolyData polygons -> Surface_mesh (points merged by exact position, fan-triangulated). */
template<class Mesh>
Mesh toSurfaceMesh(vtkPolyData* polyData, const std::string& name, bool reference)
{
  if (reference)
  {
    return toSurfaceMeshReference<Mesh>(polyData, name);
  }
  const TriangleArrays arrays = readTriangles(polyData, name);
  Mesh mesh;
  if (buildClosedManifold(arrays, mesh))
  {
    return mesh;
  }
  return buildGeneric<Mesh>(arrays, name);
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
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* ids = connectivity->GetPointer(0);
  vtkIdType f = 0;
  for (auto face : mesh.faces())
  {
    offset[f] = 3 * f;
    vtkIdType k = 3 * f;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(face), mesh))
    {
      ids[k++] = static_cast<vtkIdType>(v.idx());
    }
    ++f;
  }
  offset[faces] = 3 * faces;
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

/** An exact point rounded the way CGAL::to_double rounds each coordinate, without creating a
 * lazy coordinate object per call: the interval's value where it is precise enough, else the
 * exact value's rounding. */
FastKernel::Point_3 roundedPoint(const ExactKernel::Point_3& p)
{
  const auto& a = p.approx();
  double c[3];
  for (int k = 0; k < 3; ++k)
  {
    double r = 0.0;
    if (CGAL::fit_in_double(a[k], r))
    {
      c[k] = r;
    }
    else if (CGAL::has_smaller_relative_precision(
               a[k], ExactKernel::FT::get_relative_precision_of_to_double()))
    {
      c[k] = CGAL::to_double(a[k]);
    }
    else
    {
      c[k] = CGAL::to_double(p[k]); // refines through the exact value
    }
  }
  return FastKernel::Point_3(c[0], c[1], c[2]);
}

/**
 * The same mesh in another kernel, index for index (vertices, halfedges, edges, faces keep
 * their numbers): connectivity copied array to array, no face is searched or added.
 */
template<class Out, class In, class Convert>
Out copyMesh(In& in, Convert convert)
{
  if (in.has_garbage())
  {
    in.collect_garbage();
  }
  Out out;
  out.resize(in.number_of_vertices(), in.number_of_edges(), in.number_of_faces());
  for (auto v : in.vertices())
  {
    out.point(v) = convert(in.point(v));
  }
  for (auto h : in.halfedges())
  {
    out.set_target(h, in.target(h));
    out.set_next(h, in.next(h));
    out.set_face(h, in.face(h));
  }
  for (auto v : in.vertices())
  {
    out.set_halfedge(v, in.halfedge(v));
  }
  for (auto f : in.faces())
  {
    out.set_halfedge(f, in.halfedge(f));
  }
  return out;
}

/** The reference: rounded to doubles with add_face; vertex and face order kept. */
FastMesh toFastReference(ExactMesh& exact)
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

/** The reference: exact (Epeck) points with add_face; vertex and face order kept. */
ExactMesh toExactReference(const FastMesh& fast)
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

ExactMesh toExact(FastMesh& fast, bool reference)
{
  return reference ? toExactReference(fast)
                   : copyMesh<ExactMesh>(fast,
                       [](const FastKernel::Point_3& p)
                       { return ExactKernel::Point_3(p.x(), p.y(), p.z()); });
}

FastMesh toFast(ExactMesh& exact, bool reference)
{
  return reference ? toFastReference(exact) : copyMesh<FastMesh>(exact, roundedPoint);
}

/**
 * The exact decision for one pair of non-degenerate triangles whose boxes overlap, with CGAL's
 * predicates: the same answer as CGAL's do_faces_intersect (used by does_self_intersect),
 * reached with fewer and cheaper predicate calls for the common pairs of neighbours. The side of
 * a point against a triangle's plane is first decided from the triangle's precomputed edge
 * cross product and a static error bound (four times the bound of CGAL's static filter for
 * orientation_3, same input ranges); only where that is not certain does CGAL's exact
 * orientation decide.
 */
class TrianglePairTest
{
public:
  using Point = FastKernel::Point_3;
  TrianglePairTest(const FastMesh& mesh,
    const std::vector<Point>& points,
    const std::vector<std::array<uint32_t, 3>>& triangles,
    const std::vector<uint32_t>& faceOf)
    : Mesh(mesh)
    , Points(points)
    , Triangles(triangles)
    , FaceOf(faceOf)
    , Planes(triangles.size())
  {
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      const Point& a = points[triangles[t][0]];
      const Point& b = points[triangles[t][1]];
      const Point& c = points[triangles[t][2]];
      const double u[3] = { b.x() - a.x(), b.y() - a.y(), b.z() - a.z() };
      const double v[3] = { c.x() - a.x(), c.y() - a.y(), c.z() - a.z() };
      Plane& p = this->Planes[t];
      p = { { a.x(), a.y(), a.z() },
        { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] },
        { std::max(std::abs(u[0]), std::abs(v[0])),
          std::max(std::abs(u[1]), std::abs(v[1])),
          std::max(std::abs(u[2]), std::abs(v[2])) } };
    }
  }

  /**
   * Marks the vertices whose umbrella (the triangles around them) cannot intersect itself:
   * projected along the coordinate axis closest to the vertex's normal, every triangle of the
   * umbrella keeps its orientation (exact sign) and the triangles go around the vertex exactly
   * once (winding number 1, counted exactly as the number of sectors that cross the positive
   * first axis). The projection is then one to one on the umbrella, so two of its triangles
   * meet only in their shared vertex or edge, and such pairs need no test. Only for closed
   * meshes (every umbrella a closed fan); a vertex with two fans winds at least twice.
   */
  void certifyUmbrellas(const std::vector<std::array<uint32_t, 3>>& all, size_t vertices)
  {
    const auto& P = this->Points;
    std::vector<std::array<double, 3>> normal(vertices, { 0.0, 0.0, 0.0 });
    for (const auto& t : all)
    {
      const Point& a = P[t[0]];
      const Point& b = P[t[1]];
      const Point& c = P[t[2]];
      const double u[3] = { b.x() - a.x(), b.y() - a.y(), b.z() - a.z() };
      const double v[3] = { c.x() - a.x(), c.y() - a.y(), c.z() - a.z() };
      const double n[3] = {
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
      };
      for (uint32_t corner : t)
      {
        for (int k = 0; k < 3; ++k)
        {
          normal[corner][k] += n[k];
        }
      }
    }
    // Per vertex: the two projected coordinates (first, second), ordered so that the
    // triangles must turn counterclockwise.
    std::vector<std::array<uint8_t, 2>> plane(vertices);
    for (size_t v = 0; v < vertices; ++v)
    {
      const auto& n = normal[v];
      int k = 0;
      for (int q = 1; q < 3; ++q)
      {
        k = std::abs(n[q]) > std::abs(n[k]) ? q : k;
      }
      const auto i = static_cast<uint8_t>((k + 1) % 3);
      const auto j = static_cast<uint8_t>((k + 2) % 3);
      plane[v] = n[k] >= 0.0 ? std::array<uint8_t, 2>{ i, j } : std::array<uint8_t, 2>{ j, i };
    }
    std::vector<uint8_t> bad(vertices, 0);
    std::vector<uint32_t> winding(vertices, 0);
    for (const auto& t : all)
    {
      for (int k = 0; k < 3; ++k)
      {
        const uint32_t v = t[k];
        const Point& pv = P[v];
        const Point& pa = P[t[(k + 1) % 3]];
        const Point& pb = P[t[(k + 2) % 3]];
        const int i = plane[v][0];
        const int j = plane[v][1];
        if (orientation2(pa[i], pa[j], pb[i], pb[j], pv[i], pv[j]) != CGAL::POSITIVE)
        {
          bad[v] = 1;
          continue;
        }
        // Half-plane of a direction from v: 0 for angles in [0, pi), 1 for [pi, 2 pi) (exact
        // comparisons). A counterclockwise sector narrower than pi crosses angle 0 exactly
        // when it goes from half 1 to half 0, so these crossings count the turns.
        auto half = [&](const Point& p)
        { return (p[j] > pv[j] || (p[j] == pv[j] && p[i] > pv[i])) ? 0u : 1u; };
        winding[v] += (half(pa) == 1u && half(pb) == 0u) ? 1u : 0u;
      }
    }
    this->Certified.assign(vertices, 0);
    std::vector<uint32_t> retry(vertices, kNone);
    std::vector<std::array<Point, 2>> axes; // per retried vertex: s and r below
    for (size_t v = 0; v < vertices; ++v)
    {
      this->Certified[v] = (bad[v] == 0 && winding[v] == 1) ? 1 : 0;
      const auto& n = normal[v];
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (this->Certified[v] == 0 && length > 0.0 && std::isfinite(length))
      {
        // Where the triangles around v are not all seen from one coordinate axis (sharp
        // edges and corners of CAD parts), project along their normal instead: the exact
        // direction s - v, s = v + n scaled (rounded, but the same s for all of v's tests),
        // and count the turns across the plane through v, s and r = v + the coordinate axis
        // least aligned with n.
        const Point& pv = P[v];
        const double scale =
          (1.0 + std::max({ std::abs(pv.x()), std::abs(pv.y()), std::abs(pv.z()) })) / length;
        int least = 0;
        for (int q = 1; q < 3; ++q)
        {
          least = std::abs(n[q]) < std::abs(n[least]) ? q : least;
        }
        double r[3] = { pv.x(), pv.y(), pv.z() };
        r[least] += scale * length;
        retry[v] = static_cast<uint32_t>(axes.size());
        axes.push_back({ Point(pv.x() + scale * n[0], pv.y() + scale * n[1], pv.z() + scale * n[2]),
          Point(r[0], r[1], r[2]) });
        bad[v] = 0;
        winding[v] = 0;
      }
    }
    if (axes.empty())
    {
      return;
    }
    std::vector<int8_t> turn(axes.size(), 0); // the orientation all of v's triangles must have
    for (const auto& t : all)
    {
      for (int k = 0; k < 3; ++k)
      {
        const uint32_t v = t[k];
        if (retry[v] == kNone || bad[v] != 0)
        {
          continue;
        }
        const Point& pv = P[v];
        const Point& pa = P[t[(k + 1) % 3]];
        const Point& pb = P[t[(k + 2) % 3]];
        const Point& s = axes[retry[v]][0];
        const Point& r = axes[retry[v]][1];
        const auto o = static_cast<int8_t>(CGAL::orientation(pv, pa, pb, s));
        const auto sa = CGAL::orientation(pv, s, r, pa);
        const auto sb = CGAL::orientation(pv, s, r, pb);
        int8_t& expected = turn[retry[v]];
        if (o == 0 || (expected != 0 && o != expected) || sa == CGAL::COPLANAR ||
            sb == CGAL::COPLANAR)
        {
          bad[v] = 1;
          continue;
        }
        expected = o;
        // Every sector turns the same way and is narrower than pi, so the sectors that go
        // from the negative to the positive side of the plane cross one of its two rays from
        // the axis, each time in the same direction: their number is the winding number.
        winding[v] += (sa == CGAL::NEGATIVE && sb == CGAL::POSITIVE) ? 1u : 0u;
      }
    }
    for (size_t v = 0; v < vertices; ++v)
    {
      if (retry[v] != kNone)
      {
        this->Certified[v] = (bad[v] == 0 && winding[v] == 1) ? 1 : 0;
      }
    }
  }

  /** Per vertex, 1 where its umbrella was certified (empty when certifyUmbrellas did not run). */
  const std::vector<uint8_t>& certified() const { return this->Certified; }

  /**
   * The exact sign of the 2D orientation of (a, b, c), mostly from a static error bound (the
   * first stage of Shewchuk's orient2d); CGAL's exact predicate where that is not certain.
   */
  static CGAL::Orientation orientation2(double ax,
    double ay,
    double bx,
    double by,
    double cx,
    double cy)
  {
    const double left = (ax - cx) * (by - cy);
    const double right = (ay - cy) * (bx - cx);
    const double det = left - right;
    const double sum = std::abs(left) + std::abs(right);
    if (sum > 1e-280 && sum < 1e280)
    {
      const double bound = 3.3306690738754716e-16 * sum;
      if (det > bound)
      {
        return CGAL::POSITIVE;
      }
      if (det < -bound)
      {
        return CGAL::NEGATIVE;
      }
    }
    using Point2 = FastKernel::Point_2;
    return CGAL::orientation(Point2(ax, ay), Point2(bx, by), Point2(cx, cy));
  }

  /** CGAL::orientation(corners of triangle t, p), mostly without CGAL's call. */
  CGAL::Orientation side(uint32_t t, const Point& p) const
  {
    const Plane& plane = this->Planes[t];
    const double w[3] = {
      p.x() - plane.Origin[0], p.y() - plane.Origin[1], p.z() - plane.Origin[2]
    };
    const double det = w[0] * plane.Normal[0] + w[1] * plane.Normal[1] + w[2] * plane.Normal[2];
    const double mx = std::max(plane.Extent[0], std::abs(w[0]));
    const double my = std::max(plane.Extent[1], std::abs(w[1]));
    const double mz = std::max(plane.Extent[2], std::abs(w[2]));
    const double lower = std::min({ mx, my, mz });
    const double upper = std::max({ mx, my, mz });
    if (lower >= 1e-97 && upper <= 1e102)
    {
      const double bound = 2.0442851131989320e-14 * mx * my * mz;
      if (det > bound)
      {
        return CGAL::POSITIVE;
      }
      if (det < -bound)
      {
        return CGAL::NEGATIVE;
      }
    }
    const auto& c = this->Triangles[t];
    return CGAL::orientation(this->Points[c[0]], this->Points[c[1]], this->Points[c[2]], p);
  }

  bool operator()(uint32_t f, uint32_t g) const
  {
    const auto& a = this->Triangles[f];
    const auto& b = this->Triangles[g];
    // Shared corners as a bit mask (bit 3 i + j: a[i] == b[j]), without data-dependent
    // branches; the lowest bit is the first match in CGAL's loop order.
    unsigned mask = 0;
    for (unsigned i = 0; i < 3; ++i)
    {
      for (unsigned j = 0; j < 3; ++j)
      {
        mask |= static_cast<unsigned>(a[i] == b[j]) << (3 * i + j);
      }
    }
    const int shared = __builtin_popcount(mask);
    const int firstShared = mask != 0 ? __builtin_ctz(mask) : 0;
    const int ia = firstShared / 3;
    const int ib = firstShared % 3;
    if (!this->Certified.empty() && (shared == 1 || shared == 2))
    {
      // Pairs in a certified umbrella meet only in their shared vertex or edge.
      const int second = shared == 2 ? __builtin_ctz(mask & (mask - 1)) / 3 : ia;
      if (this->Certified[a[ia]] != 0 || this->Certified[a[second]] != 0)
      {
        return false;
      }
    }
    const auto& P = this->Points;
    if (shared == 0)
    {
      // All corners of one strictly on one side of the other's plane: apart (exact).
      const auto s0 = this->side(f, P[b[0]]);
      if (s0 != CGAL::COPLANAR && s0 == this->side(f, P[b[1]]) && s0 == this->side(f, P[b[2]]))
      {
        return false;
      }
      const auto t0 = this->side(g, P[a[0]]);
      if (t0 != CGAL::COPLANAR && t0 == this->side(g, P[a[1]]) && t0 == this->side(g, P[a[2]]))
      {
        return false;
      }
      return CGAL::do_intersect(FastKernel::Triangle_3(P[a[0]], P[a[1]], P[a[2]]),
        FastKernel::Triangle_3(P[b[0]], P[b[1]], P[b[2]]));
    }
    if (shared == 1)
    {
      // They meet in more than the shared point only if the opposite edge of one meets the
      // other triangle (CGAL's test). If both other corners of one triangle lie strictly on
      // one side of the other's plane, neither edge can (the two corners of the opposite edge
      // are off the plane; the triangle meets the plane only in the shared point, which a
      // non-degenerate triangle's opposite edge does not contain).
      const Point& a1 = P[a[(ia + 1) % 3]];
      const Point& a2 = P[a[(ia + 2) % 3]];
      const Point& b1 = P[b[(ib + 1) % 3]];
      const Point& b2 = P[b[(ib + 2) % 3]];
      const auto o1 = this->side(f, b1);
      if (o1 != CGAL::COPLANAR && o1 == this->side(f, b2))
      {
        return false;
      }
      const auto o3 = this->side(g, a1);
      if (o3 != CGAL::COPLANAR && o3 == this->side(g, a2))
      {
        return false;
      }
      return CGAL::do_intersect(
               FastKernel::Triangle_3(P[a[0]], P[a[1]], P[a[2]]), FastKernel::Segment_3(b1, b2)) ||
             CGAL::do_intersect(
               FastKernel::Triangle_3(P[b[0]], P[b[1]], P[b[2]]), FastKernel::Segment_3(a1, a2));
    }
    if (shared == 2)
    {
      // A shared edge p -> q (in a's order): they overlap only if folded onto each other.
      int ir = 0;
      while (a[ir] == b[0] || a[ir] == b[1] || a[ir] == b[2])
      {
        ++ir;
      }
      int is = 0;
      while (b[is] == a[0] || b[is] == a[1] || b[is] == a[2])
      {
        ++is;
      }
      const Point& s = P[b[is]];
      if (this->side(f, s) != CGAL::COPLANAR)
      {
        return false; // not coplanar (orientation of a rotation of a's corners and s)
      }
      const Point& p = P[a[(ir + 1) % 3]];
      const Point& q = P[a[(ir + 2) % 3]];
      const Point& r = P[a[ir]];
      return CGAL::coplanar(p, q, r, s) && CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
    }
    // The same three corners twice: CGAL's own test.
    const FastKernel kernel;
    return PMP::internal::do_faces_intersect<FastKernel>(
      this->Mesh.halfedge(FaceIndex(this->FaceOf[f])),
      this->Mesh.halfedge(FaceIndex(this->FaceOf[g])),
      this->Mesh,
      this->Mesh.points(),
      kernel.construct_segment_3_object(),
      kernel.construct_triangle_3_object(),
      kernel.do_intersect_3_object());
  }

private:
  struct Plane
  {
    double Origin[3]; ///< the first corner a
    double Normal[3]; ///< (b - a) x (c - a), rounded
    double Extent[3]; ///< per axis max(|b - a|, |c - a|)
  };
  const FastMesh& Mesh;
  const std::vector<Point>& Points;
  const std::vector<std::array<uint32_t, 3>>& Triangles; ///< corners, in the test's order
  const std::vector<uint32_t>& FaceOf;                   ///< the mesh face of each
  std::vector<Plane> Planes;
  std::vector<uint8_t> Certified; ///< per vertex: its umbrella cannot intersect itself
};

/** The next float above (up) or below a float that is not NaN (std::nextafter, inline). */
float floatStep(float f, bool up)
{
  if (f == 0.0f)
  {
    return up ? std::numeric_limits<float>::denorm_min()
              : -std::numeric_limits<float>::denorm_min();
  }
  uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  bits = ((f > 0.0f) == up) ? bits + 1 : bits - 1; // magnitude up or down
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

/**
 * The number of pairs of triangles that intersect in more than a shared vertex or edge, counted
 * the way CGAL's self_intersections counts them (a degenerate triangle counts as one pair with
 * itself and is not tested against others), 0 or 1 when firstOnly. Candidate pairs come from a
 * bounding-volume hierarchy over the triangles in Morton order of their box centres (split at
 * the highest differing bit, so nodes are octree cells; up to 16 triangles per leaf, their
 * boxes compared four at a time as floats rounded outward), traversed against itself: every
 * pair of overlapping triangle boxes is met exactly once and decided with exact predicates,
 * except the pairs of neighbours inside a certified umbrella (TrianglePairTest::
 * certifyUmbrellas), which cannot intersect.
 */
size_t bvhSelfIntersections(const FastMesh& mesh, bool firstOnly, bool knownNonDegenerate)
{
  if (mesh.has_garbage())
  {
    std::vector<std::pair<FaceIndex, FaceIndex>> pairs;
    PMP::self_intersections(mesh, std::back_inserter(pairs));
    return firstOnly ? std::min<size_t>(pairs.size(), 1) : pairs.size();
  }
  using Box = std::array<float, 6>; // min x y z, max x y z, rounded outward from the doubles
  const size_t nv = mesh.number_of_vertices();
  std::vector<FastKernel::Point_3> points(nv);
  // Each point's coordinates as floats rounded down and up: a triangle's float box (the min and
  // max of its corners' roundings) contains its double box, so overlapping double boxes give
  // overlapping float boxes.
  std::vector<Box> pointBoxes(nv);
  for (auto v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    points[v.idx()] = p;
    Box& box = pointBoxes[v.idx()];
    for (int k = 0; k < 3; ++k)
    {
      const double x = p[k];
      const float f = static_cast<float>(x);
      box[k] = static_cast<double>(f) > x ? floatStep(f, false) : f;
      box[k + 3] = static_cast<double>(f) < x ? floatStep(f, true) : f;
    }
  }
  std::vector<std::array<uint32_t, 3>> triangles(mesh.number_of_faces());
  std::vector<uint32_t> faces;
  std::vector<Box> faceBoxes;
  faces.reserve(triangles.size());
  faceBoxes.reserve(triangles.size());
  size_t count = 0;
  for (auto f : mesh.faces())
  {
    const auto h = mesh.halfedge(f);
    auto& t = triangles[f.idx()];
    t = { static_cast<uint32_t>(mesh.target(h)),
      static_cast<uint32_t>(mesh.target(mesh.next(h))),
      static_cast<uint32_t>(mesh.source(h)) };
    if (!knownNonDegenerate && CGAL::collinear(points[t[0]], points[t[1]], points[t[2]]))
    {
      ++count; // CGAL reports (f, f)
      if (firstOnly)
      {
        return count;
      }
      continue;
    }
    const Box& b0 = pointBoxes[t[0]];
    const Box& b1 = pointBoxes[t[1]];
    const Box& b2 = pointBoxes[t[2]];
    Box b;
    for (int k = 0; k < 3; ++k)
    {
      b[k] = std::min(b0[k], std::min(b1[k], b2[k]));
      b[k + 3] = std::max(b0[k + 3], std::max(b1[k + 3], b2[k + 3]));
    }
    faces.push_back(static_cast<uint32_t>(f.idx()));
    faceBoxes.push_back(b);
  }
  const size_t n = faces.size();
  if (n < 2)
  {
    return count;
  }
  // Morton order of the box centres (10 bits per axis).
  float lo[3] = { faceBoxes[0][0], faceBoxes[0][1], faceBoxes[0][2] };
  float hi[3] = { lo[0], lo[1], lo[2] };
  for (const Box& b : faceBoxes)
  {
    for (int k = 0; k < 3; ++k)
    {
      const float c = 0.5f * (b[k] + b[k + 3]);
      lo[k] = std::min(lo[k], c);
      hi[k] = std::max(hi[k], c);
    }
  }
  auto spread = [](uint64_t x)
  {
    x &= 0x3ff;
    x = (x | (x << 16)) & 0x30000ff;
    x = (x | (x << 8)) & 0x300f00f;
    x = (x | (x << 4)) & 0x30c30c3;
    x = (x | (x << 2)) & 0x9249249;
    return x;
  };
  std::vector<uint64_t> keys(n);
  double scale[3];
  for (int k = 0; k < 3; ++k)
  {
    const double extent = static_cast<double>(hi[k]) - static_cast<double>(lo[k]);
    scale[k] = extent > 0 && std::isfinite(extent) ? 1024.0 / extent : 0.0;
  }
  for (size_t i = 0; i < n; ++i)
  {
    uint64_t code = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double c = 0.5 * (static_cast<double>(faceBoxes[i][k]) + faceBoxes[i][k + 3]);
      const double cell = std::min(1023.0, std::max(0.0, (c - lo[k]) * scale[k]));
      code |= spread(static_cast<uint64_t>(cell)) << k;
    }
    keys[i] = (code << 32) | i;
  }
  {
    // Stable radix sort on the 30 code bits (10 per pass); the indices are already ascending.
    std::vector<uint64_t> scratch(n);
    for (int shift = 32; shift < 62; shift += 10)
    {
      std::vector<uint32_t> offsets(1025, 0);
      for (uint64_t key : keys)
      {
        ++offsets[((key >> shift) & 1023) + 1];
      }
      for (size_t d = 0; d < 1024; ++d)
      {
        offsets[d + 1] += offsets[d];
      }
      for (uint64_t key : keys)
      {
        scratch[offsets[(key >> shift) & 1023]++] = key;
      }
      keys.swap(scratch);
    }
  }
  // Everything the traversal touches in Morton order: boxes (one array per bound, padded for
  // the four-wide tests at the end), corners, planes.
  constexpr size_t kLanes = 4;
  std::vector<uint32_t> sortedFace(n);
  std::vector<std::array<uint32_t, 3>> sortedTriangles(n);
  std::vector<float> floatBounds(6 * (n + kLanes));
  float* bound[6];
  for (int k = 0; k < 6; ++k)
  {
    bound[k] = floatBounds.data() + static_cast<size_t>(k) * (n + kLanes);
  }
  for (size_t i = 0; i < n; ++i)
  {
    const auto j = static_cast<size_t>(keys[i] & 0xffffffffu);
    sortedFace[i] = faces[j];
    sortedTriangles[i] = triangles[faces[j]];
    for (int k = 0; k < 6; ++k)
    {
      bound[k][i] = faceBoxes[j][k];
    }
  }
  // The hierarchy over the Morton order; leaves of at most kLeaf triangles, whose pairs are
  // tested four at a time.
  constexpr uint32_t kLeaf = 16;
  struct Node
  {
    Box Bounds;
    uint32_t First;
    uint32_t Count;
    uint32_t Left; ///< kNone for a leaf; the right child is Left + 1
  };
  std::vector<Node> nodes;
  nodes.reserve(2 * (n / 4 + 1));
  auto unite = [](Box& a, const Box& b)
  {
    for (int k = 0; k < 3; ++k)
    {
      a[k] = std::min(a[k], b[k]);
      a[k + 3] = std::max(a[k + 3], b[k + 3]);
    }
  };
  std::function<void(uint32_t)> build = [&](uint32_t node)
  {
    Node& me = nodes[node];
    if (me.Count <= kLeaf)
    {
      for (int k = 0; k < 3; ++k)
      {
        const float* low = bound[k] + me.First;
        const float* high = bound[k + 3] + me.First;
        me.Bounds[k] = *std::min_element(low, low + me.Count);
        me.Bounds[k + 3] = *std::max_element(high, high + me.Count);
      }
      return;
    }
    // Split where the Morton codes (made unique by the index below them) first differ, so
    // the children are octree cells, compact in space (a median split is not).
    const uint64_t lowKey = keys[me.First];
    const uint64_t highKey = keys[me.First + me.Count - 1];
    const int bit = 63 - __builtin_clzll(lowKey ^ highKey);
    const auto split = std::partition_point(keys.begin() + me.First,
      keys.begin() + me.First + me.Count,
      [bit](uint64_t key) { return ((key >> bit) & 1) == 0; });
    const auto half = static_cast<uint32_t>(split - (keys.begin() + me.First));
    const uint32_t left = static_cast<uint32_t>(nodes.size());
    const uint32_t first = me.First;
    const uint32_t total = me.Count;
    nodes[node].Left = left;
    nodes.push_back({ {}, first, half, kNone });
    nodes.push_back({ {}, first + half, total - half, kNone });
    build(left);
    build(left + 1);
    nodes[node].Bounds = nodes[left].Bounds;
    unite(nodes[node].Bounds, nodes[left + 1].Bounds);
  };
  nodes.push_back({ {}, 0, static_cast<uint32_t>(n), kNone });
  build(0);

  TrianglePairTest intersect(mesh, points, sortedTriangles, sortedFace);
  // Pairs of neighbours are decided per umbrella where possible (closed meshes only: a
  // validated input is closed, checkSolid's may not be).
  if (knownNonDegenerate || CGAL::is_closed(mesh))
  {
    intersect.certifyUmbrellas(triangles, nv);
  }
  auto overlap = [](const Box& a, const Box& b)
  {
    // Without short-circuits: one well-predicted branch instead of six unpredictable ones.
    return static_cast<bool>(static_cast<int>(a[0] <= b[3]) & static_cast<int>(b[0] <= a[3]) &
                             static_cast<int>(a[1] <= b[4]) & static_cast<int>(b[1] <= a[4]) &
                             static_cast<int>(a[2] <= b[5]) & static_cast<int>(b[2] <= a[5]));
  };
  // Triangle i against the triangles [j, end) of a leaf, four at a time: each overlap of
  // their float boxes goes to the exact test. Returns false when firstOnly is satisfied.
  const std::vector<uint8_t>& certified = intersect.certified();
  auto against = [&](uint32_t i, uint32_t j, uint32_t end)
  {
    // Pairs that share one or two corners, one of them with a certified umbrella, are apart
    // (TrianglePairTest's first shortcut, without the call).
    const auto& ti = sortedTriangles[i];
    const bool checkCorners = !certified.empty();
    const unsigned c0 = checkCorners ? certified[ti[0]] : 0u;
    const unsigned c1 = checkCorners ? certified[ti[1]] : 0u;
    const unsigned c2 = checkCorners ? certified[ti[2]] : 0u;
#if defined(__SSE2__)
    const __m128 loX = _mm_set1_ps(bound[0][i]);
    const __m128 loY = _mm_set1_ps(bound[1][i]);
    const __m128 loZ = _mm_set1_ps(bound[2][i]);
    const __m128 hiX = _mm_set1_ps(bound[3][i]);
    const __m128 hiY = _mm_set1_ps(bound[4][i]);
    const __m128 hiZ = _mm_set1_ps(bound[5][i]);
#endif
    for (; j < end; j += kLanes)
    {
#if defined(__SSE2__)
      __m128 m = _mm_and_ps(_mm_cmple_ps(loX, _mm_loadu_ps(bound[3] + j)),
        _mm_cmple_ps(_mm_loadu_ps(bound[0] + j), hiX));
      m = _mm_and_ps(m, _mm_cmple_ps(loY, _mm_loadu_ps(bound[4] + j)));
      m = _mm_and_ps(m, _mm_cmple_ps(_mm_loadu_ps(bound[1] + j), hiY));
      m = _mm_and_ps(m, _mm_cmple_ps(loZ, _mm_loadu_ps(bound[5] + j)));
      m = _mm_and_ps(m, _mm_cmple_ps(_mm_loadu_ps(bound[2] + j), hiZ));
      auto bits = static_cast<unsigned>(_mm_movemask_ps(m));
#else
      unsigned bits = 0;
      for (uint32_t q = 0; q < kLanes; ++q)
      {
        const uint32_t o = j + q;
        bits |= static_cast<unsigned>(bound[0][i] <= bound[3][o] && bound[0][o] <= bound[3][i] &&
                                      bound[1][i] <= bound[4][o] && bound[1][o] <= bound[4][i] &&
                                      bound[2][i] <= bound[5][o] && bound[2][o] <= bound[5][i])
                << q;
      }
#endif
      if (end - j < kLanes)
      {
        bits &= (1u << (end - j)) - 1u;
      }
      while (bits != 0)
      {
        const uint32_t o = j + static_cast<uint32_t>(__builtin_ctz(bits));
        bits &= bits - 1;
        const auto& to = sortedTriangles[o];
        const unsigned s0 = static_cast<unsigned>(ti[0] == to[0]) |
                            static_cast<unsigned>(ti[0] == to[1]) |
                            static_cast<unsigned>(ti[0] == to[2]);
        const unsigned s1 = static_cast<unsigned>(ti[1] == to[0]) |
                            static_cast<unsigned>(ti[1] == to[1]) |
                            static_cast<unsigned>(ti[1] == to[2]);
        const unsigned s2 = static_cast<unsigned>(ti[2] == to[0]) |
                            static_cast<unsigned>(ti[2] == to[1]) |
                            static_cast<unsigned>(ti[2] == to[2]);
        if (((s0 & c0) | (s1 & c1) | (s2 & c2)) != 0 && s0 + s1 + s2 < 3)
        {
          continue;
        }
        if (intersect(i, o))
        {
          ++count;
          if (firstOnly)
          {
            return false;
          }
        }
      }
    }
    return true;
  };
  // Pairs of nodes still to compare; a node paired with itself stands for its inner pairs.
  std::vector<std::pair<uint32_t, uint32_t>> stack;
  stack.emplace_back(0, 0);
  while (!stack.empty())
  {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const Node& na = nodes[a];
    const Node& nb = nodes[b];
    if (a == b)
    {
      if (na.Left != kNone)
      {
        stack.emplace_back(na.Left, na.Left);
        stack.emplace_back(na.Left + 1, na.Left + 1);
        stack.emplace_back(na.Left, na.Left + 1);
        continue;
      }
      for (uint32_t i = na.First; i + 1 < na.First + na.Count; ++i)
      {
        if (!against(i, i + 1, na.First + na.Count))
        {
          return count;
        }
      }
      continue;
    }
    if (!overlap(na.Bounds, nb.Bounds))
    {
      continue;
    }
    if (na.Left == kNone && nb.Left == kNone)
    {
      for (uint32_t i = na.First; i < na.First + na.Count; ++i)
      {
        if (!against(i, nb.First, nb.First + nb.Count))
        {
          return count;
        }
      }
    }
    else if (na.Left == kNone || (nb.Left != kNone && nb.Count > na.Count))
    {
      stack.emplace_back(a, nb.Left);
      stack.emplace_back(a, nb.Left + 1);
    }
    else
    {
      stack.emplace_back(na.Left, b);
      stack.emplace_back(na.Left + 1, b);
    }
  }
  return count;
}

/**
 * Pairs of intersecting triangles (CGAL's self_intersections); 0 or 1 when firstOnly.
 * knownNonDegenerate: the mesh passed validateSolid (no zero-area triangles left), so the
 * direct test need not look for them again.
 */
size_t countSelfIntersections(const FastMesh& mesh,
  bool firstOnly,
  bool reference,
  bool knownNonDegenerate = false)
{
  if (!reference)
  {
    return bvhSelfIntersections(mesh, firstOnly, knownNonDegenerate);
  }
  if (firstOnly)
  {
    return PMP::does_self_intersect(mesh) ? 1 : 0;
  }
  std::vector<std::pair<FaceIndex, FaceIndex>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  return pairs.size();
}

/** "" or "mesh self-intersects: N pairs of intersecting triangles" (whole-mesh test). */
std::string selfIntersectionProblem(const FastMesh& mesh, bool reference)
{
  // Called on validated meshes only (after validateSolid).
  if (countSelfIntersections(mesh, true, reference, true) == 0)
  {
    return std::string();
  }
  return "mesh self-intersects: " + plural(countSelfIntersections(mesh, false, reference),
                                      "pair of intersecting triangles",
                                      "pairs of intersecting triangles");
}

/** Closed, free of degenerate triangles (repaired), outward; true when it was reoriented. */
bool validateSolid(FastMesh& mesh, const std::string& name, size_t& repaired)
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
  if (!PMP::is_outward_oriented(mesh))
  {
    PMP::reverse_face_orientations(mesh);
    return true;
  }
  return false;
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

SolidCheck checkSolid(vtkPolyData* polyData,
  const std::string& name,
  bool checkSelfIntersections,
  bool referenceImplementation)
{
  FastMesh mesh = toSurfaceMesh<FastMesh>(polyData, name, referenceImplementation);
  SolidCheck check;
  check.Triangles = static_cast<vtkIdType>(mesh.number_of_faces());
  check.BoundaryEdges = static_cast<vtkIdType>(countBorderEdges(mesh));
  check.Closed = check.BoundaryEdges == 0;
  if (checkSelfIntersections)
  {
    check.SelfIntersectionsChecked = true;
    check.SelfIntersecting = countSelfIntersections(mesh, true, referenceImplementation) > 0;
    check.IntersectingPairs =
      check.SelfIntersecting
        ? static_cast<vtkIdType>(countSelfIntersections(mesh, false, referenceImplementation))
        : 0;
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
  FastMesh mesh,
  size_t repaired,
  bool selfIntersectionsChecked)
{
  if (key.empty() || mesh.number_of_faces() > kCacheFaces)
  {
    return;
  }
  std::lock_guard<std::mutex> lock(cacheMutex);
  auto& cache = solidCache();
  cache.push_front({ std::move(key), std::move(mesh), repaired, selfIntersectionsChecked });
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

/**
 * One input, converted, checked (closed, no degenerate triangles, and with the whole-mesh
 * test free of self-intersections), oriented outward, as the mesh the corefinement works on.
 */
template<class Mesh>
struct PreparedSolid
{
  Mesh Working;
  size_t Repaired = 0;
  bool Hit = false;
  std::vector<BooleanStage> Stages;
};

template<class Mesh>
Mesh workingCopy(FastMesh& checked, bool reference)
{
  if constexpr (std::is_same_v<Mesh, FastMesh>)
  {
    (void)reference;
    return checked;
  }
  else
  {
    return toExact(checked, reference);
  }
}

/** Prepares one input on the calling thread (thread: 0 or 1, for the stage list). */
template<class Mesh>
PreparedSolid<Mesh> preparedSolid(vtkPolyData* polyData,
  const std::string& name,
  const BooleanOptions& options,
  int thread)
{
  PreparedSolid<Mesh> solid;
  StageClock clock(solid.Stages, thread);
  const bool reference = options.ReferenceImplementation;
  std::vector<unsigned char> key;
  if (options.CacheInputs)
  {
    key = contentKey(polyData);
    std::lock_guard<std::mutex> lock(cacheMutex);
    auto& cache = solidCache();
    for (auto it = cache.begin(); it != cache.end(); ++it)
    {
      if ((it->SelfIntersectionsChecked || !options.CheckSelfIntersections) && it->Key == key)
      {
        cache.splice(cache.begin(), cache, it); // most recently used first
        solid.Repaired = cache.front().Repaired;
        solid.Hit = true;
        solid.Working = workingCopy<Mesh>(cache.front().Mesh, reference);
        clock.lap("cache hit (copy)");
        return solid;
      }
    }
    clock.lap("cache lookup");
  }
  FastMesh checked = toSurfaceMesh<FastMesh>(polyData, name, reference);
  clock.lap("VTK -> Surface_mesh");
  validateSolid(checked, name, solid.Repaired);
  clock.lap("closed, degenerate, orientation checks");
  if (options.CheckSelfIntersections)
  {
    const std::string problem = selfIntersectionProblem(checked, reference);
    if (!problem.empty())
    {
      throw Error(name, problem);
    }
    clock.lap("whole-mesh self-intersection test");
  }
  if constexpr (std::is_same_v<Mesh, FastMesh>)
  {
    if (options.CacheInputs)
    {
      rememberSolid(std::move(key), checked, solid.Repaired, options.CheckSelfIntersections);
      clock.lap("cache store");
    }
    solid.Working = std::move(checked);
  }
  else
  {
    solid.Working = toExact(checked, reference);
    clock.lap("copy to the exact kernel");
    if (options.CacheInputs)
    {
      // The double mesh is not needed any more: moved into the cache, not copied.
      rememberSolid(
        std::move(key), std::move(checked), solid.Repaired, options.CheckSelfIntersections);
      clock.lap("cache store");
    }
  }
  return solid;
}

double sumStages(const std::vector<BooleanStage>& stages, std::initializer_list<const char*> names)
{
  double sum = 0.0;
  for (const auto& s : stages)
  {
    for (const char* n : names)
    {
      sum += s.Name == n ? s.CpuSeconds : 0.0;
    }
  }
  return sum;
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
  // The two inputs are prepared side by side (independent meshes; CGAL's filtered predicates
  // keep their rounding mode per thread). The checks use exact predicates on the input
  // doubles: the same answers in both kernels.
  auto prepareSecond = [&] { return preparedSolid<Mesh>(secondMesh, nameSecond, options, 1); };
  std::future<PreparedSolid<Mesh>> secondJob =
    std::async(options.Parallel ? std::launch::async : std::launch::deferred, prepareSecond);
  PreparedSolid<Mesh> pa;
  try
  {
    pa = preparedSolid<Mesh>(first, nameFirst, options, 0);
  }
  catch (...)
  {
    secondJob.wait(); // never leave the thread running on our stack's references
    throw;
  }
  PreparedSolid<Mesh> pb = secondJob.get(); // rethrows the second input's error
  result.CachedInputs = (pa.Hit ? 1 : 0) + (pb.Hit ? 1 : 0);
  result.RepairedInputTriangles = static_cast<vtkIdType>(pa.Repaired + pb.Repaired);
  result.Stages = pa.Stages;
  result.Stages.insert(result.Stages.end(), pb.Stages.begin(), pb.Stages.end());
  std::vector<BooleanStage> mainStages;
  StageClock clock(mainStages, 0);

  // With both inputs tested over the whole mesh, the corefinement's own test of the triangles
  // near the intersection curve would only repeat it; without, it is the only one.
  const bool localTest = !options.CheckSelfIntersections || options.ReferenceImplementation;
  Mesh out;
  bool ok = false;
  try
  {
    const auto np = CGAL::parameters::throw_on_self_intersection(localTest);
    switch (operation)
    {
      case BooleanOperation::Union:
        ok = PMP::corefine_and_compute_union(pa.Working, pb.Working, out, np, np);
        break;
      case BooleanOperation::Intersection:
        ok = PMP::corefine_and_compute_intersection(pa.Working, pb.Working, out, np, np);
        break;
      case BooleanOperation::Difference:
        ok = PMP::corefine_and_compute_difference(pa.Working, pb.Working, out, np, np);
        break;
    }
  }
  catch (const PMP::Corefinement::Self_intersection_exception&)
  {
    throw Error(nameFirst + " " + booleanOperationName(operation) + " " + nameSecond,
      "an input mesh self-intersects where the two meshes meet");
  }
  clock.lap("corefinement");
  if (!ok)
  {
    throw Error(nameFirst + " " + booleanOperationName(operation) + " " + nameSecond,
      "the result would not be a 2-manifold (the inputs touch along an edge or a vertex "
      "only); move one input slightly");
  }

  // Round to doubles keeping the connectivity; an edge shorter than the rounding collapses to
  // a zero-area triangle, which is removed again.
  FastMesh rounded;
  if constexpr (std::is_same_v<Mesh, FastMesh>)
  {
    rounded = std::move(out);
  }
  else
  {
    rounded = toFast(out, options.ReferenceImplementation);
    clock.lap("round to doubles");
  }
  const size_t degenerate = countDegenerate(rounded);
  if (degenerate > 0)
  {
    result.RepairedResultTriangles = static_cast<vtkIdType>(degenerate);
    PMP::remove_degenerate_faces(rounded);
    rounded.collect_garbage();
  }
  result.Triangles = static_cast<vtkIdType>(rounded.number_of_faces());
  result.Closed = CGAL::is_closed(rounded);
  result.Volume = rounded.number_of_faces() > 0 ? PMP::volume(rounded) : 0.0;
  clock.lap("result checks (degenerate, closed, volume)");
  result.Mesh = toPolyData(rounded);
  clock.lap("Surface_mesh -> VTK");
  if (options.CheckResult)
  {
    // On the rounded double result, the one that is handed on.
    result.ResultChecked = true;
    result.SelfIntersecting =
      result.Triangles > 0 &&
      countSelfIntersections(
        toSurfaceMesh<FastMesh>(result.Mesh, "result", options.ReferenceImplementation),
        true,
        options.ReferenceImplementation) > 0;
    clock.lap("result self-intersection test");
  }
  // Free the large meshes inside the timed part (the exact ones hold lazy numbers).
  out = Mesh();
  pa.Working = Mesh();
  pb.Working = Mesh();
  rounded = FastMesh();
  clock.lap("free the meshes");
  result.Stages.insert(result.Stages.end(), mainStages.begin(), mainStages.end());
  result.ConvertSeconds = sumStages(result.Stages,
    { "cache lookup",
      "cache hit (copy)",
      "VTK -> Surface_mesh",
      "cache store",
      "copy to the exact kernel" });
  result.CheckSeconds = sumStages(result.Stages,
    { "closed, degenerate, orientation checks", "whole-mesh self-intersection test" });
  result.CorefineSeconds = sumStages(result.Stages, { "corefinement" });
  result.OutputSeconds = sumStages(result.Stages,
    { "round to doubles",
      "result checks (degenerate, closed, volume)",
      "Surface_mesh -> VTK",
      "result self-intersection test",
      "free the meshes" });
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
