// SPDX-License-Identifier: GPL-3.0-or-later
// Bezier and B-spline patches: corner interpolation, hand-evaluated points, normals, teapot.
#include "pxError.h"
#include "pxMeshMeasures.h"
#include "pxSplineSurface.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace parallax;

namespace
{
void expectPoint(const Vec3& got, const Vec3& want, double tol, const std::string& what)
{
  for (size_t k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(got[k], want[k], tol) << what << " component " << k;
  }
}

/** 4 x 4 net over the unit square (x = i/3, y = j/3) with the four inner points raised to 1. */
SplinePatch bump()
{
  SplinePatch p;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      const bool inner = (i == 1 || i == 2) && (j == 1 || j == 2);
      p.Points.push_back({ i / 3.0, j / 3.0, inner ? 1.0 : 0.0 });
    }
  }
  return p;
}
} // namespace

TEST(SplineSurface, BezierHandEvaluatedPoints)
{
  const SplinePatch p = bump();
  // At u = v = 1/2 the cubic Bernstein weights are (1, 3, 3, 1) / 8: the inner points weigh
  // (3/8 + 3/8)^2 = 9/16; x and y are linear in the net, so they reproduce u and v.
  expectPoint(p.point(0.5, 0.5), { 0.5, 0.5, 0.5625 }, 1e-15, "centre");
  // At u = 1/4: weights (27, 27, 9, 1) / 64, inner sum 36/64 = 9/16; v = 1/2: 3/4.
  expectPoint(p.point(0.25, 0.5), { 0.25, 0.5, 27.0 / 64.0 }, 1e-15, "u = 1/4");
  // de Casteljau by hand on the curve z = (0, 1, 1, 0) at t = 1/2: 1/2, 1, 1/2 -> 3/4, 3/4 -> 3/4.
  const Vec3 q = deCasteljau({ { 0, 0, 0 }, { 1, 0, 1 }, { 2, 0, 1 }, { 3, 0, 0 } }, 0.5);
  expectPoint(q, { 1.5, 0.0, 0.75 }, 1e-15, "curve");
}

TEST(SplineSurface, BezierDerivativesAndNormal)
{
  const SplinePatch p = bump();
  Vec3 s, du, dv;
  p.evaluate(0.5, 0.5, s, du, dv);
  // By symmetry the centre is a maximum: dz/du = dz/dv = 0, dx/du = 1, dy/dv = 1.
  expectPoint(du, { 1.0, 0.0, 0.0 }, 1e-14, "du");
  expectPoint(dv, { 0.0, 1.0, 0.0 }, 1e-14, "dv");
  expectPoint(p.normal(0.5, 0.5), { 0.0, 0.0, 1.0 }, 1e-14, "normal");
  // Finite differences at a generic point.
  const double h = 1e-6;
  p.evaluate(0.3, 0.7, s, du, dv);
  const Vec3 a = p.point(0.3 + h, 0.7), b = p.point(0.3 - h, 0.7);
  const Vec3 c = p.point(0.3, 0.7 + h), d = p.point(0.3, 0.7 - h);
  for (size_t k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(du[k], (a[k] - b[k]) / (2 * h), 1e-8);
    EXPECT_NEAR(dv[k], (c[k] - d[k]) / (2 * h), 1e-8);
  }
}

TEST(SplineSurface, TeapotPatchesInterpolateCorners)
{
  const auto patches = utahTeapotPatches();
  ASSERT_EQ(patches.size(), 32u);
  for (size_t i = 0; i < patches.size(); ++i)
  {
    const SplinePatch& p = patches[i];
    ASSERT_EQ(p.Points.size(), 16u);
    const std::string what = "teapot patch " + std::to_string(i + 1);
    expectPoint(p.point(0, 0), p.Points[0], 1e-15, what + " (0,0)");
    expectPoint(p.point(0, 1), p.Points[3], 1e-15, what + " (0,1)");
    expectPoint(p.point(1, 0), p.Points[12], 1e-15, what + " (1,0)");
    expectPoint(p.point(1, 1), p.Points[15], 1e-15, what + " (1,1)");
    // Against the tensor Bernstein form at (1/2, 1/2): weights (1,3,3,1)/8 each way.
    const double w[4] = { 1 / 8.0, 3 / 8.0, 3 / 8.0, 1 / 8.0 };
    Vec3 want{ 0, 0, 0 };
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        for (size_t k = 0; k < 3; ++k)
        {
          want[k] += w[r] * w[c] * p.Points[static_cast<size_t>(4 * r + c)][k];
        }
      }
    }
    expectPoint(p.point(0.5, 0.5), want, 1e-14, what + " centre");
  }
  // First rim patch by hand: rows are z = 2.4, 2.53125, 2.53125, 2.4; at u = 1/2 weights
  // 1/8, 3/8, 3/8, 1/8 -> z = 2.4/4 + 2.53125*3/4 = 2.4984375.
  EXPECT_NEAR(patches[0].point(0.5, 0.0)[2], 2.4984375, 1e-15);
}

