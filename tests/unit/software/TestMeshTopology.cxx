// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1's cell traversal as flat arrays (MeshTopology) against direct counts of the cells,
// and MeshTopologyCache: built once per surface, rebuilt when the surface changes.
#include "pxMeshTopology.h"
#include "pxMeshTopologyCache.h"
#include "pxSoftwareRenderer.h"
#include "pxSoftwareTestSupport.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

using namespace parallax;

namespace
{
/**
 * In the z = 0 plane: a triangle (0 1 2), a convex quad (3 4 5 6), a concave L-shaped hexagon
 * (7..12, area 3), a strip of 5 points (13..17: 3 triangles), a line of 3 points (18 19 20)
 * and a vertex cell (21).
 */
vtkSmartPointer<vtkPolyData> mixedCells()
{
  vtkNew<vtkPoints> p;
  const double xy[][2] = { { 0, 0 },
    { 1, 0 },
    { 0, 1 }, // triangle
    { 2, 0 },
    { 3, 0 },
    { 3, 1 },
    { 2, 1 }, // quad
    { 4, 0 },
    { 6, 0 },
    { 6, 1 },
    { 5, 1 },
    { 5, 2 },
    { 4, 2 }, // L
    { 7, 0 },
    { 7, 1 },
    { 8, 0 },
    { 8, 1 },
    { 9, 0 }, // strip
    { 0, 3 },
    { 1, 3 },
    { 2, 4 },   // line
    { 5, 5 } }; // vertex
  for (const auto& q : xy)
  {
    p->InsertNextPoint(q[0], q[1], 0.0);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(p);
  vtkNew<vtkCellArray> polys, strips, lines, verts;
  const vtkIdType tri[] = { 0, 1, 2 }, quad[] = { 3, 4, 5, 6 }, ell[] = { 7, 8, 9, 10, 11, 12 };
  polys->InsertNextCell(3, tri);
  polys->InsertNextCell(4, quad);
  polys->InsertNextCell(6, ell);
  const vtkIdType strip[] = { 13, 14, 15, 16, 17 }, line[] = { 18, 19, 20 }, vert[] = { 21 };
  strips->InsertNextCell(5, strip);
  lines->InsertNextCell(3, line);
  verts->InsertNextCell(1, vert);
  poly->SetPolys(polys);
  poly->SetStrips(strips);
  poly->SetLines(lines);
  poly->SetVerts(verts);
  return poly;
}

double area(vtkPolyData* poly, const std::array<int, 3>& t)
{
  double a[3], b[3], c[3];
  poly->GetPoint(t[0], a);
  poly->GetPoint(t[1], b);
  poly->GetPoint(t[2], c);
  return 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
}

bool sameImage(vtkImageData* a, vtkImageData* b)
{
  return test::byteCount(a) == test::byteCount(b) &&
         std::memcmp(test::bytes(a), test::bytes(b), test::byteCount(a)) == 0;
}
} // namespace

TEST(MeshTopology, SurfaceWithEdgesHasEveryCellAsFlatArrays)
{
  vtkSmartPointer<vtkPolyData> poly = mixedCells();
  const MeshTopology t = MeshTopology::build(poly, Representation::SurfaceWithEdges, true);
  // n - 2 triangles per polygon, n - 2 per strip: 1 + 2 + 4 + 3.
  ASSERT_EQ(t.Triangles.size(), 10u);
  EXPECT_EQ(t.Triangles[0], (std::array<int, 3>{ 0, 1, 2 }));
  // The quad is convex: a fan from its first corner.
  EXPECT_EQ(t.Triangles[1], (std::array<int, 3>{ 3, 4, 5 }));
  EXPECT_EQ(t.Triangles[2], (std::array<int, 3>{ 3, 5, 6 }));
  // The L (concave) by ear cutting: its 4 triangles cover exactly its area 3, from its corners.
  double ell = 0;
  for (std::size_t i = 3; i < 7; ++i)
  {
    for (int k : t.Triangles[i])
    {
      EXPECT_GE(k, 7);
      EXPECT_LE(k, 12);
    }
    ell += area(poly, t.Triangles[i]);
  }
  EXPECT_NEAR(ell, 3.0, 1e-12);
  // The strip's triangles lie on its points, area 0.5 each.
  for (std::size_t i = 7; i < 10; ++i)
  {
    EXPECT_NEAR(area(poly, t.Triangles[i]), 0.5, 1e-12);
  }
  // Edges: every polygon edge and every edge of the strip's triangles, once, sorted; then the
  // line's two segments in order.
  std::set<std::pair<int, int>> edges;
  auto edge = [&](int a, int b) { edges.insert({ std::min(a, b), std::max(a, b) }); };
  for (int i = 0; i < 3; ++i)
  {
    edge(i, (i + 1) % 3);
  }
  for (int i = 0; i < 4; ++i)
  {
    edge(3 + i, 3 + (i + 1) % 4);
  }
  for (int i = 0; i < 6; ++i)
  {
    edge(7 + i, 7 + (i + 1) % 6);
  }
  for (std::size_t i = 7; i < 10; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      edge(t.Triangles[i][k], t.Triangles[i][(k + 1) % 3]);
    }
  }
  ASSERT_EQ(t.Lines.size(), edges.size() + 2);
  EXPECT_TRUE(std::equal(edges.begin(), edges.end(), t.Lines.begin()));
  EXPECT_EQ(t.Lines[edges.size()], (std::pair<int, int>{ 18, 19 }));
  EXPECT_EQ(t.Lines[edges.size() + 1], (std::pair<int, int>{ 19, 20 }));
  EXPECT_EQ(t.Points, std::vector<int>{ 21 });
}

