// SPDX-License-Identifier: GPL-3.0-or-later
// Region octrees and quadtrees against analytic volumes, a hand-worked quadtree and the
// seed's rule (every leaf white or black, or partial at the maximum depth).
#include "pxError.h"
#include "pxRegionOctree.h"
#include "vtkPxOctreeFilter.h"

#include <vtkCellData.h>
#include <vtkCubeSource.h>
#include <vtkDataArray.h>
#include <vtkHyperTreeGrid.h>
#include <vtkImageData.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSphere.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLHyperTreeGridReader.h>
#include <vtkXMLHyperTreeGridWriter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

using namespace parallax;

namespace
{
constexpr double kPi = 3.14159265358979323846;

OctreeBox box(double lo, double hi)
{
  OctreeBox b;
  b.Min = { lo, lo, lo };
  b.Max = { hi, hi, hi };
  return b;
}

/** Every leaf is white or black, or partial at the maximum depth; inner nodes are partial. */
void expectSeedRule(const RegionOctree& tree, int maxDepth)
{
  for (const auto& n : tree.nodes())
  {
    if (n.FirstChild >= 0)
    {
      EXPECT_EQ(n.State, OctreeState::Partial);
    }
    else if (n.State == OctreeState::Partial)
    {
      EXPECT_EQ(n.Level, maxDepth);
    }
  }
}

/** The true volume lies in [black, black + partial] at every depth; the gap about halves. */
void expectBoundsAndHalving(RegionClassifier& classifier,
  const OctreeBox& domain,
  double trueVolume,
  int maxDepth,
  int halvingFrom)
{
  double previousGap = -1;
  for (int depth = 0; depth <= maxDepth; ++depth)
  {
    RegionOctree tree;
    tree.build(domain, depth, classifier);
    const auto& s = tree.statistics();
    SCOPED_TRACE("depth " + std::to_string(depth));
    EXPECT_LE(s.BlackVolume, trueVolume);
    EXPECT_GE(s.BlackVolume + s.PartialVolume, trueVolume);
    double leafVolume = 0; // the leaves tile the domain
    for (const auto& n : tree.nodes())
    {
      leafVolume += n.FirstChild < 0 ? tree.measure(n.Box) : 0.0;
    }
    EXPECT_NEAR(leafVolume, s.DomainVolume, 1e-9 * s.DomainVolume);
    expectSeedRule(tree, depth);
    const double gap = s.PartialVolume;
    if (depth >= halvingFrom && previousGap > 0)
    {
      const double ratio = gap / previousGap;
      EXPECT_GT(ratio, 0.35) << "gap " << gap << " after " << previousGap;
      EXPECT_LT(ratio, 0.65) << "gap " << gap << " after " << previousGap;
    }
    previousGap = gap;
  }
}

TriangleMesh meshOf(vtkPolyData* poly)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputData(poly);
  tri->Update();
  TriangleMesh mesh;
  vtkPolyData* t = tri->GetOutput();
  for (vtkIdType i = 0; i < t->GetNumberOfPoints(); ++i)
  {
    double p[3];
    t->GetPoint(i, p);
    mesh.Points.insert(mesh.Points.end(), p, p + 3);
  }
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (t->GetPolys()->InitTraversal(); t->GetPolys()->GetNextCell(npts, pts);)
  {
    mesh.Triangles.insert(mesh.Triangles.end(), { pts[0], pts[1], pts[2] });
  }
  return mesh;
}

double sphereSdf(const double p[3])
{
  return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0;
}

double torusSdf(const double p[3])
{
  const double q = std::sqrt(p[0] * p[0] + p[1] * p[1]) - 1.0;
  return std::sqrt(q * q + p[2] * p[2]) - 0.35;
}
} // namespace

TEST(RegionOctree, SphereVolumeBoundsAtEveryDepth)
{
  ImplicitRegionClassifier sphere(sphereSdf, 1.0);
  // A domain that is not symmetric about the sphere, so no depth is special.
  OctreeBox domain = box(-1.3, 1.4);
  expectBoundsAndHalving(sphere, domain, 4.0 / 3.0 * kPi, 8, 4);
}

TEST(RegionOctree, TorusVolumeBoundsAtEveryDepth)
{
  ImplicitRegionClassifier torus(torusSdf, 1.0);
  OctreeBox domain = box(-1.45, 1.5);
  expectBoundsAndHalving(torus, domain, 2.0 * kPi * kPi * 1.0 * 0.35 * 0.35, 8, 5);
}

