// SPDX-License-Identifier: GPL-3.0-or-later
// The point-cloud octree against brute force, and its level-of-detail selection.
#include "pxError.h"
#include "pxPointOctree.h"
#include "vtkPxPointCloudLODFilter.h"

#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace parallax;

namespace
{
/** Uniform points, a dense cluster and exact duplicates. */
std::vector<double> makeCloud(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0.0, 0.02);
  std::vector<double> xyz;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (i % 5 == 0)
    {
      xyz.insert(xyz.end(), { 0.3 + g(rng), -0.2 + g(rng), 0.1 + g(rng) });
    }
    else if (i % 97 == 0 && i > 0)
    {
      xyz.insert(xyz.end(), { xyz[0], xyz[1], xyz[2] }); // duplicate of point 0
    }
    else
    {
      xyz.insert(xyz.end(), { u(rng), u(rng), 0.5 * u(rng) });
    }
  }
  return xyz;
}

double d2(const double* p, const double* q)
{
  const double dx = p[0] - q[0];
  const double dy = p[1] - q[1];
  const double dz = p[2] - q[2];
  return dx * dx + dy * dy + dz * dz;
}
} // namespace

TEST(PointOctree, RadiusSearchEqualsBruteForce)
{
  const std::size_t n = 20000;
  const auto xyz = makeCloud(n, 3);
  PointOctree tree;
  tree.build(xyz.data(), n, 12);
  EXPECT_EQ(tree.size(), n);
  EXPECT_GT(tree.depth(), 3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::uniform_real_distribution<double> radius(0.0, 0.3);
  std::vector<std::uint32_t> found;
  std::size_t total = 0;
  for (int q = 0; q < 300; ++q)
  {
    double p[3] = { u(rng), u(rng), u(rng) };
    if (q % 3 == 0)
    {
      std::copy_n(&xyz[3 * static_cast<std::size_t>(q)], 3, p); // queries at data points
    }
    const double r = q == 1 ? 0.0 : radius(rng);
    tree.radiusSearch(p, r, found);
    std::sort(found.begin(), found.end());
    std::vector<std::uint32_t> brute;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (d2(&xyz[3 * i], p) <= r * r)
      {
        brute.push_back(static_cast<std::uint32_t>(i));
      }
    }
    ASSERT_EQ(found, brute) << "query " << q << " radius " << r;
    total += found.size();
  }
  EXPECT_GT(total, 1000u); // the queries did find things
  // Radius 0 at a duplicated point finds every copy.
  tree.radiusSearch(&xyz[0], 0.0, found);
  std::size_t copies = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    copies += xyz[3 * i] == xyz[0] && xyz[3 * i + 1] == xyz[1] && xyz[3 * i + 2] == xyz[2];
  }
  EXPECT_GT(copies, 100u);
  EXPECT_EQ(found.size(), copies);
}

TEST(PointOctree, NearestEqualsBruteForce)
{
  const std::size_t n = 15000;
  const auto xyz = makeCloud(n, 5);
  PointOctree tree;
  tree.build(xyz.data(), n, 16);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<std::uint32_t> idx;
  std::vector<double> dist;
  for (int q = 0; q < 200; ++q)
  {
    const double p[3] = { u(rng), u(rng), u(rng) };
    const std::size_t k = q % 3 == 0 ? 1 : (q % 3 == 1 ? 7 : 30);
    tree.nearest(p, k, idx, dist);
    std::vector<std::pair<double, std::uint32_t>> brute;
    for (std::size_t i = 0; i < n; ++i)
    {
      brute.emplace_back(d2(&xyz[3 * i], p), static_cast<std::uint32_t>(i));
    }
    std::sort(brute.begin(), brute.end());
    ASSERT_EQ(idx.size(), k);
    for (std::size_t i = 0; i < k; ++i)
    {
      ASSERT_EQ(dist[i], brute[i].first) << "query " << q << " rank " << i;
      EXPECT_DOUBLE_EQ(d2(&xyz[3 * idx[i]], p), dist[i]);
    }
  }
  // More neighbours asked than points.
  PointOctree small;
  small.build(xyz.data(), 5, 2);
  small.nearest(xyz.data(), 10, idx, dist);
  EXPECT_EQ(idx.size(), 5u);
  EXPECT_EQ(dist[0], 0.0);
}

