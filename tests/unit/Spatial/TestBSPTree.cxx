// SPDX-License-Identifier: GPL-3.0-or-later
// BSP trees: exact painter's order from random eyes (checked pairwise along rays), kept
// fragments, the depth-sort filter, and vtkDepthSortPolyData's centroid order for contrast.
#include "pxBSPTree.h"
#include "pxError.h"
#include "vtkPxBSPDepthSortFilter.h"
#include "vtkPxBSPTree.h"

#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDepthSortPolyData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace parallax;

namespace
{
using V3 = std::array<double, 3>;
using Polygon = std::vector<V3>;

V3 sub(const V3& a, const V3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
V3 cross(const V3& a, const V3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** Ray eye + t (p - eye) against triangle (a, b, c): t, or -1 when it misses. */
double rayHit(const V3& eye, const V3& dir, const V3& a, const V3& b, const V3& c)
{
  const V3 e1 = sub(b, a);
  const V3 e2 = sub(c, a);
  const V3 h = cross(dir, e2);
  const double det = dot(e1, h);
  if (std::abs(det) < 1e-14)
  {
    return -1;
  }
  const V3 s = sub(eye, a);
  const double u = dot(s, h) / det;
  const V3 q = cross(s, e1);
  const double v = dot(dir, q) / det;
  // Strictly inside: hits on shared edges of fragments are not occlusion.
  if (u <= 1e-9 || v <= 1e-9 || u + v >= 1 - 1e-9)
  {
    return -1;
  }
  return dot(e2, q) / det;
}

/**
 * Violations of the painter's order: sample points of each polygon, and for every polygon
 * drawn after it, a hit farther along the eye ray than the sample (a later polygon that is
 * behind an earlier one would be painted over it).
 */
int painterViolations(const std::vector<Polygon>& order, const V3& eye)
{
  int violations = 0;
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const Polygon& pi = order[i];
    V3 centre{ 0, 0, 0 };
    for (const V3& v : pi)
    {
      for (int k = 0; k < 3; ++k)
      {
        centre[static_cast<std::size_t>(k)] +=
          v[static_cast<std::size_t>(k)] / static_cast<double>(pi.size());
      }
    }
    std::vector<V3> samples{ centre };
    for (const V3& v : pi)
    {
      samples.push_back({ 0.7 * centre[0] + 0.3 * v[0],
        0.7 * centre[1] + 0.3 * v[1],
        0.7 * centre[2] + 0.3 * v[2] });
    }
    for (const V3& p : samples)
    {
      const V3 dir = sub(p, eye);
      for (std::size_t j = i + 1; j < order.size(); ++j)
      {
        const Polygon& pj = order[j];
        for (std::size_t k = 1; k + 1 < pj.size(); ++k)
        {
          const double t = rayHit(eye, dir, pj[0], pj[k], pj[k + 1]);
          if (t > 1 + 1e-5)
          {
            ++violations;
          }
        }
      }
    }
  }
  return violations;
}

/** Random, large triangles in the unit cube: they interpenetrate everywhere. */
TriangleMesh randomSoup(int count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  TriangleMesh m;
  for (int t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      m.Points.insert(m.Points.end(), { u(rng), u(rng), u(rng) });
      m.Triangles.push_back(static_cast<std::int64_t>(3 * t + k));
    }
  }
  return m;
}

std::vector<Polygon> orderedPolygons(const BSPTree& tree, const V3& eye)
{
  std::vector<std::uint32_t> order;
  tree.backToFront(eye.data(), order);
  std::vector<Polygon> out;
  for (std::uint32_t f : order)
  {
    const auto& fr = tree.fragments()[f];
    out.emplace_back(
      tree.vertices().begin() + fr.First, tree.vertices().begin() + fr.First + fr.Count);
  }
  return out;
}

/** Two triangles per cell of an (n + 1) x (n + 1) grid of points that starts at point base. */
void appendGridTriangles(TriangleMesh& m, std::int64_t base, int n)
{
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const std::int64_t a = base + i * (n + 1) + j;
      const std::int64_t b = a + n + 1;
      m.Triangles.insert(m.Triangles.end(), { a, b, a + 1 });
      m.Triangles.insert(m.Triangles.end(), { a + 1, b, b + 1 });
    }
  }
}

/** The back-to-front order from eye covers every fragment and has no painter's violation. */
void expectExactOrderFrom(const BSPTree& tree, const V3& eye, const std::string& what = {})
{
  const auto order = orderedPolygons(tree, eye);
  ASSERT_EQ(order.size(), tree.nodeFragments().size());
  EXPECT_EQ(painterViolations(order, eye), 0)
    << what << "eye " << eye[0] << " " << eye[1] << " " << eye[2];
}

double area(const Polygon& p)
{
  V3 n{ 0, 0, 0 };
  for (std::size_t k = 1; k + 1 < p.size(); ++k)
  {
    const V3 c = cross(sub(p[k], p[0]), sub(p[k + 1], p[0]));
    n = { n[0] + c[0], n[1] + c[1], n[2] + c[2] };
  }
  return 0.5 * std::sqrt(dot(n, n));
}

vtkSmartPointer<vtkPolyData> polyOf(const TriangleMesh& m)
{
  vtkNew<vtkPoints> pts;
  for (std::size_t i = 0; i < m.numberOfPoints(); ++i)
  {
    pts->InsertNextPoint(&m.Points[3 * i]);
  }
  vtkNew<vtkCellArray> tris;
  for (std::size_t t = 0; t < m.numberOfTriangles(); ++t)
  {
    const vtkIdType ids[3] = { m.Triangles[3 * t], m.Triangles[3 * t + 1], m.Triangles[3 * t + 2] };
    tris->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetPolys(tris);
  return poly;
}
} // namespace

TEST(BSPTree, PainterOrderIsExactFromRandomEyes)
{
  const TriangleMesh soup = randomSoup(40, 17);
  BSPTree tree;
  tree.build(soup);
  EXPECT_GT(tree.numberOfSplitPolygons(), 0); // interpenetrating: splits are unavoidable
  EXPECT_GT(tree.nodeFragments().size(), soup.numberOfTriangles());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2, 3);
  for (int e = 0; e < 40; ++e)
  {
    // Eyes outside and inside the cloud of triangles.
    const V3 eye =
      e % 4 == 0 ? V3{ 0.2 + 0.6 * u(rng) / 5, 0.5, 0.45 } : V3{ u(rng), u(rng), u(rng) };
    expectExactOrderFrom(tree, eye);
  }
}