TEST(RegionOctree, MeshSphereBoundsTheExactPolyhedronVolume)
{
  vtkNew<vtkSphereSource> source;
  source->SetRadius(1.0);
  source->SetThetaResolution(48);
  source->SetPhiResolution(48);
  source->Update();
  MeshRegionClassifier mesh(meshOf(source->GetOutput()), "sphere");
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(source->GetOutputPort());
  mass->Update();
  const double volume = mesh.enclosedVolume();
  EXPECT_NEAR(volume, mass->GetVolume(), 1e-9); // independent check of the reference
  expectBoundsAndHalving(mesh, box(-1.1, 1.2), volume, 6, 4);
}

TEST(RegionOctree, MeshTorusBoundsTheExactPolyhedronVolume)
{
  // A closed torus mesh (ring 1, tube 0.35): a u x v grid with wrap-around indices.
  const int nu = 64;
  const int nv = 32;
  TriangleMesh torus;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2 * kPi * i / nu;
      const double v = 2 * kPi * j / nv;
      torus.Points.insert(torus.Points.end(),
        { (1 + 0.35 * std::cos(v)) * std::cos(u),
          (1 + 0.35 * std::cos(v)) * std::sin(u),
          0.35 * std::sin(v) });
    }
  }
  auto id = [&](int i, int j)
  { return static_cast<std::int64_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      torus.Triangles.insert(torus.Triangles.end(), { id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      torus.Triangles.insert(torus.Triangles.end(), { id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  MeshRegionClassifier mesh(torus, "torus");
  const double volume = mesh.enclosedVolume();
  // The polyhedron is inscribed in the torus: a little smaller than 2 pi^2 R r^2.
  EXPECT_LT(volume, 2.0 * kPi * kPi * 0.35 * 0.35);
  EXPECT_GT(volume, 0.97 * 2.0 * kPi * kPi * 0.35 * 0.35);
  expectBoundsAndHalving(mesh, box(-1.45, 1.5), volume, 6, 4);
}

TEST(RegionOctree, GridAlignedCubeHasNoPartialCells)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(0, 1, 0, 1, 0, 1);
  cube->Update();
  MeshRegionClassifier mesh(meshOf(cube->GetOutput()), "cube");
  for (int depth = 0; depth <= 5; ++depth)
  {
    RegionOctree tree;
    tree.build(box(-1, 3), depth, mesh); // cells of size 1 at depth 2
    const auto& s = tree.statistics();
    SCOPED_TRACE("depth " + std::to_string(depth));
    if (depth < 2)
    {
      EXPECT_GT(s.PartialLeaves, 0);
    }
    else
    {
      EXPECT_EQ(s.PartialLeaves, 0);
      EXPECT_DOUBLE_EQ(s.BlackVolume, 1.0);
      EXPECT_EQ(s.BlackLeaves, 1);
      EXPECT_EQ(s.Depth, 2); // nothing left to subdivide below the cube's cell
    }
  }
  // The cube is its own domain: the root is black.
  RegionOctree own;
  own.build(box(0, 1), 4, mesh);
  EXPECT_EQ(own.nodes().size(), 1u);
  EXPECT_EQ(own.nodes()[0].State, OctreeState::Black);
}

TEST(RegionOctree, OpenSurfaceIsRejectedWithTheReason)
{
  vtkNew<vtkSphereSource> source;
  source->SetStartTheta(10);
  source->Update();
  try
  {
    MeshRegionClassifier mesh(meshOf(source->GetOutput()), "open.vtp");
    FAIL() << "an open surface was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("open.vtp: the surface is not closed"), std::string::npos)
      << e.what();
  }
  vtkNew<vtkPxOctreeFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  testing::internal::CaptureStderr();
  filter->Update();
  testing::internal::GetCapturedStderr();
  EXPECT_NE(filter->GetErrorMessage().find("not closed"), std::string::npos);
}

TEST(RegionOctree, NonManifoldEdgeIsRejected)
{
  // Two tetrahedra sharing one edge: that edge has four triangles.
  TriangleMesh m;
  m.Points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1 };
  m.Triangles = { 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 1, 4, 0, 5, 1, 0, 4, 5, 1, 5, 4 };
  EXPECT_EQ(closedSurfaceProblem(m).rfind("the surface is not a 2-manifold", 0), 0u)
    << closedSurfaceProblem(m);
}

// The quadtree of an 8 x 8 image worked out by hand: a 4 x 4 block in the lower left and
// one pixel at (5, 6).
TEST(RegionOctree, QuadtreeOfAKnownImage)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(8, 8, 1);
  image->SetSpacing(0.5, 0.5, 1);
  image->SetOrigin(10, 20, 0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      const bool inside = (x < 4 && y < 4) || (x == 5 && y == 6);
      image->SetScalarComponentFromDouble(x, y, 0, 0, inside ? 200 : 10);
    }
  }
  vtkNew<vtkPxOctreeFilter> filter;
  filter->SetInputData(image);
  filter->SetThreshold(100);
  filter->SetMaxDepth(8);
  filter->Update();
  EXPECT_EQ(filter->GetDimension(), 2);
  EXPECT_EQ(filter->GetNumberOfNodes(), 13);
  EXPECT_EQ(filter->GetNumberOfBlackLeaves(), 2);
  EXPECT_EQ(filter->GetNumberOfWhiteLeaves(), 8);
  EXPECT_EQ(filter->GetNumberOfPartialLeaves(), 0);
  EXPECT_EQ(filter->GetDepthReached(), 3);
  EXPECT_DOUBLE_EQ(filter->GetBlackVolume(), 17 * 0.25);
  vtkHyperTreeGrid* htg = filter->GetHyperTreeGridOutput();
  EXPECT_EQ(htg->GetDimension(), 2u);
  EXPECT_EQ(htg->GetNumberOfVertices(), 13);
  vtkUnstructuredGrid* leaves = filter->GetLeafBoxesOutput();
  ASSERT_EQ(leaves->GetNumberOfCells(), 10);
  double b[6];
  leaves->GetBounds(b);
  EXPECT_DOUBLE_EQ(b[0], 9.75);
  EXPECT_DOUBLE_EQ(b[1], 13.75);
  EXPECT_DOUBLE_EQ(b[2], 19.75);
  // The black leaf of level 3 is the pixel (5, 6): x in [12.25, 12.75], y in [22.75, 23.25].
  vtkDataArray* state = leaves->GetCellData()->GetArray("state");
  vtkDataArray* level = leaves->GetCellData()->GetArray("level");
  int found = 0;
  for (vtkIdType c = 0; c < leaves->GetNumberOfCells(); ++c)
  {
    if (state->GetTuple1(c) == 1 && level->GetTuple1(c) == 3)
    {
      double cb[6];
      leaves->GetCell(c)->GetBounds(cb);
      EXPECT_DOUBLE_EQ(cb[0], 12.25);
      EXPECT_DOUBLE_EQ(cb[1], 12.75);
      EXPECT_DOUBLE_EQ(cb[2], 22.75);
      EXPECT_DOUBLE_EQ(cb[3], 23.25);
      ++found;
    }
  }
  EXPECT_EQ(found, 1);

  // Limited to depth 2: the 2 x 2 block around the pixel stays partial.
  filter->SetMaxDepth(2);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfBlackLeaves(), 1);
  EXPECT_EQ(filter->GetNumberOfPartialLeaves(), 1);
  EXPECT_EQ(filter->GetNumberOfWhiteLeaves(), 5);
  EXPECT_DOUBLE_EQ(filter->GetBlackVolume(), 4.0);
  EXPECT_DOUBLE_EQ(filter->GetPartialVolume(), 1.0);
}