namespace
{
template<typename T>
void checkTreeAndSearches(std::size_t n, int leafSize)
{
  const auto cloud = makeCloud(n, 7);
  std::vector<T> xyz(cloud.begin(), cloud.end());
  PointOctree tree;
  tree.build(xyz.data(), n, leafSize);
  ASSERT_EQ(tree.size(), n);
  const auto& nodes = tree.nodes();
  std::vector<int> seen(n, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    ++seen[tree.originalIndex(i)];
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<std::ptrdiff_t>(n));
  for (const auto& node : nodes)
  {
    if (node.FirstChild < 0)
    {
      EXPECT_TRUE(node.End - node.Begin <= static_cast<std::uint32_t>(leafSize) || node.Level == 21)
        << node.End - node.Begin << " points at level " << int(node.Level);
      for (std::uint32_t p = node.Begin; p < node.End; ++p)
      {
        const auto q = tree.sortedPoint(p);
        const std::uint32_t src = tree.originalIndex(p);
        for (std::size_t a = 0; a < 3; ++a)
        {
          EXPECT_EQ(q[a], static_cast<double>(xyz[3 * src + a]));
          EXPECT_GE(q[a], node.Min[a]);
          EXPECT_LE(q[a], node.Max[a]);
        }
      }
      continue;
    }
    // Children: contiguous, one level down, covering the parent's range in order.
    std::uint32_t at = node.Begin;
    for (int c = 0; c < node.ChildCount; ++c)
    {
      const auto& child = nodes[static_cast<std::size_t>(node.FirstChild + c)];
      EXPECT_EQ(child.Begin, at);
      EXPECT_GT(child.End, child.Begin);
      EXPECT_EQ(child.Level, node.Level + 1);
      at = child.End;
    }
    EXPECT_EQ(at, node.End);
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.1, 1.1);
  std::vector<std::uint32_t> found;
  std::vector<std::uint32_t> nearest;
  std::vector<double> distances;
  for (int k = 0; k < 40; ++k)
  {
    const double q[3] = { u(rng), u(rng), 0.5 * u(rng) };
    const double r = 0.02 + 0.002 * k;
    tree.radiusSearch(q, r, found);
    std::sort(found.begin(), found.end());
    std::vector<std::uint32_t> brute;
    std::vector<std::pair<double, std::uint32_t>> all;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double p[3] = { static_cast<double>(xyz[3 * i]),
        static_cast<double>(xyz[3 * i + 1]),
        static_cast<double>(xyz[3 * i + 2]) };
      const double d = d2(p, q);
      if (d <= r * r)
      {
        brute.push_back(static_cast<std::uint32_t>(i));
      }
      all.emplace_back(d, static_cast<std::uint32_t>(i));
    }
    ASSERT_EQ(found, brute) << "query " << k;
    tree.nearest(q, 10, nearest, distances);
    std::partial_sort(all.begin(), all.begin() + 10, all.end());
    ASSERT_EQ(distances.size(), 10u);
    for (std::size_t j = 0; j < 10; ++j)
    {
      EXPECT_EQ(distances[j], all[j].first) << "query " << k << " rank " << j;
    }
  }
}
} // namespace

TEST(PointOctree, FloatCloudSearchesAndTreeInvariants)
{
  // Float input keeps its points as float; searches still equal a brute force in double, and
  // the nodes from the coarse counting sort (one step; two steps above 2^18 coarse cells,
  // here 150,000 points in leaves of 1) and the local sorts below it form a proper octree.
  checkTreeAndSearches<float>(50000, 4);
  checkTreeAndSearches<float>(150000, 1);
  checkTreeAndSearches<double>(150000, 1);
}

TEST(PointOctree, FloatInputAndDegenerateClouds)
{
  std::vector<float> xyz(3 * 1000, 0.25f); // all points equal: one leaf at the finest level
  PointOctree tree;
  tree.build(xyz.data(), 1000, 8);
  std::vector<std::uint32_t> found;
  const double q[3] = { 0.25, 0.25, 0.25 };
  tree.radiusSearch(q, 0.0, found);
  EXPECT_EQ(found.size(), 1000u);
  const double far[3] = { 1, 1, 1 };
  tree.radiusSearch(far, 0.1, found);
  EXPECT_TRUE(found.empty());
  xyz[7] = std::nanf("");
  EXPECT_THROW(tree.build(xyz.data(), 1000, 8), Error);
  PointOctree empty;
  empty.build(static_cast<const double*>(nullptr), 0, 8);
  empty.radiusSearch(q, 1.0, found);
  EXPECT_TRUE(found.empty());
}