TEST(BSPTree, FragmentsTileTheirSourceTriangles)
{
  const TriangleMesh soup = randomSoup(60, 3);
  BSPTree tree;
  tree.build(soup);
  std::vector<double> pieces(soup.numberOfTriangles(), 0.0);
  std::vector<int> count(soup.numberOfTriangles(), 0);
  for (std::uint32_t f : tree.nodeFragments())
  {
    const auto& fr = tree.fragments()[f];
    pieces[static_cast<std::size_t>(fr.Source)] += area(
      Polygon(tree.vertices().begin() + fr.First, tree.vertices().begin() + fr.First + fr.Count));
    ++count[static_cast<std::size_t>(fr.Source)];
  }
  std::int64_t split = 0;
  for (std::size_t t = 0; t < soup.numberOfTriangles(); ++t)
  {
    const double* p = &soup.Points[9 * t];
    const double whole = area({ { p[0], p[1], p[2] }, { p[3], p[4], p[5] }, { p[6], p[7], p[8] } });
    EXPECT_NEAR(pieces[t], whole, 1e-9 * std::max(1.0, whole)) << "triangle " << t;
    split += count[t] > 1;
  }
  EXPECT_EQ(split, tree.numberOfSplitPolygons());
}

TEST(BSPTree, ConvexSurfaceNeedsNoSplitsWithoutFreePlanes)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(10);
  sphere->Update();
  vtkNew<vtkPxBSPTree> tree;
  tree->FreePlanesOff();
  tree->SetClusterBelow(0);
  ASSERT_TRUE(tree->BuildTree(sphere->GetOutput()));
  // Every polygon of a convex surface is behind all the others: no splits, a chain.
  EXPECT_EQ(tree->GetNumberOfSplitPolygons(), 0);
  EXPECT_EQ(tree->GetNumberOfFragments(), tree->GetNumberOfInputPolygons());
  EXPECT_EQ(tree->GetDepth(), tree->GetNumberOfNodes());
  // With free planes the tree is shallow and the fragments stay few.
  vtkNew<vtkSphereSource> fine;
  fine->SetThetaResolution(128);
  fine->SetPhiResolution(64);
  fine->Update();
  vtkNew<vtkPxBSPTree> balanced;
  ASSERT_TRUE(balanced->BuildTree(fine->GetOutput()));
  EXPECT_LT(balanced->GetDepth(), balanced->GetNumberOfInputPolygons() / 10);
  EXPECT_LE(balanced->GetNumberOfFragments(), 3 * balanced->GetNumberOfInputPolygons() / 2);
  const double eye[3] = { 0.1, 0.2, 3 };
  vtkNew<vtkIdList> order;
  balanced->BackToFront(eye, order);
  EXPECT_EQ(order->GetNumberOfIds(), balanced->GetNumberOfFragments());
}

namespace
{
TriangleMesh sphereMesh(double cx, double cy, double cz, double r, int theta, int phi)
{
  vtkNew<vtkSphereSource> s;
  s->SetCenter(cx, cy, cz);
  s->SetRadius(r);
  s->SetThetaResolution(theta);
  s->SetPhiResolution(phi);
  s->Update();
  vtkPolyData* p = s->GetOutput();
  TriangleMesh m;
  for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i)
  {
    const double* x = p->GetPoint(i);
    m.Points.insert(m.Points.end(), { x[0], x[1], x[2] });
  }
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (p->GetPolys()->InitTraversal(); p->GetPolys()->GetNextCell(npts, pts);)
  {
    m.Triangles.insert(m.Triangles.end(), { pts[0], pts[1], pts[2] });
  }
  return m;
}

void append(TriangleMesh& to, const TriangleMesh& from)
{
  const auto offset = static_cast<std::int64_t>(to.numberOfPoints());
  to.Points.insert(to.Points.end(), from.Points.begin(), from.Points.end());
  for (std::int64_t id : from.Triangles)
  {
    to.Triangles.push_back(id + offset);
  }
}
} // namespace

TEST(BSPTree, ConvexClustersKeepThePaintersOrder)
{
  // Two interpenetrating spheres (convex pieces: clusters), a small one inside the first
  // (seen from inside the big one: a concave cluster) and a few random triangles.
  TriangleMesh m = sphereMesh(0, 0, 0, 0.5, 14, 9);
  append(m, sphereMesh(0.45, 0.1, 0.05, 0.35, 12, 8));
  append(m, sphereMesh(-0.2, 0.05, 0.0, 0.1, 8, 6));
  append(m, randomSoup(8, 23));
  BSPTree::Options options;
  BSPTree tree;
  tree.build(m, options);
  EXPECT_GT(tree.numberOfClusters(), 0u);
  EXPECT_GT(tree.numberOfClusterFragments(), m.numberOfTriangles() / 4);
  // Clusters save fragments against the same search without them, compared without
  // separators (with them, on this small mesh the tree with clusters was not the smaller one).
  options.SeparatorBelow = 0;
  BSPTree withClusters;
  withClusters.build(m, options);
  options.ClusterBelow = 0;
  BSPTree plain;
  plain.build(m, options);
  EXPECT_EQ(plain.numberOfClusters(), 0u);
  EXPECT_LT(withClusters.nodeFragments().size(), plain.nodeFragments().size());
  std::size_t inClusters = 0;
  for (const auto& node : tree.nodes())
  {
    if (node.Cluster)
    {
      inClusters += node.Count;
      EXPECT_EQ(node.Front, -1);
      EXPECT_EQ(node.Back, -1);
      // Every fragment has the rest of its cluster on the positive side of its plane (within
      // the tolerance, 1e-6 of the diagonal, which is below 2.5 here).
      for (std::uint32_t a = node.First; a < node.First + node.Count; ++a)
      {
        const auto& p = tree.clusterPlanes()[a];
        for (std::uint32_t b = node.First; b < node.First + node.Count; ++b)
        {
          const auto& fr = tree.fragments()[tree.nodeFragments()[b]];
          for (std::uint32_t k = 0; k < fr.Count; ++k)
          {
            const V3& v = tree.vertices()[fr.First + k];
            EXPECT_GE(p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + p[3], -3e-6); // tolerance
          }
        }
      }
    }
  }
  EXPECT_EQ(inClusters, tree.numberOfClusterFragments());
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int e = 0; e < 30; ++e)
  {
    // Outside everything, inside the big sphere (around the small one), inside the overlap.
    const V3 eye = e % 3 == 0   ? V3{ -0.35, 0.2 + 0.01 * e, 0.1 }
                   : e % 3 == 1 ? V3{ 0.3, 0.05, 0.02 * e - 0.3 }
                                : V3{ u(rng), u(rng), u(rng) };
    expectExactOrderFrom(tree, eye);
  }
}