TEST(MeshTopology, StylesAndLinesSelectWhatIsKept)
{
  vtkSmartPointer<vtkPolyData> poly = mixedCells();
  const MeshTopology withEdges = MeshTopology::build(poly, Representation::SurfaceWithEdges, true);
  const MeshTopology surface = MeshTopology::build(poly, Representation::Surface, true);
  EXPECT_EQ(surface.Triangles, withEdges.Triangles);
  // No polygon edges on a plain surface: only the line cell's segments.
  EXPECT_EQ(surface.Lines, (std::vector<std::pair<int, int>>{ { 18, 19 }, { 19, 20 } }));
  EXPECT_EQ(surface.Points, std::vector<int>{ 21 });
  const MeshTopology wire = MeshTopology::build(poly, Representation::Wireframe, true);
  EXPECT_TRUE(wire.Triangles.empty());
  EXPECT_EQ(wire.Lines, withEdges.Lines);
  const MeshTopology points = MeshTopology::build(poly, Representation::Points, true);
  EXPECT_TRUE(points.Triangles.empty());
  ASSERT_EQ(points.Points.size(), 22u);
  EXPECT_EQ(points.Points[5], 5);
  const MeshTopology noLines = MeshTopology::build(poly, Representation::SurfaceWithEdges, false);
  EXPECT_EQ(noLines.Triangles, withEdges.Triangles);
  EXPECT_TRUE(noLines.Lines.empty());
  EXPECT_TRUE(noLines.Points.empty());
  EXPECT_TRUE(MeshTopology::build(nullptr, Representation::Surface, true).Triangles.empty());
  vtkNew<vtkPolyData> empty;
  EXPECT_TRUE(MeshTopology::build(empty, Representation::Surface, true).Triangles.empty());
}

