// SPDX-License-Identifier: GPL-3.0-or-later
// The direct conversions and the grid self-intersection test of pxMeshBoolean give the same
// answers as CGAL's generic routines (BooleanOptions::ReferenceImplementation): add_face
// building, does_self_intersect / self_intersections, add_face copies between the kernels.
#include "pxCsgTree.h"
#include "pxError.h"
#include "pxMeshBoolean.h"
#include "pxMeshMeasures.h"
#include "pxReaderRegistry.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStaticPointLocator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

using namespace parallax;

namespace
{
vtkSmartPointer<vtkPolyData> sphere(double x, double y, double z, double r, int resolution)
{
  const double c[3] = { x, y, z };
  return makeCsgSphere(c, r, resolution);
}

vtkSmartPointer<vtkPolyData> box(double x, double y, double z, double size)
{
  const double c[3] = { x, y, z };
  const double s[3] = { size, size, size };
  return makeCsgBox(c, s);
}

vtkSmartPointer<vtkPolyData> mesh(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::vector<vtkIdType>>& polygons)
{
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  for (const auto& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& poly : polygons)
  {
    cells->InsertNextCell(static_cast<vtkIdType>(poly.size()), poly.data());
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(p);
  out->SetPolys(cells);
  return out;
}

/** A copy with every point moved along a random direction by up to `amount`. */
vtkSmartPointer<vtkPolyData> jittered(vtkPolyData* input, double amount, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    p->InsertNextPoint(x[0] + u(random), x[1] + u(random), x[2] + u(random));
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(p);
  out->SetPolys(input->GetPolys());
  return out;
}

/** The same facts from both implementations (volumes to rounding: other face rotations). */
void expectSameCheck(vtkPolyData* input, const std::string& what)
{
  const SolidCheck direct = checkSolid(input, what, true, false);
  const SolidCheck reference = checkSolid(input, what, true, true);
  EXPECT_EQ(direct.Triangles, reference.Triangles) << what;
  EXPECT_EQ(direct.BoundaryEdges, reference.BoundaryEdges) << what;
  EXPECT_EQ(direct.Closed, reference.Closed) << what;
  EXPECT_EQ(direct.SelfIntersecting, reference.SelfIntersecting) << what;
  EXPECT_EQ(direct.IntersectingPairs, reference.IntersectingPairs) << what;
  EXPECT_NEAR(direct.Volume, reference.Volume, 1e-12 * (1.0 + std::abs(reference.Volume))) << what;
}

/** The message of the parallax::Error that f throws ("" if none). */
template<class F>
std::string errorOf(F f)
{
  try
  {
    f();
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return std::string();
}

/**
 * The largest distance from a point of one mesh to the nearest point of the other (both ways).
 * The direct and the reference paths number halfedges differently, so the corefinement
 * constructs the same intersection points along other paths: equal up to their rounding.
 */
double pointSetDistance(vtkPolyData* a, vtkPolyData* b)
{
  double worst = 0.0;
  for (auto [from, to] : { std::pair<vtkPolyData*, vtkPolyData*>{ a, b }, { b, a } })
  {
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(to);
    locator->BuildLocator();
    for (vtkIdType i = 0; i < from->GetNumberOfPoints(); ++i)
    {
      double p[3];
      double q[3];
      from->GetPoint(i, p);
      to->GetPoint(locator->FindClosestPoint(p), q);
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
    }
  }
  return worst;
}

void expectSameBoolean(vtkPolyData* a, vtkPolyData* b, BooleanOperation op, const char* what)
{
  for (const bool exact : { true, false })
  {
    BooleanOptions direct;
    direct.ExactConstructions = exact;
    direct.CacheInputs = false;
    BooleanOptions reference = direct;
    reference.ReferenceImplementation = true;
    const BooleanResult d = booleanOperation(a, b, op, direct);
    const BooleanResult r = booleanOperation(a, b, op, reference);
    EXPECT_TRUE(d.Closed) << what;
    EXPECT_EQ(d.Closed, r.Closed) << what;
    EXPECT_EQ(d.Triangles, r.Triangles) << what << " exact " << exact;
    EXPECT_NEAR(d.Volume, r.Volume, 1e-12 * std::abs(r.Volume)) << what;
    EXPECT_EQ(d.RepairedResultTriangles, r.RepairedResultTriangles) << what;
    EXPECT_EQ(d.Mesh->GetNumberOfPoints(), r.Mesh->GetNumberOfPoints()) << what;
    EXPECT_LE(pointSetDistance(d.Mesh, r.Mesh), 1e-12 * d.Mesh->GetLength())
      << what << ": the same points up to rounding, exact " << exact;
    const MeshMeasures m = measureMesh(d.Mesh);
    EXPECT_TRUE(m.closed()) << what;
    EXPECT_GT(m.Volume, 0.0) << what;
  }
}
} // namespace

TEST(MeshBooleanPaths, SelfIntersectionCountsEqualCgalOnJitteredSpheres)
{
  // Strongly jittered spheres fold over themselves in many places: pairs sharing an edge,
  // sharing a vertex and disjoint ones all occur. The grid test must count exactly the pairs
  // CGAL's self_intersections reports.
  int intersecting = 0;
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    auto ball = sphere(0, 0, 0, 1.0, 24 + 4 * static_cast<int>(seed));
    auto bumpy = jittered(ball, 0.02 * seed, seed);
    const SolidCheck direct = checkSolid(bumpy, "bumpy", true, false);
    const SolidCheck reference = checkSolid(bumpy, "bumpy", true, true);
    EXPECT_EQ(direct.SelfIntersecting, reference.SelfIntersecting) << seed;
    EXPECT_EQ(direct.IntersectingPairs, reference.IntersectingPairs) << seed;
    intersecting += reference.SelfIntersecting ? 1 : 0;
  }
  EXPECT_GE(intersecting, 3); // the test really sees self-intersections
  // Smooth spheres have none.
  expectSameCheck(sphere(0, 0, 0, 1.0, 64), "sphere");
  EXPECT_FALSE(checkSolid(sphere(0, 0, 0, 1.0, 64), "sphere").SelfIntersecting);
}

TEST(MeshBooleanPaths, SelfIntersectionCasesEqualCgal)
{
  // Two overlapping spheres in one mesh (disjoint pairs only).
  vtkNew<vtkAppendPolyData> twins;
  twins->AddInputData(sphere(0, 0, 0, 1.0, 16));
  twins->AddInputData(sphere(0.5, 0, 0, 1.0, 16));
  twins->Update();
  expectSameCheck(twins->GetOutput(), "twins");
  EXPECT_GT(checkSolid(twins->GetOutput(), "twins").IntersectingPairs, 0);
  // A flat tetrahedron: its apex lies in the base plane inside the base, so the side triangles
  // fold onto the base (pairs sharing an edge, coplanar and overlapping).
  auto flat = mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.2, 0.2, 0 } },
    { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 } });
  expectSameCheck(flat, "flat tetrahedron");
  EXPECT_TRUE(checkSolid(flat, "flat").SelfIntersecting);
  // An octahedron whose top vertex is pushed through the bottom: pairs sharing a vertex and
  // disjoint pairs intersect.
  auto octahedron = [](const std::array<double, 3>& top)
  {
    return mesh({ { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, top, { 0, 0, -1 } },
      { { 0, 2, 4 },
        { 2, 1, 4 },
        { 1, 3, 4 },
        { 3, 0, 4 },
        { 2, 0, 5 },
        { 1, 2, 5 },
        { 3, 1, 5 },
        { 0, 3, 5 } });
  };
  expectSameCheck(octahedron({ 0, 0, 1 }), "octahedron");
  EXPECT_FALSE(checkSolid(octahedron({ 0, 0, 1 }), "octahedron").SelfIntersecting);
  // Apexes pushed down: nested (no intersection), inside, or out through the lower faces.
  const std::array<double, 3> apexes[] = { { 0, 0, -2 },
    { 0.2, 0, -0.5 },
    { 0.9, 0.9, -0.5 },
    { 1.5, 0.2, -0.5 },
    { 0, 0, 0 },
    { 0.3, 0.1, 0.5 } };
  for (const auto& apex : apexes)
  {
    expectSameCheck(octahedron(apex), "pushed octahedron");
  }
  EXPECT_TRUE(checkSolid(octahedron({ 0.9, 0.9, -0.5 }), "pushed").SelfIntersecting);
  // A thin sliver crossing a fan of small triangles (very uneven sizes).
  vtkNew<vtkAppendPolyData> mixed;
  mixed->AddInputData(sphere(0, 0, 0, 1.0, 48));
  mixed->AddInputData(mesh({ { -3, 0, 0 }, { 3, 0.01, 0 }, { 3, -0.01, 0.01 }, { 0, 0, 0.02 } },
    { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 } }));
  mixed->Update();
  expectSameCheck(mixed->GetOutput(), "sphere and a long sliver");
  EXPECT_TRUE(checkSolid(mixed->GetOutput(), "mixed").SelfIntersecting);
}