TEST(BSPTree, DepthSortFilterIsExactWhereCentroidSortingFails)
{
  // Two long triangles crossing each other: whichever is drawn first, part of it is in
  // front of the other. Centroid sorting cannot order them; the BSP splits one.
  TriangleMesh m;
  m.Points = { -1,
    0,
    0,
    1,
    0,
    0,
    0,
    0.2,
    3, // lies near y = 0 and leans towards +z
    -1,
    -0.5,
    1.5,
    1,
    -0.5,
    1.5,
    0,
    1.5,
    1.4 };
  m.Triangles = { 0, 1, 2, 3, 4, 5 };
  auto poly = polyOf(m);
  vtkNew<vtkIntArray> tag;
  tag->SetName("tag");
  tag->InsertNextValue(10);
  tag->InsertNextValue(20);
  poly->GetCellData()->AddArray(tag);

  vtkNew<vtkPxBSPDepthSortFilter> bsp;
  bsp->SetInputData(poly);
  vtkNew<vtkDepthSortPolyData> centroid;
  centroid->SetInputData(poly);
  centroid->SetDirectionToSpecifiedVector();
  centroid->SetDepthSortModeToParametricCenter();
  int centroidFailures = 0;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int e = 0; e < 60; ++e)
  {
    const V3 eye{ u(rng), u(rng), u(rng) };
    bsp->SetEyePosition(eye.data());
    bsp->Update();
    vtkPolyData* out = bsp->GetOutput();
    std::vector<Polygon> order;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      out->GetCellPoints(c, npts, pts);
      Polygon p;
      for (vtkIdType k = 0; k < npts; ++k)
      {
        const double* x = out->GetPoint(pts[k]);
        p.push_back({ x[0], x[1], x[2] });
      }
      order.push_back(p);
      // Cell data follows the source cell.
      const vtkIdType source =
        static_cast<vtkIdType>(out->GetCellData()->GetArray("SourceCellId")->GetTuple1(c));
      EXPECT_EQ(out->GetCellData()->GetArray("tag")->GetTuple1(c), source == 0 ? 10 : 20);
    }
    EXPECT_EQ(painterViolations(order, eye), 0);

    // vtkDepthSortPolyData, far to near along the view direction towards the scene centre.
    const V3 centre{ 0, 0.3, 1.5 };
    const V3 dir = sub(centre, eye);
    centroid->SetOrigin(eye[0], eye[1], eye[2]);
    centroid->SetVector(dir[0], dir[1], dir[2]);
    centroid->Update();
    vtkPolyData* sorted = centroid->GetOutput();
    std::vector<Polygon> corder;
    for (vtkIdType c = 0; c < sorted->GetNumberOfCells(); ++c)
    {
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      sorted->GetCellPoints(c, npts, pts);
      Polygon p;
      for (vtkIdType k = 0; k < npts; ++k)
      {
        const double* x = sorted->GetPoint(pts[k]);
        p.push_back({ x[0], x[1], x[2] });
      }
      corder.push_back(p);
    }
    centroidFailures += painterViolations(corder, eye) > 0;
  }
  EXPECT_GT(centroidFailures, 10); // interpenetration defeats any order of whole triangles
  EXPECT_GT(bsp->GetTree()->GetNumberOfSplitPolygons(), 0);
}

TEST(BSPTree, CameraChangeReusesTheTree)
{
  const TriangleMesh soup = randomSoup(30, 8);
  auto poly = polyOf(soup);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(5, 0, 0);
  vtkNew<vtkPxBSPDepthSortFilter> bsp;
  bsp->SetInputData(poly);
  bsp->SetCamera(camera);
  bsp->Update();
  const vtkMTimeType built = bsp->GetTree()->GetMTime();
  const vtkIdType cells = bsp->GetOutput()->GetNumberOfCells();
  EXPECT_GE(cells, 30);
  camera->SetPosition(0, 5, 0);
  bsp->Update();
  EXPECT_EQ(bsp->GetTree()->GetMTime(), built);
  EXPECT_EQ(bsp->GetOutput()->GetNumberOfCells(), cells);
  bsp->GetTree()->SetSplitWeight(1.0); // a new parameter rebuilds
  bsp->Update();
  EXPECT_GT(bsp->GetTree()->GetMTime(), built);
}

TEST(BSPTree, BadInputIsAnError)
{
  TriangleMesh m;
  m.Points = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  m.Triangles = { 0, 1, 7 };
  BSPTree tree;
  EXPECT_THROW(tree.build(m), Error);
  m.Points[4] = std::nan("");
  m.Triangles = { 0, 1, 2 };
  EXPECT_THROW(tree.build(m), Error);
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkPoints> pts;
  empty->SetPoints(pts);
  vtkNew<vtkPxBSPTree> vtree;
  testing::internal::CaptureStderr();
  EXPECT_FALSE(vtree->BuildTree(empty));
  testing::internal::GetCapturedStderr();
  EXPECT_NE(vtree->GetErrorMessage().find("no polygons"), std::string::npos);
}

