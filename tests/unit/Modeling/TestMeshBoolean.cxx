// SPDX-License-Identifier: GPL-3.0-or-later
// CSG of closed meshes against analytic volumes; results closed and free of self-intersections.
#include "pxCsgTree.h"
#include "pxError.h"
#include "pxMeshBoolean.h"
#include "pxMeshMeasures.h"
#include "pxReaderRegistry.h"
#include "vtkPxBooleanFilter.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkReverseSense.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace parallax;

namespace
{
constexpr double Pi = 3.14159265358979323846;

vtkSmartPointer<vtkPolyData> box(double x0, double y0, double z0, double size)
{
  const double c[3] = { x0 + size / 2, y0 + size / 2, z0 + size / 2 };
  const double s[3] = { size, size, size };
  return makeCsgBox(c, s);
}

vtkSmartPointer<vtkPolyData> sphere(double x, double y, double z, double r, int resolution)
{
  const double c[3] = { x, y, z };
  return makeCsgSphere(c, r, resolution);
}

/** Volume by vtkMassProperties (VTK's own, independent of CGAL and of measureMesh). */
double vtkVolume(vtkPolyData* mesh)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(mesh);
  mass->Update();
  return mass->GetVolume();
}

void expectValidSolid(vtkPolyData* mesh, const char* what)
{
  const MeshMeasures m = measureMesh(mesh);
  EXPECT_GT(m.Triangles, 0) << what;
  EXPECT_EQ(m.BoundaryEdges, 0) << what;
  EXPECT_EQ(m.NonManifoldEdges, 0) << what;
  EXPECT_EQ(m.InconsistentEdges, 0) << what;
  EXPECT_GT(m.Volume, 0.0) << what << ": outward orientation";
  const SolidCheck c = checkSolid(mesh, what, true);
  EXPECT_EQ(c.Triangles, m.Triangles) << what << ": no coincident vertices";
  EXPECT_TRUE(c.Closed) << what;
  EXPECT_FALSE(c.SelfIntersecting) << what;
  // Euler characteristic of a closed surface is even (2 - 2 genus).
  EXPECT_EQ((m.Points - m.Edges + m.Triangles) % 2, 0) << what;
}
} // namespace

TEST(MeshBoolean, OffsetCubesAnalyticVolumes)
{
  // [0,1]^3 and [0.5,1.5]^3 overlap in a cube of edge 0.5 (volume 0.125).
  auto a = box(0, 0, 0, 1.0);
  auto b = box(0.5, 0.5, 0.5, 1.0);
  const auto u = booleanOperation(a, b, BooleanOperation::Union);
  const auto i = booleanOperation(a, b, BooleanOperation::Intersection);
  const auto d = booleanOperation(a, b, BooleanOperation::Difference);
  EXPECT_NEAR(u.Volume, 2.0 - 0.125, 1e-12);
  EXPECT_NEAR(i.Volume, 0.125, 1e-12);
  EXPECT_NEAR(d.Volume, 1.0 - 0.125, 1e-12);
  EXPECT_NEAR(vtkVolume(u.Mesh), 1.875, 1e-9);
  EXPECT_NEAR(measureMesh(i.Mesh).Volume, 0.125, 1e-12);
  EXPECT_NEAR(measureMesh(d.Mesh).Volume, 0.875, 1e-12);
  EXPECT_TRUE(u.Closed && i.Closed && d.Closed);
  expectValidSolid(u.Mesh, "union");
  expectValidSolid(i.Mesh, "intersection");
  expectValidSolid(d.Mesh, "difference");
  // Surface area of the union: 2 * 6 - 6 * 0.25 (the hidden faces of the overlap) = 10.5.
  EXPECT_NEAR(measureMesh(u.Mesh).Area, 10.5, 1e-12);
}