TEST(MeshBooleanPaths, BuildersAgreeOnBadAndOddInputs)
{
  // Open: the same boundary count.
  auto open = mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
    { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 } });
  expectSameCheck(open, "open tetrahedron");
  EXPECT_EQ(checkSolid(open, "open").BoundaryEdges, 3);
  // Three triangles on one edge, and a flipped triangle: the same error.
  auto fin = mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
  const std::string finError = errorOf([&] { checkSolid(fin, "fin.ply", true, false); });
  EXPECT_NE(finError.find("2-manifold"), std::string::npos) << finError;
  EXPECT_EQ(finError, errorOf([&] { checkSolid(fin, "fin.ply", true, true); }));
  auto flipped = mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
    { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 3, 0 } });
  const std::string flipError = errorOf([&] { checkSolid(flipped, "flip.stl", true, false); });
  EXPECT_FALSE(flipError.empty());
  EXPECT_EQ(flipError, errorOf([&] { checkSolid(flipped, "flip.stl", true, true); }));
  // Two tetrahedra sharing one vertex (a pinched, non-manifold point): both builders agree.
  auto pinched = mesh({ { 0, 0, 0 },
                        { 1, 0, 0 },
                        { 0, 1, 0 },
                        { 0, 0, 1 },
                        { -1, 0, 0 },
                        { 0, -1, 0 },
                        { 0, 0, -1 } },
    { { 0, 2, 1 },
      { 0, 1, 3 },
      { 1, 2, 3 },
      { 2, 0, 3 },
      { 0, 5, 4 },
      { 0, 4, 6 },
      { 4, 5, 6 },
      { 5, 0, 6 } });
  const std::string pinchedDirect = errorOf([&] { checkSolid(pinched, "pinched", true, false); });
  EXPECT_EQ(pinchedDirect, errorOf([&] { checkSolid(pinched, "pinched", true, true); }));
  if (pinchedDirect.empty())
  {
    expectSameCheck(pinched, "pinched");
  }
  // Quads, a repeated point, an unused point, float coordinates: the same mesh.
  vtkNew<vtkPoints> fp;
  fp->SetDataTypeToFloat();
  const float corners[9][3] = { { 0, 0, 0 },
    { 1, 0, 0 },
    { 1, 1, 0 },
    { 0, 1, 0 },
    { 0, 0, 1 },
    { 1, 0, 1 },
    { 1, 1, 1 },
    { 0, 1, 1 },
    { 5, 5, 5 } };
  for (const auto& c : corners)
  {
    fp->InsertNextPoint(c);
  }
  fp->InsertNextPoint(corners[0]); // point 9 repeats point 0
  vtkNew<vtkCellArray> quads;
  const vtkIdType q[6][4] = {
    { 9, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 }, { 3, 0, 4, 7 }
  };
  for (const auto& face : q)
  {
    quads->InsertNextCell(4, face);
  }
  vtkNew<vtkPolyData> cube;
  cube->SetPoints(fp);
  cube->SetPolys(quads);
  expectSameCheck(cube, "float quad cube");
  const SolidCheck c = checkSolid(cube, "cube");
  EXPECT_EQ(c.Triangles, 12);
  EXPECT_TRUE(c.Closed);
  EXPECT_NEAR(c.Volume, 1.0, 1e-15);
  // A point index out of range is an error naming the polygon.
  auto bad = mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 7 } });
  const std::string badError = errorOf([&] { checkSolid(bad, "bad.vtp", true, false); });
  EXPECT_NE(
    badError.find("polygon 0 refers to point 7, but the mesh has 3 points"), std::string::npos)
    << badError;
  EXPECT_EQ(badError, errorOf([&] { checkSolid(bad, "bad.vtp", true, true); }));
}