namespace
{
/**
 * Brute force: the score W * spanning + |front - back| of plane p over the triangles of m
 * (vertices within tol of the plane count as on it, as in the tree).
 */
double bruteScore(const TriangleMesh& m,
  const std::array<double, 4>& p,
  double w,
  double tol,
  std::size_t* front = nullptr,
  std::size_t* back = nullptr)
{
  std::size_t f = 0;
  std::size_t b = 0;
  std::size_t s = 0;
  for (std::size_t t = 0; t < m.numberOfTriangles(); ++t)
  {
    bool pos = false;
    bool neg = false;
    for (std::size_t k = 0; k < 3; ++k)
    {
      const double* v = &m.Points[3 * static_cast<std::size_t>(m.Triangles[3 * t + k])];
      const double d = p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + p[3];
      pos |= d > tol;
      neg |= d < -tol;
    }
    f += pos && !neg;
    b += neg && !pos;
    s += pos && neg;
  }
  if (front)
  {
    *front = f;
  }
  if (back)
  {
    *back = b;
  }
  return w * static_cast<double>(s) + std::abs(static_cast<double>(f) - static_cast<double>(b));
}

/** Triangle t's vertices (into v) and its plane with unit normal, (n, -n . v0). */
std::array<double, 4> trianglePlane(const TriangleMesh& m, std::size_t t, V3 (&v)[3])
{
  for (std::size_t k = 0; k < 3; ++k)
  {
    const double* x = &m.Points[3 * static_cast<std::size_t>(m.Triangles[3 * t + k])];
    v[k] = { x[0], x[1], x[2] };
  }
  V3 n = cross(sub(v[1], v[0]), sub(v[2], v[0]));
  const double len = std::sqrt(dot(n, n));
  n = { n[0] / len, n[1] / len, n[2] / len };
  return { n[0], n[1], n[2], -dot(n, v[0]) };
}

/** Brute force: the least score over every polygon's plane and every axis plane through a vertex.
 */
double bruteBest(const TriangleMesh& m, double w, double tol)
{
  double best = std::numeric_limits<double>::max();
  for (std::size_t t = 0; t < m.numberOfTriangles(); ++t)
  {
    V3 v[3];
    best = std::min(best, bruteScore(m, trianglePlane(m, t, v), w, tol));
    for (std::size_t k = 0; k < 3; ++k)
    {
      for (std::size_t a = 0; a < 3; ++a)
      {
        std::array<double, 4> p{ 0, 0, 0, -v[k][a] };
        p[a] = 1;
        std::size_t front = 0;
        std::size_t back = 0;
        const double s = bruteScore(m, p, w, tol, &front, &back);
        if (front > 0 && back > 0)
        {
          best = std::min(best, s);
        }
      }
    }
  }
  return best;
}
} // namespace

TEST(BSPTree, SweptFreePlanesAreTheBestAxisPlanesThroughAVertex)
{
  // Small nodes score every polygon plane and sweep every axis-plane offset exactly, so the
  // root's plane has the least score found by brute force over all polygon planes and all
  // axis planes through a vertex (the sweep stops early at a score of 1 or less). The
  // quantile planes of the previous heuristic miss it on some of the sets. Without separators
  // (which end the search at a polygon plane that splits nothing and is balanced within the
  // split weight, see SeparatorsScoreEveryPolygonPlaneOfFewSplits).
  BSPTree::Options options;
  options.ClusterBelow = 0;
  options.SeparatorBelow = 0;
  options.PowerBelow = 0; // the root's plane, not a power leaf
  options.PrincipalPlanes = false;
  BSPTree::Options quantiles = options;
  quantiles.SweepPlanes = false;
  int quantilesWorse = 0;
  for (unsigned seed = 1; seed <= 40; ++seed)
  {
    TriangleMesh m;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (int t = 0; t < 7; ++t)
    {
      // Small triangles scattered in the unit cube: many planes between them split none.
      const V3 c{ u(rng), u(rng), u(rng) };
      for (int k = 0; k < 3; ++k)
      {
        m.Points.insert(
          m.Points.end(), { c[0] + 0.2 * u(rng), c[1] + 0.2 * u(rng), c[2] + 0.2 * u(rng) });
        m.Triangles.push_back(static_cast<std::int64_t>(3 * t + k));
      }
    }
    double lo[3] = { 1e9, 1e9, 1e9 };
    double hi[3] = { -1e9, -1e9, -1e9 };
    for (std::size_t i = 0; i < m.Points.size(); ++i)
    {
      lo[i % 3] = std::min(lo[i % 3], m.Points[i]);
      hi[i % 3] = std::max(hi[i % 3], m.Points[i]);
    }
    const double diagonal =
      std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                (hi[2] - lo[2]) * (hi[2] - lo[2]));
    const double tol = options.Tolerance * diagonal;
    const double best = bruteBest(m, options.SplitWeight, tol);
    BSPTree tree;
    tree.build(m, options);
    const double root = bruteScore(m, tree.nodes()[0].Plane, options.SplitWeight, tol);
    if (best > 1)
    {
      EXPECT_EQ(root, best) << "seed " << seed;
    }
    else
    {
      EXPECT_LE(root, 1.0) << "seed " << seed;
    }
    BSPTree old;
    old.build(m, quantiles);
    quantilesWorse += bruteScore(m, old.nodes()[0].Plane, options.SplitWeight, tol) > root;
  }
  EXPECT_GT(quantilesWorse, 0);
}

namespace
{
/** Two noisy wavy sheets 0.02 apart: the faces of a thin, twisted curved shell. */
TriangleMesh twistedShell(std::mt19937& rng)
{
  TriangleMesh m;
  const int n = 14;
  std::uniform_real_distribution<double> noise(-1, 1);
  for (int sheet = 0; sheet < 2; ++sheet)
  {
    const auto base = static_cast<std::int64_t>(m.numberOfPoints());
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; j <= n; ++j)
      {
        // A twisted half cylinder of radius 0.5 and 0.52, with noise.
        const double h = static_cast<double>(j) / n;
        const double theta = 3.1 * static_cast<double>(i) / n + 0.8 * h;
        const double r = 0.5 + 0.02 * sheet + 0.004 * noise(rng);
        m.Points.insert(m.Points.end(), { r * std::cos(theta), r * std::sin(theta), h });
      }
    }
    appendGridTriangles(m, base, n);
  }
  return m;
}
} // namespace

TEST(BSPTree, SweepPlanesKeepThePaintersOrderOnAThinShell)
{
  // Two noisy wavy sheets 0.02 apart (the two faces of a thin curved shell, like a scanned
  // turbine blade): the order stays exact from eyes around and between them (with and without
  // power leaves), and without power leaves the tree needs fewer fragments than with the
  // quantile planes.
  std::mt19937 rng(11);
  const TriangleMesh m = twistedShell(rng);
  BSPTree::Options sweep;
  sweep.PowerBelow = 0;
  BSPTree tree;
  tree.build(m, sweep);
  BSPTree::Options quantiles = sweep;
  quantiles.SweepPlanes = false;
  quantiles.PrincipalPlanes = false;
  quantiles.SplitWeight = 8;
  BSPTree old;
  old.build(m, quantiles);
  EXPECT_LT(tree.nodeFragments().size(), old.nodeFragments().size());
  BSPTree withPower;
  withPower.build(m);
  std::uniform_real_distribution<double> u(-1, 2);
  for (int e = 0; e < 9; ++e)
  {
    // Between the sheets, and around them.
    const double a = 0.3 + 0.2 * e;
    const V3 eye = e % 3 == 0 ? V3{ 0.51 * std::cos(a), 0.51 * std::sin(a), 0.05 * e }
                              : V3{ u(rng), u(rng), u(rng) };
    expectExactOrderFrom(tree, eye);
    expectExactOrderFrom(withPower, eye, "power leaves ");
  }
}