TEST(MeshBoolean, CubesSharingFacesCoplanar)
{
  // Coplanar faces, the classic failure of floating-point CSG: [0,1]^3 and [0,1]x[0,1]x[0.5,2].
  const double c1[3] = { 0.5, 0.5, 0.5 }, s1[3] = { 1, 1, 1 };
  const double c2[3] = { 0.5, 0.5, 1.25 }, s2[3] = { 1, 1, 1.5 };
  auto a = makeCsgBox(c1, s1);
  auto b = makeCsgBox(c2, s2);
  const auto u = booleanOperation(a, b, BooleanOperation::Union);
  EXPECT_NEAR(u.Volume, 2.0, 1e-12);
  const auto d = booleanOperation(a, b, BooleanOperation::Difference);
  EXPECT_NEAR(d.Volume, 0.5, 1e-12);
  const auto i = booleanOperation(a, b, BooleanOperation::Intersection);
  EXPECT_NEAR(i.Volume, 0.5, 1e-12);
  expectValidSolid(u.Mesh, "coplanar union");
  expectValidSolid(d.Mesh, "coplanar difference");
  expectValidSolid(i.Mesh, "coplanar intersection");
}

TEST(MeshBoolean, SphereCubeAgainstAnalyticVolumes)
{
  // A unit sphere about the origin, turned by generic angles so that no vertex lies on the
  // cube's faces or edges, against the cube [0,2]^3, which holds one octant of the ball:
  // intersection pi/6, sphere minus cube 7/8 of the ball, cube minus sphere 8 - pi/6.
  vtkNew<vtkTransform> turn;
  turn->RotateX(7.3);
  turn->RotateY(-4.1);
  vtkNew<vtkTransformPolyDataFilter> turned;
  turned->SetInputData(sphere(0, 0, 0, 1.0, 96));
  turned->SetTransform(turn);
  turned->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  turned->Update();
  vtkPolyData* s = turned->GetOutput();
  auto c = box(0, 0, 0, 2.0);
  const double vs = measureMesh(s).Volume;
  const double vc = 8.0;
  const double ball = 4.0 / 3.0 * Pi;
  EXPECT_NEAR(vs, ball, 0.003 * ball); // the polyhedron against the smooth sphere
  const auto i = booleanOperation(s, c, BooleanOperation::Intersection);
  const auto u = booleanOperation(s, c, BooleanOperation::Union);
  const auto d = booleanOperation(s, c, BooleanOperation::Difference);
  const auto d2 = booleanOperation(c, s, BooleanOperation::Difference);
  EXPECT_NEAR(i.Volume, Pi / 6.0, 0.004 * Pi / 6.0);
  EXPECT_NEAR(d.Volume, 7.0 * ball / 8.0, 0.004 * ball);
  EXPECT_NEAR(d2.Volume, 8.0 - Pi / 6.0, 0.004);
  EXPECT_NEAR(u.Volume, 8.0 + 7.0 * ball / 8.0, 0.004 * ball);
  // Inclusion-exclusion holds exactly for the polyhedra (measured without CGAL).
  const double vi = measureMesh(i.Mesh).Volume;
  EXPECT_NEAR(measureMesh(u.Mesh).Volume + vi, vs + vc, 1e-9);
  EXPECT_NEAR(measureMesh(d.Mesh).Volume + vi, vs, 1e-9);
  EXPECT_NEAR(measureMesh(d2.Mesh).Volume + vi, vc, 1e-9);
  for (const auto* result : { &i, &u, &d, &d2 })
  {
    EXPECT_TRUE(result->Closed);
    EXPECT_EQ(result->RepairedResultTriangles, 0);
    expectValidSolid(result->Mesh, "sphere-cube");
    EXPECT_NEAR(vtkVolume(result->Mesh), result->Volume, 1e-9 * (1 + result->Volume));
  }
}

TEST(MeshBoolean, DegenerateContactStaysClosedAndManifold)
{
  // The sphere's pole lies exactly on an edge of the cube and the cube's corner is the
  // sphere's centre: exact predicates decide every contact; the result stays a closed
  // 2-manifold with the right volumes (rounding the exact points may leave slivers).
  auto s = sphere(0, 0, 0, 1.0, 64);
  auto c = box(0, 0, 0, 2.0);
  const double vs = measureMesh(s).Volume;
  const auto i = booleanOperation(s, c, BooleanOperation::Intersection);
  const auto d = booleanOperation(s, c, BooleanOperation::Difference);
  for (const auto* result : { &i, &d })
  {
    const MeshMeasures m = measureMesh(result->Mesh);
    EXPECT_TRUE(result->Closed);
    EXPECT_EQ(m.BoundaryEdges, 0);
    EXPECT_EQ(m.NonManifoldEdges, 0);
    EXPECT_EQ(m.InconsistentEdges, 0);
  }
  EXPECT_NEAR(measureMesh(i.Mesh).Volume + measureMesh(d.Mesh).Volume, vs, 1e-9);
  EXPECT_NEAR(i.Volume, Pi / 6.0, 0.005 * Pi / 6.0);
}