TEST(RegionOctree, VolumeOfRandomImageIsExactAtVoxelDepth)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const int nx = 13;
  const int ny = 9;
  const int nz = 6; // not powers of two: cells beyond the image are white
  std::vector<double> values(static_cast<std::size_t>(nx * ny * nz));
  std::int64_t inside = 0;
  for (auto& v : values)
  {
    v = u(rng);
    inside += v >= 0.7;
  }
  ImageRegionClassifier image(
    { { nx, ny, nz } },
    { { 0, 0, 0 } },
    { { 1, 2, 3 } },
    [&](std::int64_t i) { return values[static_cast<std::size_t>(i)]; },
    0.7);
  EXPECT_EQ(image.voxelDepth(), 4);
  EXPECT_DOUBLE_EQ(image.insideMeasure(), 6.0 * static_cast<double>(inside));
  for (int depth = 0; depth <= 4; ++depth)
  {
    RegionOctree tree;
    tree.build(image.domain(), depth, image);
    const auto& s = tree.statistics();
    EXPECT_LE(s.BlackVolume, image.insideMeasure());
    EXPECT_GE(s.BlackVolume + s.PartialVolume, image.insideMeasure());
    if (depth == 4)
    {
      EXPECT_EQ(s.PartialLeaves, 0);
      EXPECT_EQ(s.BlackLeaves, inside);
      EXPECT_DOUBLE_EQ(s.BlackVolume, image.insideMeasure());
    }
  }
}

