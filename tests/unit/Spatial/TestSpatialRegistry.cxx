// SPDX-License-Identifier: GPL-3.0-or-later
// Parallax::Spatial in the filter registry: "octree" (surfaces, images, point clouds, the
// hyper tree grid), "bsp_sort" and "point_lod", against the filters used directly and
// analytic values; scene files with these filters saved and loaded again.
#include "pxDataWriter.h"
#include "pxDatasetInfo.h"
#include "pxError.h"
#include "pxFilterRegistry.h"
#include "pxGeometryCache.h"
#include "pxReaderRegistry.h"
#include "pxScene.h"
#include "pxSceneFile.h"
#include "pxSpatialRegistration.h"
#include "vtkPxBSPDepthSortFilter.h"
#include "vtkPxOctreeFilter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkHyperTreeGrid.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLHyperTreeGridReader.h>
#include <vtkXMLImageDataReader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace parallax;

namespace
{
constexpr double Pi = 3.14159265358979323846;

class SpatialRegistry : public ::testing::Test
{
protected:
  void SetUp() override { registerSpatialFilters(); }
};

double field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : -1.0;
}

vtkSmartPointer<vtkPolyData> sphere(int resolution)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(1.0);
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  s->Update();
  return s->GetOutput();
}

vtkSmartPointer<vtkPolyData> cloud(const std::vector<std::array<double, 3>>& points)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> verts;
  for (const auto& q : points)
  {
    const vtkIdType id = p->InsertNextPoint(q.data());
    verts->InsertNextCell(1, &id);
  }
  poly->SetPoints(p);
  poly->SetVerts(verts);
  return poly;
}
} // namespace

TEST_F(SpatialRegistry, OctreeOfSphereBoundsItsVolume)
{
  const FilterRegistry& filters = FilterRegistry::instance();
  ASSERT_NE(filters.find("octree"), nullptr);
  auto mesh = sphere(64);
  double previousGap = 1e9;
  for (int depth = 3; depth <= 5; ++depth)
  {
    FilterParameters p;
    p.Numbers["depth"] = { static_cast<double>(depth) };
    auto out = filters.apply("octree", p, mesh);
    auto* boxes = vtkUnstructuredGrid::SafeDownCast(out);
    ASSERT_NE(boxes, nullptr);
    const double black = field(out, "black_volume");
    const double partial = field(out, "partial_volume");
    const double polyhedron = 4.0 / 3.0 * Pi * 0.995; // the 64 x 64 mesh is a little smaller
    EXPECT_LT(black, polyhedron) << depth;
    EXPECT_GT(black + partial, 4.0 / 3.0 * Pi) << depth;
    EXPECT_LT(partial, previousGap * 0.7) << depth; // about half per level
    previousGap = partial;
    // White leaves are dropped by default: only black and partial boxes remain.
    EXPECT_EQ(boxes->GetNumberOfCells(),
      static_cast<vtkIdType>(field(out, "black_leaves") + field(out, "partial_leaves")));
    // The same numbers as vtkPxOctreeFilter used directly.
    vtkNew<vtkPxOctreeFilter> direct;
    direct->SetInputData(mesh);
    direct->SetMaxDepth(depth);
    direct->Update();
    EXPECT_EQ(direct->GetBlackVolume(), black);
    EXPECT_EQ(direct->GetNumberOfPartialLeaves(), field(out, "partial_leaves"));
  }
}

TEST_F(SpatialRegistry, OctreeOfQuadtreeImageAndOfAPointCloud)
{
  vtkNew<vtkXMLImageDataReader> reader;
  const std::string file = std::string(PARALLAX_TEST_DATA_DIR) + "/Spatial/quadtree8x8.vti";
  reader->SetFileName(file.c_str());
  reader->Update();
  FilterParameters p;
  p.Numbers["depth"] = { 8 };
  p.Numbers["threshold"] = { 100 };
  p.Numbers["white"] = { 1 };
  auto quad = FilterRegistry::instance().apply("octree", p, reader->GetOutput());
  // tests/data/Spatial/README.md: 2 black, 8 white, no partial leaves, inside area 4.25.
  EXPECT_EQ(field(quad, "black_leaves"), 2);
  EXPECT_EQ(field(quad, "white_leaves"), 8);
  EXPECT_EQ(field(quad, "partial_leaves"), 0);
  EXPECT_DOUBLE_EQ(field(quad, "black_volume"), 4.25);
  EXPECT_EQ(vtkUnstructuredGrid::SafeDownCast(quad)->GetNumberOfCells(), 10);

  // Two clusters in opposite corners of their bounding cube: depth 1 has 2 occupied octants.
  std::vector<std::array<double, 3>> points;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 0.4);
  for (int i = 0; i < 200; ++i)
  {
    points.push_back({ u(rng), u(rng), u(rng) });
    points.push_back({ 2.0 - u(rng), 2.0 - u(rng), 2.0 - u(rng) });
  }
  p = FilterParameters();
  p.Numbers["depth"] = { 1 };
  p.Numbers["white"] = { 1 };
  auto occupancy = FilterRegistry::instance().apply("octree", p, cloud(points));
  EXPECT_EQ(field(occupancy, "partial_leaves"), 2);
  EXPECT_EQ(field(occupancy, "white_leaves"), 6);
  EXPECT_EQ(field(occupancy, "black_leaves"), 0);
  // Deeper, the occupied volume shrinks towards the clusters' (2 x 0.4^3 at most near it).
  p.Numbers["depth"] = { 6 };
  auto fine = FilterRegistry::instance().apply("octree", p, cloud(points));
  EXPECT_LT(field(fine, "partial_volume"), 0.25);
  EXPECT_GT(field(fine, "partial_volume"), 0.0);
}