TEST(SplineSurface, TeapotTessellation)
{
  const auto patches = utahTeapotPatches();
  auto mesh = tessellatePatches(patches, 8);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 32 * 81);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 32 * 128);
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
  {
    double n[3];
    normals->GetTuple(i, n);
    ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-6) << "point " << i;
  }
  double b[6];
  mesh->GetBounds(b);
  // The bottom lies in z = 0, the lid knob's top point is (0, 0, 3.15); the body's widest
  // circle has radius 2 (control points at radius 2 on the u = const boundary curves).
  EXPECT_NEAR(b[4], 0.0, 1e-12);
  EXPECT_NEAR(b[5], 3.15, 1e-12);
  EXPECT_NEAR(b[3], 2.0, 1e-3);
  EXPECT_NEAR(b[2], -2.0, 1e-3);
  // Outward normals: the nearly closed surface (body, lid, bottom; handle and spout are open
  // tubes) has a positive signed volume, and the normal at the body's widest point is +x.
  EXPECT_GT(measureMesh(mesh).Volume, 10.0);
  const Vec3 n = patches[4].normal(1.0, 1.0); // body patch, corner (2, 0, 0.9) after reversal
  expectPoint(patches[4].point(1.0, 1.0), { 2.0, 0.0, 0.9 }, 1e-15, "body corner");
  EXPECT_GT(n[0], 0.99);
  // Area converges: resolution 16 and 32 agree to 0.5 %.
  const double a16 = measureMesh(tessellatePatches(patches, 16)).Area;
  const double a32 = measureMesh(tessellatePatches(patches, 32)).Area;
  EXPECT_NEAR(a16, a32, 0.005 * a32);
}

TEST(SplineSurface, ClampedBSplineEqualsBezierAndInterpolatesCorners)
{
  SplinePatch bezier = utahTeapotPatches()[5];
  SplinePatch bspline = bezier;
  bspline.Type = SplinePatch::Kind::BSpline;
  bspline.Clamped = true;
  for (double u : { 0.0, 0.2, 0.5, 0.9, 1.0 })
  {
    for (double v : { 0.0, 0.35, 0.75, 1.0 })
    {
      expectPoint(bspline.point(u, v), bezier.point(u, v), 1e-13, "clamped = bezier");
      Vec3 p1, du1, dv1, p2, du2, dv2;
      bezier.evaluate(u, v, p1, du1, dv1);
      bspline.evaluate(u, v, p2, du2, dv2);
      expectPoint(du2, du1, 1e-12, "du");
      expectPoint(dv2, dv1, 1e-12, "dv");
    }
  }
  // A larger clamped net (6 x 5) still interpolates its corners.
  SplinePatch big;
  big.Type = SplinePatch::Kind::BSpline;
  big.Clamped = true;
  big.Rows = 6;
  big.Columns = 5;
  for (int i = 0; i < 6; ++i)
  {
    for (int j = 0; j < 5; ++j)
    {
      big.Points.push_back({ double(i), double(j), std::sin(i + 2.0 * j) });
    }
  }
  expectPoint(big.point(0, 0), big.Points[0], 1e-14, "corner 00");
  expectPoint(big.point(0, 1), big.Points[4], 1e-14, "corner 01");
  expectPoint(big.point(1, 0), big.Points[25], 1e-14, "corner 10");
  expectPoint(big.point(1, 1), big.Points[29], 1e-14, "corner 11");
}