namespace
{
/** The twisted shell plus a saddle: connected, curved surfaces (shell noise from seed 11). */
TriangleMesh shellAndSaddle()
{
  std::mt19937 shellNoise(11);
  TriangleMesh m = twistedShell(shellNoise);
  const int n = 16;
  const auto base = static_cast<std::int64_t>(m.numberOfPoints());
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      const double x = 2.0 * i / n - 1;
      const double y = 2.0 * j / n - 1;
      m.Points.insert(m.Points.end(), { 0.4 * x, 0.4 * y - 1.2, 0.5 + 0.3 * (x * x - y * y) });
    }
  }
  appendGridTriangles(m, base, n);
  return m;
}

/** The fragments of each input triangle add up to its area. */
void expectTiling(const BSPTree& tree, const TriangleMesh& m, const std::string& what)
{
  std::vector<double> pieces(m.numberOfTriangles(), 0.0);
  for (std::uint32_t f : tree.nodeFragments())
  {
    const auto& fr = tree.fragments()[f];
    pieces[static_cast<std::size_t>(fr.Source)] += area(
      Polygon(tree.vertices().begin() + fr.First, tree.vertices().begin() + fr.First + fr.Count));
  }
  for (std::size_t t = 0; t < m.numberOfTriangles(); ++t)
  {
    Polygon whole;
    for (int k = 0; k < 3; ++k)
    {
      const auto i = static_cast<std::size_t>(m.Triangles[3 * t + static_cast<std::size_t>(k)]);
      whole.push_back({ m.Points[3 * i], m.Points[3 * i + 1], m.Points[3 * i + 2] });
    }
    EXPECT_NEAR(pieces[t], area(whole), 1e-9) << what << "triangle " << t;
  }
}
} // namespace

TEST(BSPTree, PeelChainsKeepThePaintersOrderAndSplitNothing)
{
  // The twisted shell plus a saddle: connected, curved surfaces, on which many nodes peel one
  // polygon at a time (its plane has all the others on one side). With peel chains the order
  // stays exact, the fragments tile their triangles, and every node with one child (a peel)
  // has its whole subtree on that child's side (checked by brute force on the vertices).
  const TriangleMesh m = shellAndSaddle();
  for (bool peel : { true, false })
  {
    BSPTree::Options options;
    options.PeelChains = peel;
    options.PowerBelow = 0; // power leaves would take these nodes whole
    BSPTree tree;
    tree.build(m, options);
    expectTiling(tree, m, "peel " + std::to_string(peel) + " ");
    // One-child nodes: the subtree's vertices on the child's side (tolerance 1e-6 of the
    // diagonal, about 2e-6 here).
    const auto& nodes = tree.nodes();
    std::size_t oneChild = 0;
    for (const BSPTree::Node& node : nodes)
    {
      if (node.Cluster || node.Sorted || (node.Front >= 0) == (node.Back >= 0))
      {
        continue;
      }
      ++oneChild;
      const double sign = node.Front >= 0 ? 1.0 : -1.0;
      std::vector<std::int32_t> stack{ node.Front >= 0 ? node.Front : node.Back };
      double worst = 0;
      while (!stack.empty())
      {
        const BSPTree::Node& c = nodes[static_cast<std::size_t>(stack.back())];
        stack.pop_back();
        for (std::uint32_t k = c.First; k < c.First + c.Count; ++k)
        {
          const auto& fr = tree.fragments()[tree.nodeFragments()[k]];
          for (std::uint32_t v = fr.First; v < fr.First + fr.Count; ++v)
          {
            const V3& p = tree.vertices()[v];
            worst = std::min(worst,
              sign * (node.Plane[0] * p[0] + node.Plane[1] * p[1] + node.Plane[2] * p[2] +
                       node.Plane[3]));
          }
        }
        for (std::int32_t next : { c.Front, c.Back })
        {
          if (next >= 0)
          {
            stack.push_back(next);
          }
        }
      }
      EXPECT_GT(worst, -1e-5);
    }
    EXPECT_GT(oneChild, 20U) << "peel " << peel;
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int e = 0; e < 6; ++e)
    {
      const V3 eye = e == 0 ? V3{ 0, -1.2, 0.55 } : V3{ u(rng), u(rng), u(rng) };
      expectExactOrderFrom(tree, eye, "peel " + std::to_string(peel) + " ");
    }
  }
}

namespace
{
/**
 * A noisy bowl or saddle z = a x^2 + b y^2 over the unit square, (n + 1)^2 vertices, 2 n^2
 * triangles; a and b uniform in [-1, 1) drawn first from rng, then noise of a tenth of the grid
 * step on every coordinate.
 */
TriangleMesh noisyQuadricPatch(std::mt19937& rng, int n)
{
  std::uniform_real_distribution<double> u(-1, 1);
  const double a = u(rng);
  const double b = u(rng);
  TriangleMesh m;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      const double x = static_cast<double>(i) / n - 0.5;
      const double y = static_cast<double>(j) / n - 0.5;
      m.Points.insert(m.Points.end(),
        { x + 0.02 * u(rng), y + 0.02 * u(rng), a * x * x + b * y * y + 0.02 * u(rng) });
    }
  }
  appendGridTriangles(m, 0, n);
  return m;
}

/** The tree's absolute tolerance: relative times the diagonal of the points' bounding box. */
double absoluteTolerance(const TriangleMesh& m, double relative)
{
  double lo[3] = { 1e9, 1e9, 1e9 };
  double hi[3] = { -1e9, -1e9, -1e9 };
  for (std::size_t i = 0; i < m.Points.size(); ++i)
  {
    lo[i % 3] = std::min(lo[i % 3], m.Points[i]);
    hi[i % 3] = std::max(hi[i % 3], m.Points[i]);
  }
  return relative *
         std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/** Brute force over every triangle's plane: f(spanning triangles, |front - back|). */
template<typename F>
void forEachPolygonPlane(const TriangleMesh& m, double tol, F&& f)
{
  for (std::size_t t = 0; t < m.numberOfTriangles(); ++t)
  {
    V3 v[3];
    std::size_t front = 0;
    std::size_t back = 0;
    const double s = bruteScore(m, trianglePlane(m, t, v), 1.0, tol, &front, &back);
    const double imbalance = std::abs(static_cast<double>(front) - static_cast<double>(back));
    f(s - imbalance, imbalance);
  }
}
} // namespace