TEST(MeshTopologyCache, BuiltOncePerSurfaceAndRebuiltWhenItChanges)
{
  MeshTopologyCache& cache = MeshTopologyCache::instance();
  cache.clear();
  const std::size_t builds0 = cache.builds();
  SoftwareMesh a = test::sphereMesh(1.0, 16, 8);
  SoftwareMesh b = a; // the same surface twice (two nodes with one source)
  b.World = Transform::fromTRS({ 2, 0, 0 }, { 0, 0, 0 }, { 1, 1, 1 });
  SoftwareMesh c = test::sphereMesh(0.5, 12, 6, Transform::fromTRS({ -2, 0, 0 }, {}, { 1, 1, 1 }));
  const std::vector<SoftwareMesh> meshes{ a, b, c };
  const SoftwareCamera cam = test::lookAtCamera({ 0, 0, 8 }, { 0, 0, 0 }, 40, 160, 90, 1, 20);
  SoftwareOptions o;
  o.Threads = 2;
  const SoftwareFrame first = SoftwareRenderer::render(meshes, cam, o);
  // Two surfaces, so two traversals; the shared one once.
  EXPECT_EQ(cache.builds() - builds0, 2u);
  EXPECT_EQ(cache.size(), 2u);
  const SoftwareFrame second = SoftwareRenderer::render(meshes, cam, o);
  EXPECT_EQ(cache.builds() - builds0, 2u) << "a repeated frame traversed cells again";
  EXPECT_TRUE(sameImage(first.Image, second.Image));
  // Another representation of the same surface is another entry.
  std::vector<SoftwareMesh> wire = meshes;
  wire[2].Look.Style = Representation::Wireframe;
  SoftwareRenderer::render(wire, cam, o);
  EXPECT_EQ(cache.builds() - builds0, 3u);
  EXPECT_EQ(cache.size(), 3u);

  // Moving c's points changes its MTime: rebuilt, and the image is that of a fresh traversal.
  vtkPoints* pts = c.Surface->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    pts->SetPoint(i, p[0] * 1.5, p[1], p[2]);
  }
  pts->Modified();
  const SoftwareFrame moved = SoftwareRenderer::render(meshes, cam, o);
  EXPECT_EQ(cache.builds() - builds0, 4u);
  EXPECT_FALSE(sameImage(first.Image, moved.Image));
  o.CacheTopology = false;
  const SoftwareFrame fresh = SoftwareRenderer::render(meshes, cam, o);
  EXPECT_EQ(cache.builds() - builds0, 4u) << "CacheTopology off must not fill the cache";
  EXPECT_TRUE(sameImage(moved.Image, fresh.Image));

  // New cells (a different topology on the same surface object) are picked up as well.
  vtkNew<vtkCellArray> one;
  const vtkIdType tri[] = { 0, 1, 2 };
  one->InsertNextCell(3, tri);
  vtkSmartPointer<vtkPolyData> copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(a.Surface);
  const std::shared_ptr<const MeshTopology> before = cache.get(copy, Representation::Surface, true);
  EXPECT_EQ(before->Triangles.size(),
    MeshTopology::build(a.Surface, Representation::Surface, true).Triangles.size());
  copy->SetPolys(one);
  const std::shared_ptr<const MeshTopology> after = cache.get(copy, Representation::Surface, true);
  EXPECT_EQ(after->Triangles.size(), 1u);
}

TEST(MeshTopologyCache, DeletedSurfacesAreDropped)
{
  MeshTopologyCache& cache = MeshTopologyCache::instance();
  cache.clear();
  {
    SoftwareMesh gone = test::sphereMesh(1.0, 8, 4);
    cache.get(gone.Surface, Representation::Surface, true);
    EXPECT_EQ(cache.size(), 1u);
  } // the surface is deleted here
  SoftwareMesh kept = test::sphereMesh(1.0, 10, 5);
  // A new surface is never given the old entry, even at a reused address.
  EXPECT_EQ(cache.find(kept.Surface, Representation::Surface, true), nullptr);
  cache.get(kept.Surface, Representation::Surface, true);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_NE(cache.find(kept.Surface, Representation::Surface, true), nullptr);
}
