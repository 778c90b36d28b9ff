// SPDX-License-Identifier: GPL-3.0-or-later
// Vertex normals through OpenMesh (seed III.2.2 step 1) against hand-computed averages and
// against vtkPolyDataNormals where the two rules agree.
#include "pxError.h"
#include "pxFilterRegistry.h"
#include "pxVertexNormals.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCubeSource.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
#include <vector>

using namespace parallax;

namespace
{
using V3 = std::array<double, 3>;

vtkSmartPointer<vtkPolyData> mesh(const std::vector<V3>& points,
  std::initializer_list<std::initializer_list<vtkIdType>> cells)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  for (const V3& p : points)
  {
    pts->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& c : cells)
  {
    polys->InsertNextCell(c);
  }
  poly->SetPoints(pts);
  poly->SetPolys(polys);
  return poly;
}

V3 normalAt(vtkPolyData* poly, vtkIdType i)
{
  V3 n{ 0, 0, 0 };
  vtkDataArray* normals = poly->GetPointData()->GetNormals();
  EXPECT_NE(normals, nullptr);
  if (!normals || i >= normals->GetNumberOfTuples())
  {
    ADD_FAILURE() << "no normal for point " << i;
    return n;
  }
  normals->GetTuple(i, n.data());
  return n;
}

V3 unit(const V3& v)
{
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return { v[0] / l, v[1] / l, v[2] / l };
}

V3 weighted(std::initializer_list<std::pair<double, V3>> terms)
{
  V3 s{ 0, 0, 0 };
  for (const auto& [w, n] : terms)
  {
    const V3 u = unit(n);
    for (int k = 0; k < 3; ++k)
    {
      s[static_cast<std::size_t>(k)] += w * u[static_cast<std::size_t>(k)];
    }
  }
  return unit(s);
}

void expectNear(const V3& a, const V3& b, double tol, const char* what)
{
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(a[static_cast<std::size_t>(k)], b[static_cast<std::size_t>(k)], tol)
      << what << " component " << k;
  }
}

vtkSmartPointer<vtkPolyData> run(vtkPolyData* in, VertexNormals::Weighting w, double feature)
{
  VertexNormals n;
  n.Weights = w;
  n.FeatureAngle = feature;
  return n.compute(in);
}

// The corner tetrahedron O, X, Y, Z with outward faces (normals -z, -y, -x, (1,1,1)/sqrt 3).
vtkSmartPointer<vtkPolyData> tetrahedron()
{
  return mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
    { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } });
}
} // namespace

TEST(VertexNormals, TetrahedronByHand)
{
  const double pi = std::acos(-1.0);
  const V3 mx{ -1, 0, 0 }, my{ 0, -1, 0 }, mz{ 0, 0, -1 }, s{ 1, 1, 1 };
  // At O: three right angles on three faces of area 1/2: every rule gives -(1,1,1)/sqrt 3.
  for (auto w : { VertexNormals::Weighting::Unweighted,
         VertexNormals::Weighting::Area,
         VertexNormals::Weighting::Angle })
  {
    auto out = run(tetrahedron(), w, 180.0);
    ASSERT_EQ(out->GetNumberOfPoints(), 4);
    expectNear(normalAt(out, 0), unit({ -1, -1, -1 }), 1e-6, VertexNormals::weightingName(w));
  }
  // At X: faces z = 0 and y = 0 (area 1/2, angle 45 deg) and the slanted face (area
  // sqrt(3)/2, angle 60 deg).
  expectNear(normalAt(run(tetrahedron(), VertexNormals::Weighting::Unweighted, 180), 1),
    weighted({ { 1, mz }, { 1, my }, { 1, s } }),
    1e-6,
    "unweighted");
  // Area: 1/2 (0,0,-1) + 1/2 (0,-1,0) + sqrt(3)/2 (1,1,1)/sqrt(3) = (1/2, 0, 0): exactly +x.
  expectNear(normalAt(run(tetrahedron(), VertexNormals::Weighting::Area, 180), 1),
    V3{ 1, 0, 0 },
    1e-6,
    "area");
  expectNear(normalAt(run(tetrahedron(), VertexNormals::Weighting::Angle, 180), 1),
    weighted({ { pi / 4, mz }, { pi / 4, my }, { pi / 3, s } }),
    1e-6,
    "angle");
  (void)mx;
}