TEST(MeshBoolean, TwoSpheresLens)
{
  // Two unit spheres with centres d apart: the lens has volume pi (4r + d)(2r - d)^2 / 12
  // for the smooth spheres; the union 2 * 4/3 pi - lens. (Different tessellations and an
  // off-axis offset: mirror-symmetric inputs put the two sides' intersection points within
  // rounding of each other.)
  auto a = sphere(0, 0, 0, 1.0, 128);
  auto b = sphere(1.0, 0.01, 0.02, 1.0, 100);
  const double dist = std::sqrt(1.0 + 0.0001 + 0.0004);
  const double lens = Pi * (4.0 + dist) * (2.0 - dist) * (2.0 - dist) / 12.0;
  const auto i = booleanOperation(a, b, BooleanOperation::Intersection);
  const auto u = booleanOperation(a, b, BooleanOperation::Union);
  EXPECT_NEAR(i.Volume, lens, 0.003 * lens);
  EXPECT_NEAR(u.Volume, 8.0 * Pi / 3.0 - lens, 0.003 * 8.0);
  // Inclusion-exclusion holds exactly for the polyhedra.
  EXPECT_NEAR(u.Volume + i.Volume, measureMesh(a).Volume + measureMesh(b).Volume, 1e-9);
  expectValidSolid(i.Mesh, "lens");
  expectValidSolid(u.Mesh, "two spheres");
}

TEST(MeshBoolean, DisjointIntersectionIsEmpty)
{
  auto a = box(0, 0, 0, 1.0);
  auto b = box(3, 0, 0, 1.0);
  const auto i = booleanOperation(a, b, BooleanOperation::Intersection);
  EXPECT_EQ(i.Triangles, 0);
  EXPECT_NEAR(i.Volume, 0.0, 1e-15);
  const auto u = booleanOperation(a, b, BooleanOperation::Union);
  EXPECT_NEAR(u.Volume, 2.0, 1e-12);
}

TEST(MeshBoolean, InwardFacingInputIsReoriented)
{
  auto a = box(0, 0, 0, 1.0);
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(box(0.5, 0, 0, 1.0));
  reverse->ReverseCellsOn();
  reverse->Update();
  ASSERT_LT(measureMesh(reverse->GetOutput()).Volume, 0.0);
  const auto u = booleanOperation(a, reverse->GetOutput(), BooleanOperation::Union);
  EXPECT_NEAR(u.Volume, 1.5, 1e-12);
}

TEST(MeshBoolean, OpenInputIsRejectedByName)
{
  auto s = sphere(0, 0, 0, 1.0, 16);
  // Remove one triangle: 3 boundary edges.
  vtkNew<vtkPolyData> open;
  open->SetPoints(s->GetPoints());
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 1; c < s->GetNumberOfCells(); ++c)
  {
    s->GetCellPoints(c, ids);
    cells->InsertNextCell(ids);
  }
  open->SetPolys(cells);
  try
  {
    booleanOperation(open, box(0, 0, 0, 1), BooleanOperation::Union, {}, "holey.stl", "cube");
    FAIL() << "an open mesh must be rejected";
  }
  catch (const Error& e)
  {
    EXPECT_EQ(e.subject(), "holey.stl");
    EXPECT_EQ(e.reason(), "mesh is not closed: 3 boundary edges (CSG needs a watertight surface)");
  }
}

TEST(MeshBoolean, SelfIntersectingInputIsRejected)
{
  // Two overlapping closed spheres in one mesh: closed, but self-intersecting.
  vtkNew<vtkAppendPolyData> both;
  both->AddInputData(sphere(0, 0, 0, 1.0, 16));
  both->AddInputData(sphere(0.5, 0, 0, 1.0, 16));
  both->Update();
  try
  {
    booleanOperation(
      box(0, 0, 0, 1), both->GetOutput(), BooleanOperation::Difference, {}, "cube", "twins.vtp");
    FAIL() << "a self-intersecting mesh must be rejected";
  }
  catch (const Error& e)
  {
    EXPECT_EQ(e.subject(), "twins.vtp");
    EXPECT_NE(e.reason().find("mesh self-intersects: "), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("pairs of intersecting triangles"), std::string::npos) << e.what();
  }
  const SolidCheck c = checkSolid(both->GetOutput(), "twins", true);
  EXPECT_TRUE(c.Closed);
  EXPECT_TRUE(c.SelfIntersecting);
}