TEST(PointOctree, LevelOfDetailFollowsProjectedSize)
{
  const std::size_t n = 30000;
  const auto xyz = makeCloud(n, 9);
  PointOctree tree;
  tree.build(xyz.data(), n, 8);

  PointOctree::View view;
  view.Eye = { 0, 0, 5 };
  view.PixelsPerRadian = 1000;
  view.PixelThreshold = 0; // every node is too large: all points
  auto all = tree.selectLevelOfDetail(view);
  std::sort(all.Points.begin(), all.Points.end());
  ASSERT_EQ(all.Points.size(), n);
  for (std::size_t i = 0; i < n; ++i)
  {
    ASSERT_EQ(all.Points[i], i);
  }

  std::size_t previous = n + 1;
  for (double distance : { 3.0, 10.0, 40.0, 200.0 })
  {
    view.Eye = { 0, 0, distance };
    view.PixelThreshold = 4;
    const auto sel = tree.selectLevelOfDetail(view);
    // The chosen nodes partition the cloud: their ranges are disjoint and cover it.
    std::vector<int> covered(n, 0);
    std::size_t emitted = 0;
    for (std::size_t i = 0; i < sel.Nodes.size(); ++i)
    {
      const auto& node = tree.nodes()[static_cast<std::size_t>(sel.Nodes[i])];
      for (std::uint32_t p = node.Begin; p < node.End; ++p)
      {
        ++covered[p];
      }
      const double size = PointOctree::projectedSize(node, view);
      const std::uint32_t count = node.End - node.Begin;
      if (node.FirstChild >= 0)
      {
        EXPECT_LT(size, view.PixelThreshold); // inner nodes are chosen only when small
        EXPECT_EQ(sel.Emitted[i], 1u);
      }
      else if (size < view.PixelThreshold)
      {
        EXPECT_EQ(sel.Emitted[i], 1u);
      }
      else
      {
        const double want = std::ceil(size * size / (view.PixelThreshold * view.PixelThreshold));
        EXPECT_EQ(sel.Emitted[i], static_cast<std::uint32_t>(std::min<double>(count, want)));
      }
      emitted += sel.Emitted[i];
    }
    EXPECT_EQ(emitted, sel.Points.size());
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int c) { return c == 1; }));
    EXPECT_LT(sel.Points.size(), previous) << "distance " << distance;
    previous = sel.Points.size();
  }
  EXPECT_LT(previous, n / 100);
}

TEST(PointOctree, LevelOfDetailPointBudgetRefinesLargestFirst)
{
  const std::size_t n = 40000;
  const auto xyz = makeCloud(n, 12);
  PointOctree tree;
  tree.build(xyz.data(), n, 8);
  PointOctree::View view;
  view.Eye = { 0.3, -0.2, 2.5 };
  view.PixelsPerRadian = 1000;
  view.PixelThreshold = 2;
  // A budget above what the threshold asks for changes nothing (same points as no budget).
  auto unlimited = tree.selectLevelOfDetail(view);
  view.PointBudget = unlimited.Points.size();
  auto same = tree.selectLevelOfDetail(view);
  std::sort(unlimited.Points.begin(), unlimited.Points.end());
  std::sort(same.Points.begin(), same.Points.end());
  EXPECT_EQ(same.Points, unlimited.Points);
  ASSERT_GT(unlimited.Points.size(), 2000u);

  for (std::size_t budget :
    { std::size_t(1), std::size_t(50), std::size_t(999), std::size_t(2000) })
  {
    view.PointBudget = budget;
    const auto sel = tree.selectLevelOfDetail(view);
    EXPECT_LE(sel.Points.size(), budget);
    EXPECT_GE(sel.Points.size(), 1u);
    // The chosen nodes still partition the cloud.
    std::vector<int> covered(n, 0);
    std::size_t emitted = 0;
    for (std::size_t i = 0; i < sel.Nodes.size(); ++i)
    {
      const auto& node = tree.nodes()[static_cast<std::size_t>(sel.Nodes[i])];
      for (std::uint32_t p = node.Begin; p < node.End; ++p)
      {
        ++covered[p];
      }
      emitted += sel.Emitted[i];
      ASSERT_GE(sel.Emitted[i], 1u);
    }
    EXPECT_EQ(emitted, sel.Points.size());
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int c) { return c == 1; }));
    // Best first: every refined node (an ancestor of a chosen node) is at least as large on
    // screen as every chosen node that is still above the threshold, up to the one that
    // stopped the refinement.
    std::vector<char> chosen(tree.nodes().size(), 0);
    for (std::int32_t id : sel.Nodes)
    {
      chosen[static_cast<std::size_t>(id)] = 1;
    }
    std::vector<char> refined(tree.nodes().size(), 0);
    for (std::size_t i = tree.nodes().size(); i-- > 0;)
    {
      // Children come after their parents: refinement propagates upwards in one pass.
      const auto& node = tree.nodes()[i];
      for (int c = 0; c < node.ChildCount; ++c)
      {
        if (refined[static_cast<std::size_t>(node.FirstChild + c)] ||
            chosen[static_cast<std::size_t>(node.FirstChild + c)])
        {
          refined[i] = 1;
        }
      }
    }
    std::vector<double> waiting;
    double smallestInner = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < tree.nodes().size(); ++i)
    {
      const double size = PointOctree::projectedSize(tree.nodes()[i], view);
      if (refined[i] && !chosen[i])
      {
        smallestInner = std::min(smallestInner, size);
      }
      if (chosen[i] && tree.nodes()[i].FirstChild >= 0 && size >= view.PixelThreshold)
      {
        waiting.push_back(size);
      }
    }
    // A child is never larger on screen than its parent, so the refined nodes came out of
    // the queue before every node left in it.
    for (double size : waiting)
    {
      EXPECT_LE(size, smallestInner) << budget;
    }
  }
}