TEST(MeshBooleanPaths, BooleanResultsEqualTheReference)
{
  expectSameBoolean(sphere(0, 0, 0, 1.0, 40),
    sphere(0.5, 0.1, 0.05, 1.0, 40),
    BooleanOperation::Union,
    "sphere union sphere");
  expectSameBoolean(box(0, 0, 0, 1.0),
    sphere(0.4, 0.3, 0.2, 0.6, 32),
    BooleanOperation::Difference,
    "box minus sphere");
  expectSameBoolean(
    box(0, 0, 0, 1.0), box(0.5, 0.5, 0.5, 1.0), BooleanOperation::Intersection, "box and box");
  const std::string path = std::string(PARALLAX_TEST_DATA_DIR) + "/42400-IDGH.stl";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << "test data not present: " << path;
  }
  const vtkSmartPointer<vtkDataObject> data = ReaderRegistry::instance().read(path);
  auto* part = vtkPolyData::SafeDownCast(data);
  ASSERT_NE(part, nullptr);
  double b[6];
  part->GetBounds(b);
  const double c[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  auto drill =
    makeCsgCylinder(c, 0.2 * std::min(b[1] - b[0], b[3] - b[2]), 1.5 * (b[5] - b[4]), 64);
  expectSameCheck(part, "CAD part");
  expectSameBoolean(part, drill, BooleanOperation::Difference, "CAD part minus drill");
}