TEST(BSPTree, SeparatorsScoreEveryPolygonPlaneOfFewSplits)
{
  // Noisy curved patches of 18-50 triangles (below SeparatorBelow): the root's plane scores
  // at most the best polygon plane that splits at most SeparatorSplits triangles, found by
  // brute force (the swept planes and the random candidates may only beat it). Without
  // separators the random candidates miss such planes on some patches.
  BSPTree::Options options;
  options.ClusterBelow = 0;
  options.PowerBelow = 0; // the root's plane, not a power leaf
  int missedWithout = 0;
  int checked = 0;
  for (int splits = 0; splits <= 2; ++splits)
  {
    options.SeparatorSplits = splits;
    for (unsigned seed = 1; seed <= 30; ++seed)
    {
      std::mt19937 rng(seed);
      const int n = 3 + static_cast<int>(seed % 3); // 18, 32 or 50 triangles
      const TriangleMesh m = noisyQuadricPatch(rng, n);
      const double tol = absoluteTolerance(m, options.Tolerance);
      // Brute force: the best polygon plane of at most `splits` spanning triangles.
      double bound = std::numeric_limits<double>::max();
      forEachPolygonPlane(m,
        tol,
        [&](double spanning, double imbalance)
        {
          if (spanning <= splits + 0.5)
          {
            bound = std::min(bound, options.SplitWeight * spanning + imbalance);
          }
        });
      if (bound == std::numeric_limits<double>::max())
      {
        continue; // every polygon plane splits more
      }
      ++checked;
      BSPTree tree;
      tree.build(m, options);
      const double root = bruteScore(m, tree.nodes()[0].Plane, options.SplitWeight, tol);
      EXPECT_LE(root, bound) << "seed " << seed << " splits " << splits;
      if (splits == 1)
      {
        // The same search without separators (counted: it misses the bound on 7 of the 30 patches).
        BSPTree::Options without = options;
        without.SeparatorBelow = 0;
        BSPTree old;
        old.build(m, without);
        missedWithout += bruteScore(m, old.nodes()[0].Plane, options.SplitWeight, tol) > bound;
      }
    }
  }
  EXPECT_GT(checked, 40); // 51 of the 90 patches have such a plane
  EXPECT_GT(missedWithout, 0);

  BSPTree tree;
  TriangleMesh one = randomSoup(4, 3);
  BSPTree::Options bad;
  bad.SeparatorSplits = 3;
  EXPECT_THROW(tree.build(one, bad), Error);
  bad.SeparatorSplits = -1;
  EXPECT_THROW(tree.build(one, bad), Error);
  bad = BSPTree::Options();
  bad.SeparatorBelow = -1;
  EXPECT_THROW(tree.build(one, bad), Error);
  bad = BSPTree::Options();
  bad.SeparatorFreeBias = -1;
  EXPECT_THROW(tree.build(one, bad), Error);
}

namespace
{
/**
 * The exact painter's order of a tree of shellAndSaddle() from one eye between the sheets and
 * five random eyes in [-2, 2]^3 (seeded).
 */
void expectExactOrderFromShellEyes(const BSPTree& tree, unsigned seed, const std::string& what)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int e = 0; e < 6; ++e)
  {
    const V3 eye =
      e == 0 ? V3{ 0.51 * std::cos(1.5), 0.51 * std::sin(1.5), 0.4 } : V3{ u(rng), u(rng), u(rng) };
    expectExactOrderFrom(tree, eye, what);
  }
}
} // namespace

TEST(BSPTree, SeparatorThatSplitsNothingSettlesTheSearch)
{
  // SeparatorSettleBelow: noisy curved patches of 72-128 triangles (ClusterBelow 0, so the
  // separator scan is the first search; SeparatorBelow 128). Where the best polygon plane of at
  // most SeparatorSplits splits (brute force) splits nothing and is strictly better than every
  // plane of one or two splits, the root's plane is a polygon's plane (no swept plane was
  // tried) that splits nothing or scores at most as well; without the rule the swept planes
  // win at some roots.
  int checked = 0;
  int freeWithout = 0;
  for (int splits = 0; splits <= 1; ++splits)
  {
    for (unsigned seed = 1; seed <= 40; ++seed)
    {
      std::mt19937 rng(seed + 100);
      const int n = 6 + static_cast<int>(seed % 3); // 72, 98 or 128 triangles
      const TriangleMesh m = noisyQuadricPatch(rng, n);
      BSPTree::Options options;
      options.ClusterBelow = 0;
      options.PowerBelow = 0; // the root's plane, not a power leaf
      options.SeparatorBelow = 128;
      options.SeparatorSplits = splits;
      options.SplitWeight = 4; // cheap cuts: the swept planes win some roots without the rule
      const double tol = absoluteTolerance(m, options.Tolerance);
      double bestFree = std::numeric_limits<double>::max();  // no split
      double bestSplit = std::numeric_limits<double>::max(); // 1 to `splits` splits
      forEachPolygonPlane(m,
        tol,
        [&](double spanning, double imbalance)
        {
          if (spanning < 0.5)
          {
            bestFree = std::min(bestFree, imbalance);
          }
          else if (spanning <= splits + 0.5)
          {
            bestSplit = std::min(bestSplit, options.SplitWeight * spanning + imbalance);
          }
        });
      if (!(bestFree < bestSplit) || bestFree <= options.SplitWeight)
      {
        continue; // no such plane, or one that settled the search before this rule
      }
      ++checked;
      BSPTree tree;
      tree.build(m, options);
      const BSPTree::Node& root = tree.nodes()[0];
      EXPECT_FALSE(root.FreePlane) << "seed " << seed << " splits " << splits;
      EXPECT_LE(bruteScore(m, root.Plane, options.SplitWeight, tol), bestFree)
        << "seed " << seed << " splits " << splits;
      BSPTree::Options without = options;
      without.SeparatorSettleBelow = 0;
      BSPTree old;
      old.build(m, without);
      freeWithout += old.nodes()[0].FreePlane;
    }
  }
  EXPECT_GT(checked, 20);     // 33 of the 80 patches
  EXPECT_GT(freeWithout, 20); // a swept plane at every one of them without the rule
  BSPTree::Options bad;
  bad.SeparatorSettleBelow = -1;
  BSPTree none;
  EXPECT_THROW(none.build(randomSoup(4, 3), bad), Error);

  // The painter's order stays exact with and without the rule (twisted shell and saddle).
  const TriangleMesh shell = shellAndSaddle();
  for (int settle : { 0, 256 })
  {
    BSPTree::Options options;
    options.SeparatorBelow = 128;
    options.SeparatorSplits = 1;
    options.SeparatorSettleBelow = settle;
    BSPTree tree;
    tree.build(shell, options);
    const std::string what = "settle below " + std::to_string(settle) + " ";
    expectTiling(tree, shell, what);
    expectExactOrderFromShellEyes(tree, 41, what);
  }
}