TEST(VertexNormals, FeatureAngleSplitsTheTetrahedronCorners)
{
  // The feature angle compares face normals: 90 deg between two axis faces, acos(-1/sqrt 3)
  // = 125.26 deg between an axis face and the slanted one. At 100 degrees only the three
  // edges at X, Y and Z to the slanted face are cut: O stays whole; X, Y and Z split into the
  // slanted face's copy and the copy of their two axis faces.
  VertexNormals n;
  n.FeatureAngle = 100.0;
  auto out = n.compute(tetrahedron());
  EXPECT_EQ(out->GetNumberOfPoints(), 4 + 3);
  EXPECT_EQ(n.splitVertices(), 3u);
  EXPECT_EQ(out->GetNumberOfPolys(), 4);
  expectNear(normalAt(out, 0), unit({ -1, -1, -1 }), 1e-6, "O");
  std::vector<V3> atX;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    if (p[0] == 1 && p[1] == 0 && p[2] == 0)
    {
      atX.push_back(normalAt(out, i));
    }
  }
  ASSERT_EQ(atX.size(), 2u);
  const V3 slanted = unit({ 1, 1, 1 }), axes = unit({ 0, -1, -1 });
  const bool firstIsSlanted = std::abs(atX[0][0] - slanted[0]) < 1e-6;
  expectNear(atX[firstIsSlanted ? 0 : 1], slanted, 1e-6, "X, slanted face");
  expectNear(atX[firstIsSlanted ? 1 : 0], axes, 1e-6, "X, axis faces");
  // 60 degrees: every edge is a cut; all four corners split into 3 (flat normals).
  n.FeatureAngle = 60.0;
  EXPECT_EQ(n.compute(tetrahedron())->GetNumberOfPoints(), 12);
  EXPECT_EQ(n.splitVertices(), 4u);
}

TEST(VertexNormals, TriangulatedCubeCornerNeedsAngleWeights)
{
  // A triangulated cube: a corner touches one or two triangles per face, depending on the
  // diagonals. Angle weights add 90 degrees per face, whatever the triangulation: exactly
  // (1,1,1)/sqrt 3 at every corner; the unweighted average leans towards the face with two
  // triangles there.
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(cube->GetOutputPort());
  tri->Update();
  vtkNew<vtkPolyData> input;
  input->DeepCopy(tri->GetOutput());
  input->GetPointData()->SetNormals(nullptr);
  // vtkCubeSource duplicates corners per face: merge them to get a closed mesh.
  vtkNew<vtkPoints> merged;
  std::map<std::array<double, 3>, vtkIdType> index;
  std::vector<vtkIdType> map(static_cast<std::size_t>(input->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> p;
    input->GetPoint(i, p.data());
    auto it = index.find(p);
    if (it == index.end())
    {
      it = index.emplace(p, merged->InsertNextPoint(p.data())).first;
    }
    map[static_cast<std::size_t>(i)] = it->second;
  }
  vtkNew<vtkCellArray> polys;
  auto cells = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCurrentCell(n, ids);
    std::vector<vtkIdType> m;
    for (vtkIdType k = 0; k < n; ++k)
    {
      m.push_back(map[static_cast<std::size_t>(ids[k])]);
    }
    polys->InsertNextCell(n, m.data());
  }
  vtkNew<vtkPolyData> closed;
  closed->SetPoints(merged);
  closed->SetPolys(polys);
  ASSERT_EQ(closed->GetNumberOfPoints(), 8);
  auto angle = run(closed, VertexNormals::Weighting::Angle, 180.0);
  auto plain = run(closed, VertexNormals::Weighting::Unweighted, 180.0);
  double worst = 0.0;
  for (vtkIdType i = 0; i < 8; ++i)
  {
    double p[3];
    closed->GetPoint(i, p);
    const V3 expected =
      unit({ p[0] > 0 ? 1.0 : -1.0, p[1] > 0 ? 1.0 : -1.0, p[2] > 0 ? 1.0 : -1.0 });
    expectNear(normalAt(angle, i), expected, 1e-6, "angle");
    const V3 u = normalAt(plain, i);
    worst = std::max(worst,
      std::acos(std::min(1.0, u[0] * expected[0] + u[1] * expected[1] + u[2] * expected[2])));
  }
  EXPECT_GT(worst * 180.0 / std::acos(-1.0), 5.0) << "unweighted should lean at some corner";
  // With the feature angle (30): every corner splits into 3 copies, one per face: the face
  // normals (a flat-shaded cube), whatever the weighting.
  VertexNormals split;
  split.FeatureAngle = 30.0;
  auto sharp = split.compute(closed);
  EXPECT_EQ(sharp->GetNumberOfPoints(), 24);
  EXPECT_EQ(split.splitVertices(), 8u);
  for (vtkIdType i = 0; i < sharp->GetNumberOfPoints(); ++i)
  {
    const V3 n = normalAt(sharp, i);
    EXPECT_NEAR(std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]), 1.0, 1e-6) << i;
  }
}