TEST(MeshBoolean, SelfIntersectionFarFromTheCutIsRejectedInBothKernels)
{
  // The whole-mesh test runs beside the corefinement: a self-intersection the corefinement
  // never sees (the twins lie far from the box they are cut with, here the first operand so
  // its test runs while the second input is still on its thread) is still an error, in both
  // kernels, every time (a rejected mesh is never cached as checked).
  vtkNew<vtkAppendPolyData> twins;
  twins->AddInputData(sphere(10, 0, 0, 1.0, 16));
  twins->AddInputData(sphere(10.5, 0, 0, 1.0, 16));
  vtkNew<vtkAppendPolyData> withBall;
  withBall->AddInputConnection(twins->GetOutputPort());
  withBall->AddInputData(sphere(0.4, 0, 0, 0.5, 16)); // this part meets the box
  withBall->Update();
  for (const bool exact : { true, false, true })
  {
    BooleanOptions options;
    options.ExactConstructions = exact;
    try
    {
      booleanOperation(withBall->GetOutput(),
        box(0, 0, 0, 1),
        BooleanOperation::Union,
        options,
        "twins.vtp",
        "cube");
      FAIL() << "a self-intersecting mesh must be rejected (exact " << exact << ")";
    }
    catch (const Error& e)
    {
      EXPECT_EQ(e.subject(), "twins.vtp");
      EXPECT_NE(e.reason().find("mesh self-intersects: "), std::string::npos) << e.what();
    }
  }
  // Without the whole-mesh test the far self-intersection goes unnoticed: the result exists.
  BooleanOptions local;
  local.CheckSelfIntersections = false;
  const BooleanResult r = booleanOperation(
    withBall->GetOutput(), box(0, 0, 0, 1), BooleanOperation::Union, local, "twins.vtp", "cube");
  EXPECT_GT(r.Triangles, 0);
}

TEST(MeshBoolean, NonManifoldAndEmptyInputsAreRejected)
{
  vtkNew<vtkPolyData> empty;
  EXPECT_THROW(booleanOperation(empty, box(0, 0, 0, 1), BooleanOperation::Union), Error);
  // Three triangles on one edge.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0, -1, 0);
  points->InsertNextPoint(0, 0, 1);
  vtkNew<vtkCellArray> cells;
  const vtkIdType t[3][3] = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  for (const auto& tri : t)
  {
    cells->InsertNextCell(3, tri);
  }
  vtkNew<vtkPolyData> fin;
  fin->SetPoints(points);
  fin->SetPolys(cells);
  try
  {
    booleanOperation(fin, box(0, 0, 0, 1), BooleanOperation::Union, {}, "fin.ply", "cube");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_EQ(e.subject(), "fin.ply");
    EXPECT_NE(e.reason().find("2-manifold"), std::string::npos) << e.what();
  }
}

TEST(MeshBoolean, ParseOperation)
{
  EXPECT_EQ(parseBooleanOperation("union"), BooleanOperation::Union);
  EXPECT_EQ(parseBooleanOperation("Intersection"), BooleanOperation::Intersection);
  EXPECT_EQ(parseBooleanOperation("difference"), BooleanOperation::Difference);
  EXPECT_THROW(parseBooleanOperation("xor"), Error);
}