TEST(BSPTree, SeparatorsKeepThePaintersOrderOnCurvedShells)
{
  // The twisted shell and the saddle (784 triangles: separators in the nodes below 64, 128 or
  // all of them, with 0 to 2 splits, the witnesses reused down the tree): the fragments tile
  // their triangles and the order is exact from random eyes and from between the sheets.
  const TriangleMesh m = shellAndSaddle();
  std::size_t without = 0;
  {
    BSPTree::Options options;
    options.SeparatorBelow = 0;
    BSPTree tree;
    tree.build(m, options);
    without = tree.nodeFragments().size();
  }
  for (int below : { 64, 128, 100000 })
  {
    for (int splits : { 0, 1, 2 })
    {
      BSPTree::Options options;
      options.SeparatorBelow = below;
      options.SeparatorSplits = splits;
      BSPTree tree;
      tree.build(m, options);
      const std::string what =
        "below " + std::to_string(below) + " splits " + std::to_string(splits) + " ";
      expectTiling(tree, m, what);
      // Not a promise, but a sanity bound: separators do not make the tree much worse here.
      EXPECT_LT(tree.nodeFragments().size(), without + without / 5) << what;
      expectExactOrderFromShellEyes(tree, 31, what);
    }
  }
}

namespace
{
/**
 * A sphere of radius 1 with every vertex moved radially by up to `noise` (uniform, seeded):
 * bumpy at the scale of one triangle, like a decimated scan, so that convex clusters stay
 * small and many polygon planes cut the neighbouring triangles.
 */
TriangleMesh bumpySphere(int theta, int phi, double noise, unsigned seed)
{
  TriangleMesh m = sphereMesh(0, 0, 0, 1, theta, phi);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (std::size_t i = 0; i < m.numberOfPoints(); ++i)
  {
    const double f = 1 + u(rng);
    for (std::size_t a = 0; a < 3; ++a)
    {
      m.Points[3 * i + a] *= f;
    }
  }
  return m;
}

/** The largest circumradius of m's triangles. */
double largestCircumradius(const TriangleMesh& m)
{
  double largest = 0;
  for (std::size_t t = 0; t < m.numberOfTriangles(); ++t)
  {
    V3 v[3];
    for (std::size_t k = 0; k < 3; ++k)
    {
      const auto i = static_cast<std::size_t>(m.Triangles[3 * t + k]);
      v[k] = { m.Points[3 * i], m.Points[3 * i + 1], m.Points[3 * i + 2] };
    }
    const V3 a = sub(v[1], v[0]);
    const V3 b = sub(v[2], v[0]);
    const V3 c = sub(v[2], v[1]);
    const double area2 = std::sqrt(dot(cross(a, b), cross(a, b)));
    if (area2 > 0)
    {
      largest = std::max(largest, std::sqrt(dot(a, a) * dot(b, b) * dot(c, c)) / (2 * area2));
    }
  }
  return largest;
}

/**
 * Every fragment of every power leaf lies in its own power cell: with key(x) = |x|^2 - power(x)
 * (affine, stored in clusterPlanes()), key_b >= key_a at every vertex of fragment b for every
 * other fragment a of the leaf, which makes key_b >= key_a on all of b; up to the slack the
 * build admits (2 tolerance r0, r0 at most the largest circumradius of m; tolerance 1e-6 of the
 * diagonal) and rounding. Returns the pairs checked.
 */
std::size_t expectPowerCells(const BSPTree& tree, const TriangleMesh& m, const std::string& what)
{
  const double slack = 2 * 1.01 * absoluteTolerance(m, 1e-6) * largestCircumradius(m);
  std::size_t pairs = 0;
  std::size_t leaves = 0;
  auto key = [](const std::array<double, 4>& k, const V3& v)
  { return k[0] * v[0] + k[1] * v[1] + k[2] * v[2] + k[3]; };
  for (const auto& node : tree.nodes())
  {
    if (!node.Sorted)
    {
      continue;
    }
    ++leaves;
    EXPECT_EQ(node.Front, -1);
    EXPECT_EQ(node.Back, -1);
    EXPECT_FALSE(node.Cluster);
    for (std::uint32_t b = node.First; b < node.First + node.Count; ++b)
    {
      const auto& fb = tree.fragments()[tree.nodeFragments()[b]];
      const auto& kb = tree.clusterPlanes()[b];
      for (std::uint32_t k = 0; k < fb.Count; ++k)
      {
        const V3& v = tree.vertices()[fb.First + k];
        const double own = key(kb, v);
        const double scale = slack + 1e-12 * (1 + std::abs(own) + dot(v, v));
        for (std::uint32_t a = node.First; a < node.First + node.Count; ++a)
        {
          if (a == b)
          {
            continue;
          }
          ++pairs;
          const double other = key(tree.clusterPlanes()[a], v);
          if (own - other < -scale)
          {
            ADD_FAILURE() << what << "vertex of fragment " << b << " in the power cell of " << a
                          << ": " << own - other;
            return pairs;
          }
        }
      }
    }
  }
  EXPECT_EQ(leaves, tree.numberOfPowerLeaves()) << what;
  return pairs;
}
} // namespace