TEST(MeshBooleanPaths, StagesAreReportedPerThread)
{
  BooleanOptions options;
  options.CacheInputs = false;
  options.Parallel = false;
  const BooleanResult r = booleanOperation(
    sphere(0, 0, 0, 1.0, 24), sphere(0.5, 0, 0, 1.0, 24), BooleanOperation::Union, options);
  std::vector<std::string> names;
  double sum = 0.0;
  for (const auto& s : r.Stages)
  {
    names.push_back(s.Name);
    EXPECT_GE(s.CpuSeconds, 0.0) << s.Name;
    sum += s.CpuSeconds;
  }
  for (const char* expected : { "VTK -> Surface_mesh",
         "whole-mesh self-intersection test",
         "corefinement",
         "Surface_mesh -> VTK" })
  {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  EXPECT_NEAR(sum, r.ConvertSeconds + r.CheckSeconds + r.CorefineSeconds + r.OutputSeconds, 1e-9);
}

TEST(MeshBooleanPaths, UmbrellaShortcutKeepsCgalCounts)
{
  // The direct test skips the pairs of neighbours inside an umbrella that projects one to one
  // (all its triangles keep their orientation and go around their vertex once). Umbrellas that
  // go around twice, fold or are flipped must still be tested: the counts equal CGAL's.
  //
  // A double pyramid over a pentagram: the five triangles around each apex go around it twice
  // (their edges along the pentagram cross), so they intersect each other; every triangle
  // keeps its orientation in the projection along the axis.
  std::vector<std::array<double, 3>> points = { { 0, 0, 1 }, { 0, 0, -1 } };
  for (int k = 0; k < 5; ++k)
  {
    const double angle = 2.0 * vtkMath::Pi() * k / 5.0;
    points.push_back({ std::cos(angle), std::sin(angle), 0.0 });
  }
  std::vector<std::vector<vtkIdType>> triangles;
  for (int i = 0; i < 5; ++i)
  {
    const vtkIdType q0 = 2 + (2 * i) % 5;
    const vtkIdType q1 = 2 + (2 * (i + 1)) % 5;
    triangles.push_back({ 0, q0, q1 });
    triangles.push_back({ 1, q1, q0 });
  }
  auto pentagram = mesh(points, triangles);
  expectSameCheck(pentagram, "pentagram double pyramid");
  const SolidCheck star = checkSolid(pentagram, "pentagram");
  EXPECT_TRUE(star.Closed);
  EXPECT_TRUE(star.SelfIntersecting);
  EXPECT_GE(star.IntersectingPairs, 10); // each apex: its five triangles cross pairwise
  // The same through booleanOperation (validated inputs, the other entry of the test): the
  // same error, with the same pair count, as the reference.
  for (const bool exact : { true, false })
  {
    BooleanOptions direct;
    direct.CacheInputs = false;
    direct.ExactConstructions = exact;
    BooleanOptions reference = direct;
    reference.ReferenceImplementation = true;
    auto cube = box(0.5, 0.5, 0.5, 1.0);
    const std::string d = errorOf(
      [&] { booleanOperation(pentagram, cube, BooleanOperation::Union, direct, "star.off"); });
    EXPECT_NE(d.find("star.off: mesh self-intersects: "), std::string::npos) << d;
    EXPECT_EQ(d,
      errorOf([&]
        { booleanOperation(pentagram, cube, BooleanOperation::Union, reference, "star.off"); }));
  }

  // A fine sphere with one point pushed in: slightly (a dent, no intersection), through the
  // centre and out at the far side (its umbrella crosses the far triangles), and folded back
  // along the surface over its neighbours (its umbrella flips).
  auto ball = sphere(0, 0, 0, 1.0, 48);
  const vtkIdType moved = ball->GetNumberOfPoints() / 2 + 7;
  double p[3];
  ball->GetPoint(moved, p);
  double q[3] = { 0, 0, 0 };
  ball->GetPoint(moved + 1, q);
  const double moves[][3] = { { 0.97 * p[0], 0.97 * p[1], 0.97 * p[2] },
    { -1.02 * p[0], -1.02 * p[1], -1.02 * p[2] },
    { p[0] + 2.5 * (q[0] - p[0]), p[1] + 2.5 * (q[1] - p[1]), p[2] + 2.5 * (q[2] - p[2]) } };
  int intersecting = 0;
  for (const auto& to : moves)
  {
    vtkNew<vtkPoints> copy;
    copy->DeepCopy(ball->GetPoints());
    copy->SetPoint(moved, to);
    vtkNew<vtkPolyData> dented;
    dented->SetPoints(copy);
    dented->SetPolys(ball->GetPolys());
    expectSameCheck(dented, "sphere with a moved point");
    intersecting += checkSolid(dented, "dented").SelfIntersecting ? 1 : 0;
  }
  EXPECT_GE(intersecting, 2);
  // A finer sphere with a light jitter: most umbrellas are certified, the slivers at the poles
  // fold. The counts must still be CGAL's.
  auto fine = jittered(sphere(0, 0, 0, 1.0, 120), 0.003, 11);
  expectSameCheck(fine, "finely jittered sphere");
}