TEST(SplineSurface, UniformCubicBSplineKnotValues)
{
  // Uniform cubic B-spline over a 5 x 4 net: at the knots the weights are (1, 4, 1) / 6.
  SplinePatch p;
  p.Type = SplinePatch::Kind::BSpline;
  p.Rows = 5;
  p.Columns = 4;
  for (int i = 0; i < 5; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      p.Points.push_back({ double(i * i), double(j), double(i * j) });
    }
  }
  // u = 0 is knot 3 (rows 0, 1, 2), v = 0 is knot 3 (columns 0, 1, 2); with 5 rows the domain
  // [3, 5] has its middle knot 4 at u = 1/2 (rows 1, 2, 3).
  auto expected = [&](int r0, int c0)
  {
    const double w[3] = { 1 / 6.0, 4 / 6.0, 1 / 6.0 };
    Vec3 s{ 0, 0, 0 };
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        for (size_t k = 0; k < 3; ++k)
        {
          s[k] += w[a] * w[b] * p.Points[static_cast<size_t>((r0 + a) * 4 + c0 + b)][k];
        }
      }
    }
    return s;
  };
  expectPoint(p.point(0, 0), expected(0, 0), 1e-14, "u=0 v=0");
  expectPoint(p.point(0.5, 0), expected(1, 0), 1e-14, "u=1/2 v=0");
  expectPoint(p.point(1, 1), expected(2, 1), 1e-14, "u=1 v=1");
  // Uniform B-splines reproduce linear functions: y = j gives y(v) = 1 + v on [3, 4].
  EXPECT_NEAR(p.point(0.3, 0.25)[1], 1.25, 1e-14);
}

TEST(SplineSurface, BptFileMatchesBuiltInTeapot)
{
  const auto fromFile =
    readSplinePatches(std::string(PARALLAX_TEST_DATA_DIR) + "/Modeling/teapot.bpt");
  const auto builtIn = utahTeapotPatches();
  ASSERT_EQ(fromFile.size(), builtIn.size());
  for (size_t i = 0; i < builtIn.size(); ++i)
  {
    ASSERT_EQ(fromFile[i].Points.size(), 16u);
    for (size_t k = 0; k < 16; ++k)
    {
      expectPoint(fromFile[i].Points[k], builtIn[i].Points[k], 0.0, "bpt");
    }
  }
  // Round trip through the writer (17 significant digits: exact).
  const std::string text = formatBpt(builtIn);
  EXPECT_EQ(text.rfind("32\n3 3\n0 -1.3999999999999999 2.3999999999999999\n", 0), 0u);
  const std::string copy = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/teapot-copy.bpt";
  std::ofstream(copy) << text;
  const auto back = readSplinePatches(copy);
  ASSERT_EQ(back.size(), 32u);
  expectPoint(back[31].Points[15], builtIn[31].Points[15], 0.0, "round trip");
}

TEST(SplineSurface, JsonAndErrors)
{
  const auto patches = parseSplineJson(R"({"patches": [
      {"type": "bspline", "rows": 4, "columns": 4, "clamped": true, "points": [
        [0,0,0],[0,1,0],[0,2,0],[0,3,0],[1,0,0],[1,1,1],[1,2,1],[1,3,0],
        [2,0,0],[2,1,1],[2,2,1],[2,3,0],[3,0,0],[3,1,0],[3,2,0],[3,3,0]]}]})",
    "net.json");
  ASSERT_EQ(patches.size(), 1u);
  EXPECT_NEAR(patches[0].point(0.5, 0.5)[2], 0.5625, 1e-14);
  try
  {
    parseSplineJson(R"({"patches": [{"type": "bezier", "rows": 4, "columns": 4,
      "points": [[0,0,0]]}]})",
      "net.json");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_EQ(std::string(e.what()),
      "net.json: at /patches/0: expected rows x columns = 16 control points, got 1");
  }
  EXPECT_THROW(parseSplineJson("{", "bad.json"), Error);
  EXPECT_THROW(parseSplineJson(R"({"patches": [{"type": "nurbs", "rows": 2, "columns": 2,
      "points": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]}]})",
                 "n.json"),
    Error);
  const std::string truncated = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/truncated.bpt";
  std::ofstream(truncated) << "1\n3 3\n0 0 0\n1 1 1\n";
  try
  {
    readSplinePatches(truncated);
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_NE(
      std::string(e.what()).find("truncated: expected 16 control points, got 2"), std::string::npos)
      << e.what();
  }
  EXPECT_THROW(tessellatePatches(patches, 0), Error);
}