TEST(BSPTree, PowerLeavesKeepThePaintersOrderOnBumpySurfaces)
{
  // Power leaves (PowerBelow, default 1024): a bumpy sphere, noisy bowls and saddles, and the
  // twisted shell with a saddle. Every leaf's fragments lie in their own power cells, the
  // fragments tile their triangles, and the order is exact from eyes far away, close outside
  // and close inside the surface. On the bumpy sphere power leaves hold most fragments and
  // save fragments against the same search without them.
  std::vector<std::pair<std::string, TriangleMesh>> meshes;
  meshes.emplace_back("bumpy sphere ", bumpySphere(28, 24, 0.04, 5));
  for (unsigned seed : { 3u, 4u })
  {
    std::mt19937 rng(seed);
    meshes.emplace_back("patch " + std::to_string(seed) + " ", noisyQuadricPatch(rng, 14));
  }
  meshes.emplace_back("shell and saddle ", shellAndSaddle());
  for (int clusters : { 256, 0 })
  {
    for (const auto& [name, m] : meshes)
    {
      // With the default power weights, and without them (clusters 0).
      const std::string what = name + "clusters " + std::to_string(clusters) + " ";
      BSPTree::Options options;
      options.ClusterBelow = clusters;
      options.PowerWeightSweeps = clusters == 0 ? 0 : options.PowerWeightSweeps;
      BSPTree tree;
      tree.build(m, options);
      EXPECT_GT(tree.numberOfPowerLeaves(), 0u) << what;
      EXPECT_GT(expectPowerCells(tree, m, what), 0u) << what;
      expectTiling(tree, m, what);
      std::mt19937 rng(17);
      std::uniform_real_distribution<double> u(-2, 2);
      std::uniform_int_distribution<std::size_t> vertex(0, m.numberOfPoints() - 1);
      for (int e = 0; e < 8; ++e)
      {
        V3 eye{ u(rng), u(rng), u(rng) };
        if (e >= 4)
        {
          // 2 % of the way out of (or into) the shape from a vertex: the eye among the balls.
          const std::size_t i = vertex(rng);
          const double f = e % 2 == 0 ? 1.02 : 0.98;
          eye = { f * m.Points[3 * i], f * m.Points[3 * i + 1], f * m.Points[3 * i + 2] + 0.01 };
        }
        expectExactOrderFrom(tree, eye, what);
      }
      if (name == "bumpy sphere ")
      {
        EXPECT_GT(tree.numberOfPowerFragments(), tree.nodeFragments().size() / 2) << what;
        BSPTree::Options without = options;
        without.PowerBelow = 0;
        BSPTree plain;
        plain.build(m, without);
        EXPECT_EQ(plain.numberOfPowerLeaves(), 0u);
        EXPECT_LT(tree.nodeFragments().size(), plain.nodeFragments().size()) << what;
      }
    }
  }
}

TEST(BSPTree, CrossingTrianglesNeverShareAPowerLeaf)
{
  // Two triangles that pierce each other cannot lie in disjoint power cells: the tree splits
  // one of them, whatever the reach of the balls. Random interpenetrating soups: every power
  // leaf still has its fragments in their own cells, and the order is exact.
  TriangleMesh m;
  m.Points = { -1, -1, 0, 1, -1, 0, 0, 1, 0, 0, -0.5, -1, 0, -0.5, 1, 0, 0.6, 0.1 };
  m.Triangles = { 0, 1, 2, 3, 4, 5 };
  for (double reach : { 1.0, 1e5 })
  {
    BSPTree::Options options;
    options.ClusterBelow = 0;
    options.PowerReach = reach;
    BSPTree tree;
    tree.build(m, options);
    EXPECT_GE(tree.nodeFragments().size(), 3u) << "reach " << reach;
    EXPECT_EQ(tree.numberOfSplitPolygons(), 1) << "reach " << reach;
    expectPowerCells(tree, m, "pair ");
  }
  for (unsigned seed : { 31u, 32u, 33u })
  {
    const TriangleMesh soup = randomSoup(60, seed);
    BSPTree tree;
    tree.build(soup, BSPTree::Options());
    expectPowerCells(tree, soup, "soup " + std::to_string(seed) + " ");
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 2);
    for (int e = 0; e < 6; ++e)
    {
      expectExactOrderFrom(tree, V3{ u(rng), u(rng), u(rng) }, "soup ");
    }
  }
}

TEST(BSPTree, PowerWeightsGiveMoreTrianglesAnEmptyBall)
{
  // The power weights (a weighted Delaunay lifting, PowerWeightSweeps) make triangles that have
  // no empty ball through their corners feasible: on bumpy spheres and noisy patches more
  // triangles are feasible against their neighbourhood (597 -> 642 of 648 on a patch), a larger
  // share of the fragments ends in power leaves and the trees need fewer fragments; the leaves'
  // fragments still lie in their own power cells and the order stays exact. Without weights nothing
  // is counted.
  int fewer = 0;
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    std::mt19937 rng(seed);
    const TriangleMesh m =
      seed % 2 == 0 ? bumpySphere(30, 26, 0.05, seed) : noisyQuadricPatch(rng, 18);
    const std::string what = "seed " + std::to_string(seed) + " ";
    auto treeWith = [&m](int sweeps)
    {
      BSPTree::Options options;
      options.ClusterBelow = 0;
      options.PowerWeightSweeps = sweeps;
      BSPTree tree;
      tree.build(m, options);
      return tree;
    };
    const BSPTree weighted = treeWith(BSPTree::Options().PowerWeightSweeps);
    const BSPTree plain = treeWith(0);
    EXPECT_EQ(plain.numberOfLocallyFeasible(false), 0u);
    EXPECT_EQ(plain.weightSeconds(), 0.0);
    EXPECT_GT(weighted.numberOfLocallyFeasible(true), weighted.numberOfLocallyFeasible(false))
      << what;
    auto share = [](const BSPTree& t)
    {
      return static_cast<double>(t.numberOfPowerFragments()) /
             static_cast<double>(t.nodeFragments().size());
    };
    EXPECT_GT(share(weighted), share(plain)) << what;
    fewer += weighted.nodeFragments().size() < plain.nodeFragments().size();
    EXPECT_GT(expectPowerCells(weighted, m, what), 0u);
    expectTiling(weighted, m, what);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int e = 0; e < 3; ++e)
    {
      expectExactOrderFrom(weighted, V3{ u(rng), u(rng), u(rng) }, what);
    }
  }
  EXPECT_GE(fewer, 5);
}

TEST(BSPTree, PowerLeafOptionsAreChecked)
{
  TriangleMesh m = bumpySphere(8, 6, 0.02, 1);
  for (double reach : { 0.0,
         -1.0,
         std::numeric_limits<double>::infinity(),
         std::numeric_limits<double>::quiet_NaN() })
  {
    BSPTree::Options options;
    options.PowerReach = reach;
    BSPTree tree;
    EXPECT_THROW(tree.build(m, options), Error) << reach;
  }
  BSPTree::Options options;
  options.PowerBelow = -1;
  BSPTree tree;
  EXPECT_THROW(tree.build(m, options), Error);
  for (int bad : { 0, 1, 2, 3 })
  {
    BSPTree::Options weights;
    weights.PowerWeightSweeps = bad == 0 ? -1 : weights.PowerWeightSweeps;
    weights.PowerWeightBound = bad == 1 ? -1.0 : bad == 2 ? std::nan("") : weights.PowerWeightBound;
    weights.PowerWeightRing = bad == 3 ? 3 : weights.PowerWeightRing;
    EXPECT_THROW(tree.build(m, weights), Error) << bad;
  }
}