TEST(PointOctree, LodFilterCullsAndThins)
{
  const std::size_t n = 20000;
  auto xyz = makeCloud(n, 4);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (std::size_t i = 0; i < n; ++i)
  {
    // The last 1000 points form a cluster behind the camera.
    if (i >= n - 1000)
    {
      xyz[3 * i + 2] = 20.0 + 0.01 * static_cast<double>(i % 10);
    }
    points->InsertNextPoint(&xyz[3 * i]);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkFloatArray> id;
  id->SetName("id");
  for (std::size_t i = 0; i < n; ++i)
  {
    id->InsertNextValue(static_cast<float>(i));
  }
  cloud->GetPointData()->AddArray(id);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 8);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetClippingRange(0.1, 100);
  vtkNew<vtkPxPointCloudLODFilter> lod;
  lod->SetInputData(cloud);
  lod->SetCamera(camera);
  lod->SetViewportSize(800, 600);
  lod->SetPixelThreshold(0);
  lod->Update();
  vtkPolyData* out = lod->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), static_cast<vtkIdType>(n - 1000)); // the cluster is culled
  EXPECT_EQ(out->GetNumberOfVerts(), out->GetNumberOfPoints());
  vtkDataArray* outId = out->GetPointData()->GetArray("id");
  ASSERT_NE(outId, nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(out->GetPoint(i)[2], xyz[3 * static_cast<std::size_t>(outId->GetTuple1(i)) + 2]);
  }
  const auto* octree = lod->GetOctree();
  camera->SetPosition(0, 0, 60); // far away: a coarse level, same octree
  camera->SetClippingRange(0.1, 200);
  lod->SetPixelThreshold(3);
  lod->Update();
  EXPECT_EQ(lod->GetOctree(), octree);
  EXPECT_LT(lod->GetOutput()->GetNumberOfPoints(), static_cast<vtkIdType>(n / 3));
  EXPECT_GT(lod->GetOutput()->GetNumberOfPoints(), 10);
  // A point budget caps the output; points and point data still belong together.
  camera->SetPosition(0, 0, 6);
  lod->SetPixelThreshold(0.5);
  lod->SetPointBudget(200);
  lod->Update();
  out = lod->GetOutput();
  EXPECT_LE(out->GetNumberOfPoints(), 200);
  EXPECT_GT(out->GetNumberOfPoints(), 150);
  EXPECT_EQ(out->GetNumberOfVerts(), out->GetNumberOfPoints());
  outId = out->GetPointData()->GetArray("id");
  ASSERT_NE(outId, nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const auto src = 3 * static_cast<std::size_t>(outId->GetTuple1(i));
    EXPECT_EQ(out->GetPoint(i)[0], xyz[src]);
    EXPECT_EQ(out->GetPoint(i)[2], xyz[src + 2]);
  }
}