TEST_F(SpatialRegistry, OctreeTreeOutputIsAHyperTreeGridWrittenAsHtg)
{
  FilterParameters p;
  p.Numbers["depth"] = { 3 };
  p.Strings["output"] = "tree";
  auto out = FilterRegistry::instance().apply("octree", p, sphere(24));
  auto* htg = vtkHyperTreeGrid::SafeDownCast(out);
  ASSERT_NE(htg, nullptr);
  EXPECT_NE(htg->GetCellData()->GetArray("state"), nullptr);
  const std::string path = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/registry-octree.htg";
  DataWriter::write(out, path);
  vtkNew<vtkXMLHyperTreeGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto* read = vtkHyperTreeGrid::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(read, nullptr);
  EXPECT_EQ(read->GetNumberOfVertices(), htg->GetNumberOfVertices());
  EXPECT_THROW(DataWriter::write(sphere(8), path), Error); // a surface is no .htg
}

TEST_F(SpatialRegistry, HyperTreeGridInfoShowsNodesLeavesAndLevels)
{
  // The hand-worked quadtree of tests/data/Spatial/quadtree8x8.vti (README): 13 nodes,
  // 10 leaves (2 black, 8 white), 4 levels, one tree; read back through the reader registry.
  vtkNew<vtkXMLImageDataReader> image;
  image->SetFileName((std::string(PARALLAX_TEST_DATA_DIR) + "/Spatial/quadtree8x8.vti").c_str());
  image->Update();
  vtkNew<vtkPxOctreeFilter> filter;
  filter->SetInputData(image->GetOutput());
  filter->SetThreshold(100);
  filter->SetMaxDepth(8);
  filter->Update();
  const DatasetInfo info = DatasetInfo::describe(filter->GetHyperTreeGridOutput());
  EXPECT_EQ(info.DataType, "vtkHyperTreeGrid");
  EXPECT_EQ(info.Cells, 13);
  EXPECT_EQ(info.Leaves, 10);
  EXPECT_EQ(info.Levels, 4);
  EXPECT_EQ(info.Trees, 1);
  // The pixels' squares: centres 10 .. 13.5 (spacing 0.5), so x from 9.75 to 13.75.
  EXPECT_DOUBLE_EQ(info.Bounds[0], 9.75);
  EXPECT_DOUBLE_EQ(info.Bounds[1], 13.75);
  bool state = false;
  for (const auto& a : info.Arrays)
  {
    state = state || (a.Name == "state" && a.Association == "cell" && a.Tuples == 13);
  }
  EXPECT_TRUE(state);
  EXPECT_NE(info.toText().find("Trees:      1 (10 leaves, 4 levels)"), std::string::npos)
    << info.toText();
  EXPECT_NE(info.toJson().find("\"leaves\": 10"), std::string::npos) << info.toJson();

  const std::string path = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/quadtree-info.htg";
  DataWriter::write(filter->GetHyperTreeGridOutput(), path);
  ASSERT_NE(ReaderRegistry::instance().find(path), nullptr);
  auto read = ReaderRegistry::instance().read(path);
  const DatasetInfo again = DatasetInfo::describe(read);
  EXPECT_EQ(again.Cells, 13);
  EXPECT_EQ(again.Leaves, 10);
}