TEST(BooleanFilter, PipelineAndErrors)
{
  vtkNew<vtkPxBooleanFilter> filter;
  filter->SetInputData(0, box(0, 0, 0, 1.0));
  filter->SetInputData(1, box(0.5, 0.5, 0.5, 1.0));
  filter->SetOperationToDifference();
  filter->Update();
  EXPECT_TRUE(filter->GetResultClosed());
  EXPECT_NEAR(filter->GetResultVolume(), 0.875, 1e-12);
  EXPECT_NEAR(measureMesh(filter->GetOutput()).Volume, 0.875, 1e-12);
  EXPECT_TRUE(filter->GetLastError().empty());

  // An open input: a VTK error, an empty output, the reason kept.
  vtkNew<vtkPolyData> open;
  open->DeepCopy(box(0, 0, 0, 1.0));
  open->GetPolys()->Initialize();
  vtkNew<vtkCellArray> one;
  const vtkIdType tri[3] = { 0, 1, 2 };
  one->InsertNextCell(3, tri);
  open->SetPolys(one);
  filter->SetInputData(1, open);
  filter->GlobalWarningDisplayOff();
  filter->Update();
  filter->GlobalWarningDisplayOn();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_NE(filter->GetLastError().find("input 1: mesh is not closed"), std::string::npos)
    << filter->GetLastError();
}

TEST(MeshBoolean, SpotAndSphereVolumesAddUp)
{
  // Keenan Crane's Spot (public domain, closed genus 0), copied to tests/data/Modeling. Its OBJ
  // duplicates points along texture seams; the conversion merges them.
  const std::string dir = std::string(PARALLAX_TEST_DATA_DIR) + "/Modeling";
  ASSERT_TRUE(std::filesystem::exists(dir + "/spot_triangulated.obj"));
  vtkSmartPointer<vtkDataObject> data =
    ReaderRegistry::instance().read(dir + "/spot_triangulated.obj");
  auto* spot = vtkPolyData::SafeDownCast(data);
  ASSERT_NE(spot, nullptr);
  const MeshMeasures spotFacts = measureMesh(spot);
  EXPECT_EQ(spotFacts.Triangles, 5856); // PROVENANCE: 2,930 V / 5,856 F
  EXPECT_EQ(spotFacts.Points, 2930);
  EXPECT_TRUE(spotFacts.closed());
  const std::string sphereLeaf =
    R"({"primitive": "sphere", "center": [0.2, 0.5, 0.3], "radius": 0.35, "resolution": 48})";
  const auto difference = CsgTree::fromJson(
    R"({"op": "difference", "children": [{"file": "spot_triangulated.obj"}, )" + sphereLeaf + "]}",
    "spot-tree",
    dir)
                            .evaluate();
  const auto intersection =
    CsgTree::fromJson(R"({"op": "intersection", "children": [{"file": "spot_triangulated.obj"}, )" +
                        sphereLeaf + "]}",
      "spot-tree",
      dir)
      .evaluate();
  expectValidSolid(difference, "spot minus sphere");
  expectValidSolid(intersection, "spot and sphere");
  const double vd = measureMesh(difference).Volume;
  const double vi = measureMesh(intersection).Volume;
  EXPECT_GT(vi, 0.01 * spotFacts.Volume); // the sphere really cuts Spot
  EXPECT_NEAR(vd + vi, spotFacts.Volume, 1e-9 * spotFacts.Volume);
}

TEST(MeshBoolean, SharedCadPartMinusCylinder)
{
  // The machined CAD part (VTK data, watertight genus 10; tests/data/README.md).
  const std::string path = std::string(PARALLAX_TEST_DATA_DIR) + "/42400-IDGH.stl";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << "test data not present: " << path;
  }
  vtkSmartPointer<vtkDataObject> data = ReaderRegistry::instance().read(path);
  auto* part = vtkPolyData::SafeDownCast(data);
  ASSERT_NE(part, nullptr);
  const MeshMeasures facts = measureMesh(part);
  EXPECT_EQ(facts.Triangles, 11036);
  ASSERT_TRUE(facts.closed());
  double b[6];
  part->GetBounds(b);
  const double c[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  const double r = 0.2 * std::min(b[1] - b[0], b[3] - b[2]);
  auto drill = makeCsgCylinder(c, r, 1.5 * (b[5] - b[4]), 64);
  const auto d = booleanOperation(part, drill, BooleanOperation::Difference, {}, path, "drill");
  const auto i = booleanOperation(part, drill, BooleanOperation::Intersection, {}, path, "drill");
  expectValidSolid(d.Mesh, "part minus drill");
  EXPECT_NEAR(d.Volume + i.Volume, std::abs(facts.Volume), 1e-9 * std::abs(facts.Volume));
}