TEST(VertexNormals, FanWithUnequalAnglesByHand)
{
  // Centre C = O and two triangles: T1 = C, (1,0,0), (0,1,0) (normal +z, area 1/2, angle
  // 90 deg at C) and T2 = C, (0,1,0), (-1,-1,1) (normal (1,0,1)/sqrt 2, area sqrt(2)/2,
  // angle acos(-1/sqrt 3) = 125.26 deg at C).
  auto fan =
    mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { -1, -1, 1 } }, { { 0, 1, 2 }, { 0, 2, 3 } });
  const double pi = std::acos(-1.0);
  const V3 n1{ 0, 0, 1 }, n2{ 1, 0, 1 };
  const double a2 = std::acos(-1.0 / std::sqrt(3.0));
  EXPECT_NEAR(a2 * 180 / pi, 125.26, 0.01);
  expectNear(normalAt(run(fan, VertexNormals::Weighting::Unweighted, 180), 0),
    weighted({ { 1, n1 }, { 1, n2 } }),
    1e-6,
    "unweighted");
  expectNear(normalAt(run(fan, VertexNormals::Weighting::Area, 180), 0),
    weighted({ { 0.5, n1 }, { std::sqrt(2.0) / 2, n2 } }),
    1e-6,
    "area");
  expectNear(normalAt(run(fan, VertexNormals::Weighting::Angle, 180), 0),
    weighted({ { pi / 2, n1 }, { a2, n2 } }),
    1e-6,
    "angle");
  // The two faces meet at 45 degrees: a feature angle of 40 cuts the shared edge; the fan's
  // boundary edges cut anyway, so C splits in two, each with its face normal.
  VertexNormals n;
  n.FeatureAngle = 40.0;
  auto cut = n.compute(fan);
  EXPECT_EQ(cut->GetNumberOfPoints(), 5 + 1); // C and (0,1,0) split
  expectNear(normalAt(cut, 0), unit(n1), 1e-6, "first run keeps point 0");
}

TEST(VertexNormals, UnweightedAgreesWithVtkPolyDataNormals)
{
  // vtkPolyDataNormals averages unit face normals: the unweighted rule. On a sphere (no sharp
  // edges) the normals agree point by point.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->Update();
  vtkNew<vtkPolyData> input;
  input->DeepCopy(sphere->GetOutput());
  input->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkPolyDataNormals> vtk;
  vtk->SetInputData(input);
  vtk->SplittingOff();
  vtk->ConsistencyOff();
  vtk->AutoOrientNormalsOff();
  vtk->Update();
  auto ours = run(input, VertexNormals::Weighting::Unweighted, 180.0);
  ASSERT_EQ(ours->GetNumberOfPoints(), vtk->GetOutput()->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ours->GetNumberOfPoints(); ++i)
  {
    expectNear(normalAt(ours, i), normalAt(vtk->GetOutput(), i), 1e-5, "sphere");
  }
  // Through the filter registry, as `parallax apply` and the GUI run it.
  FilterRegistry registry;
  VertexNormals::registerFilter(registry);
  ASSERT_NE(registry.find("vertex-normals"), nullptr);
  FilterParameters p;
  registry.parseAssignment("vertex-normals", "weighting=unweighted", p);
  registry.parseAssignment("vertex-normals", "feature_angle=180", p);
  const vtkSmartPointer<vtkDataObject> result = registry.apply("vertex-normals", p, input);
  auto* applied = vtkPolyData::SafeDownCast(result);
  ASSERT_NE(applied, nullptr);
  expectNear(normalAt(applied, 5), normalAt(vtk->GetOutput(), 5), 1e-5, "registry");
  // Out-of-range values are refused before the filter runs.
  FilterParameters bad;
  registry.parseAssignment("vertex-normals", "weighting=cubic", bad);
  EXPECT_NE(registry.validate("vertex-normals", bad), "");
  EXPECT_THROW(registry.apply("vertex-normals", bad, input), Error);
  FilterParameters far;
  registry.parseAssignment("vertex-normals", "feature_angle=200", far);
  EXPECT_NE(registry.validate("vertex-normals", far), "");
}

TEST(VertexNormals, BadCellsAreErrorsNotCrashes)
{
  auto bad = mesh({ { 0, 0, 0 }, { 1, 0, 0 } }, { { 0, 1, 7 } });
  EXPECT_THROW(run(bad, VertexNormals::Weighting::Angle, 30), Error);
  // A non-manifold edge (three triangles on one edge): the third gets its own corners.
  auto fin = mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
  auto out = run(fin, VertexNormals::Weighting::Angle, 180);
  EXPECT_EQ(out->GetNumberOfPolys(), 3);
  EXPECT_GE(out->GetNumberOfPoints(), 5);
}