TEST(RegionOctree, FilterOnVtkImplicitFunctionWithLipschitzBound)
{
  // vtkSphere is |x|^2 - r^2, Lipschitz 2 max|x| <= 2 sqrt(3) 1.5 < 5.2 on the domain.
  vtkNew<vtkSphere> sphere;
  sphere->SetRadius(1.0);
  vtkNew<vtkPxOctreeFilter> filter;
  filter->SetImplicitFunction(sphere);
  filter->SetLipschitzConstant(5.2);
  filter->SetBounds(-1.5, 1.5, -1.5, 1.5, -1.5, 1.5);
  filter->SetMaxDepth(6);
  filter->Update();
  EXPECT_TRUE(filter->GetErrorMessage().empty()) << filter->GetErrorMessage();
  EXPECT_LE(filter->GetBlackVolume(), 4.0 / 3.0 * kPi);
  EXPECT_GE(filter->GetBlackVolume() + filter->GetPartialVolume(), 4.0 / 3.0 * kPi);
  EXPECT_GT(filter->GetBlackVolume(), 0.6 * 4.0 / 3.0 * kPi);
  // The hyper tree grid's state field: one value per node, leaves agree with the counts.
  vtkHyperTreeGrid* htg = filter->GetHyperTreeGridOutput();
  vtkDataArray* state = htg->GetCellData()->GetArray("state");
  ASSERT_NE(state, nullptr);
  EXPECT_EQ(state->GetNumberOfTuples(), filter->GetNumberOfNodes());
  EXPECT_EQ(filter->GetLeafBoxesOutput()->GetNumberOfCells(),
    filter->GetNumberOfWhiteLeaves() + filter->GetNumberOfBlackLeaves() +
      filter->GetNumberOfPartialLeaves());

  // Written as .htg and read back by VTK's own reader.
  const std::string path = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/spatial-sphere.htg";
  std::filesystem::create_directories(PARALLAX_TEST_OUTPUT_DIR);
  vtkNew<vtkXMLHyperTreeGridWriter> writer;
  writer->SetInputData(htg);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary(); // 9.1's appended mode corrupts the file header
  ASSERT_EQ(writer->Write(), 1);
  vtkNew<vtkXMLHyperTreeGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkHyperTreeGrid* back = vtkHyperTreeGrid::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(back->GetNumberOfVertices(), htg->GetNumberOfVertices());
}

TEST(RegionOctree, FilterNeedsBoundsForImplicitFunctions)
{
  vtkNew<vtkSphere> sphere;
  vtkNew<vtkPxOctreeFilter> filter;
  filter->SetImplicitFunction(sphere);
  testing::internal::CaptureStderr();
  filter->Update();
  testing::internal::GetCapturedStderr();
  EXPECT_NE(filter->GetErrorMessage().find("set Bounds"), std::string::npos);
}

TEST(RegionOctree, SpotCowFromSharedData)
{
  const std::string path =
    std::string(PARALLAX_SHARED_DATA_DIR) + "/datasets/meshes/spot/spot_triangulated.obj";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << path << " is not there";
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  // PROVENANCE: closed, manifold, genus 0 once the UV seams are merged.
  MeshRegionClassifier mesh(meshOf(reader->GetOutput()), path);
  EXPECT_EQ(mesh.mesh().numberOfPoints(), 2930u);
  EXPECT_EQ(mesh.mesh().numberOfTriangles(), 5856u);
  double b[6];
  reader->GetOutput()->GetBounds(b);
  const double volume = mesh.enclosedVolume();
  expectBoundsAndHalving(mesh, cubicDomain(b, 0.01), volume, 6, 5);
}

TEST(RegionOctree, OpenBunnyFromSharedDataIsRejected)
{
  const std::string path = std::string(PARALLAX_SHARED_DATA_DIR) + "/datasets/meshes/bunny.ply";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << path << " is not there";
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_THROW(MeshRegionClassifier(meshOf(reader->GetOutput()), path), Error);
}
