// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMeshTopology.h"

#include "pxBackfaceCuller.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkTriangleStrip.h>

#include <algorithm>

namespace parallax
{
namespace
{
inline double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** Triangles of a polygon cell: a fan when convex, VTK's ear cutting otherwise. */
void triangulate(vtkPoints* points,
  vtkIdType n,
  const vtkIdType* ids,
  std::vector<std::array<int, 3>>& out)
{
  if (n < 3)
  {
    return;
  }
  if (n == 3)
  {
    out.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
    return;
  }
  std::vector<Vec3> p(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(ids[i], p[static_cast<std::size_t>(i)].data());
  }
  // Newell normal, then convexity: every corner turns the same way.
  Vec3 nn{ 0, 0, 0 };
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    nn[0] += (a[1] - b[1]) * (a[2] + b[2]);
    nn[1] += (a[2] - b[2]) * (a[0] + b[0]);
    nn[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  bool convex = true;
  for (std::size_t i = 0; i < p.size() && convex; ++i)
  {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    const Vec3& c = p[(i + 2) % p.size()];
    const Vec3 turn = BackfaceCuller::polygonNormal(a, b, c);
    convex = dot(turn, nn) >= 0.0;
  }
  if (!convex)
  {
    vtkNew<vtkPolygon> polygon;
    polygon->GetPointIds()->SetNumberOfIds(n);
    polygon->GetPoints()->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      polygon->GetPointIds()->SetId(i, ids[i]);
      polygon->GetPoints()->SetPoint(i, p[static_cast<std::size_t>(i)].data());
    }
    vtkNew<vtkIdList> tris;
    if (polygon->Triangulate(tris) && tris->GetNumberOfIds() % 3 == 0 && tris->GetNumberOfIds() > 0)
    {
      for (vtkIdType t = 0; t < tris->GetNumberOfIds(); t += 3)
      {
        std::array<int, 3> tri;
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType local = tris->GetId(t + k);
          tri[k] = static_cast<int>(local >= 0 && local < n ? ids[local] : local);
        }
        out.push_back(tri);
      }
      return;
    }
  }
  for (vtkIdType i = 1; i + 1 < n; ++i)
  {
    out.push_back(
      { static_cast<int>(ids[0]), static_cast<int>(ids[i]), static_cast<int>(ids[i + 1]) });
  }
}
} // namespace

MeshTopology MeshTopology::build(vtkPolyData* poly, Representation style, bool lines)
{
  MeshTopology m;
  vtkPoints* points = poly ? poly->GetPoints() : nullptr;
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return m;
  }
  const vtkIdType np = points->GetNumberOfPoints();
  // Cells: polygons (triangulated) and strips become triangles; lines and vertices stay.
  const vtkIdType* ids = nullptr;
  vtkIdType n = 0;
  std::vector<std::pair<int, int>> edges;
  const bool wantEdges =
    lines && (style == Representation::SurfaceWithEdges || style == Representation::Wireframe);
  const bool wantTriangles = style != Representation::Wireframe && style != Representation::Points;
  // A polygon's triangles (unless only its edges or points are drawn) and its edges.
  auto addCell = [&](vtkIdType count, const vtkIdType* cellIds)
  {
    if (wantTriangles)
    {
      triangulate(points, count, cellIds, m.Triangles);
    }
    if (wantEdges)
    {
      for (vtkIdType i = 0; i < count; ++i)
      {
        const int a = static_cast<int>(cellIds[i]), b = static_cast<int>(cellIds[(i + 1) % count]);
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  };
  vtkCellArray* polys = poly->GetPolys();
  if (wantTriangles)
  {
    m.Triangles.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()));
  }
  auto cells = vtk::TakeSmartPointer(polys->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(n, ids);
    addCell(n, ids);
  }
  vtkCellArray* strips = poly->GetStrips();
  if (strips->GetNumberOfCells() > 0)
  {
    vtkNew<vtkCellArray> tris;
    auto stripCells = vtk::TakeSmartPointer(strips->NewIterator());
    for (stripCells->GoToFirstCell(); !stripCells->IsDoneWithTraversal();
         stripCells->GoToNextCell())
    {
      stripCells->GetCurrentCell(n, ids);
      vtkTriangleStrip::DecomposeStrip(static_cast<int>(n), ids, tris);
    }
    auto triCells = vtk::TakeSmartPointer(tris->NewIterator());
    for (triCells->GoToFirstCell(); !triCells->IsDoneWithTraversal(); triCells->GoToNextCell())
    {
      triCells->GetCurrentCell(n, ids);
      addCell(n, ids);
    }
  }
  // Each edge once, in (smaller, larger) order.
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  m.Lines = std::move(edges);
  if (lines)
  {
    auto lineCells = vtk::TakeSmartPointer(poly->GetLines()->NewIterator());
    for (lineCells->GoToFirstCell(); !lineCells->IsDoneWithTraversal(); lineCells->GoToNextCell())
    {
      lineCells->GetCurrentCell(n, ids);
      for (vtkIdType i = 0; i + 1 < n; ++i)
      {
        m.Lines.emplace_back(static_cast<int>(ids[i]), static_cast<int>(ids[i + 1]));
      }
    }
    auto vertCells = vtk::TakeSmartPointer(poly->GetVerts()->NewIterator());
    for (vertCells->GoToFirstCell(); !vertCells->IsDoneWithTraversal(); vertCells->GoToNextCell())
    {
      vertCells->GetCurrentCell(n, ids);
      for (vtkIdType i = 0; i < n; ++i)
      {
        m.Points.push_back(static_cast<int>(ids[i]));
      }
    }
    if (style == Representation::Points)
    {
      m.Points.clear();
      for (vtkIdType i = 0; i < np; ++i)
      {
        m.Points.push_back(static_cast<int>(i));
      }
    }
  }
  return m;
}
} // namespace parallax