TEST_F(SpatialRegistry, BspSortWithRelativeEyeEqualsTheFilterWithTheAbsoluteEye)
{
  auto mesh = sphere(16);
  FilterParameters p;
  p.Numbers["eye"] = { 0.5, -1, 2 };
  vtkSmartPointer<vtkPolyData> out =
    vtkPolyData::SafeDownCast(FilterRegistry::instance().apply("bsp_sort", p, mesh));
  ASSERT_NE(out, nullptr);
  double b[6];
  mesh->GetBounds(b);
  const double d = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  vtkNew<vtkPxBSPDepthSortFilter> direct;
  direct->SetInputData(mesh);
  direct->SetEyePosition(
    0.5 * (b[0] + b[1]) + 0.5 * d, 0.5 * (b[2] + b[3]) - d, 0.5 * (b[4] + b[5]) + 2 * d);
  direct->Update();
  ASSERT_EQ(out->GetNumberOfCells(), direct->GetOutput()->GetNumberOfCells());
  auto* a = out->GetCellData()->GetArray("SourceCellId");
  auto* c = direct->GetOutput()->GetCellData()->GetArray("SourceCellId");
  ASSERT_NE(a, nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfCells(); ++i)
  {
    ASSERT_EQ(a->GetTuple1(i), c->GetTuple1(i)) << i;
  }
  // The farthest triangle comes first: its centroid is farther from the eye than the last's.
  const double eye[3] = { 0.5 * d, -d, 2 * d };
  auto centroidDistance = [&](vtkIdType cell)
  {
    double bounds[6];
    out->GetCellBounds(cell, bounds);
    double s = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double m = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]) - eye[k];
      s += m * m;
    }
    return std::sqrt(s);
  };
  EXPECT_GT(centroidDistance(0), centroidDistance(out->GetNumberOfCells() - 1));
}

TEST_F(SpatialRegistry, PointLodKeepsAllPointsAtThresholdZeroAndFewWhenCoarse)
{
  std::vector<std::array<double, 3>> points;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 5000; ++i)
  {
    points.push_back({ u(rng), u(rng), 0.2 * u(rng) });
  }
  FilterParameters p;
  p.Numbers["pixels"] = { 0 };
  p.Numbers["culling"] = { 0 };
  vtkSmartPointer<vtkPolyData> all =
    vtkPolyData::SafeDownCast(FilterRegistry::instance().apply("point_lod", p, cloud(points)));
  ASSERT_NE(all, nullptr);
  EXPECT_EQ(all->GetNumberOfPoints(), 5000);
  p.Numbers["pixels"] = { 1e5 }; // every node is smaller than that: the root's one point
  vtkSmartPointer<vtkPolyData> coarse =
    vtkPolyData::SafeDownCast(FilterRegistry::instance().apply("point_lod", p, cloud(points)));
  EXPECT_EQ(coarse->GetNumberOfPoints(), 1);
  p.Numbers["pixels"] = { 100 }; // leaves span about 60 pixels: one point per node
  vtkSmartPointer<vtkPolyData> some =
    vtkPolyData::SafeDownCast(FilterRegistry::instance().apply("point_lod", p, cloud(points)));
  EXPECT_GT(some->GetNumberOfPoints(), 1);
  EXPECT_LT(some->GetNumberOfPoints(), 5000);
}

TEST_F(SpatialRegistry, SceneWithSpatialFiltersRoundTrips)
{
  const std::string text = R"({"format": "parallax-scene", "version": 1, "nodes": [
    {"name": "boxes", "object": {"filter": "octree", "params": {"depth": 3},
      "input": {"source": "sphere", "params": {"radius": 1}}}},
    {"name": "sorted", "object": {"filter": "bsp_sort", "params": {"eye": [0, 0, 3]},
      "input": {"source": "torus"}}}]})";
  Scene scene = SceneFile::parse(text, "spatial.parallax.json", "");
  auto boxes = GeometryCache::data(scene.at(scene.roots()[0]).Object, scene);
  EXPECT_GT(field(boxes, "black_leaves"), 0);
  GeometryCache cache;
  EXPECT_GT(cache.object(scene.at(scene.roots()[1]).Object, scene)->GetNumberOfPolys(), 0);
  Scene again = SceneFile::parse(SceneFile::serialize(scene, ""), "again.parallax.json", "");
  EXPECT_EQ(again.at(again.roots()[0]).Object, scene.at(scene.roots()[0]).Object);
  EXPECT_EQ(again.at(again.roots()[1]).Object, scene.at(scene.roots()[1]).Object);
  EXPECT_THROW(SceneFile::parse(R"({"format": "parallax-scene", "version": 1, "nodes": [
    {"name": "x", "object": {"filter": "octree", "params": {"depth": 99},
      "input": {"source": "sphere"}}}]})",
                 "bad.parallax.json",
                 ""),
    Error);
}
