// SPDX-License-Identifier: GPL-3.0-or-later
// Implicit shapes: distances, combinations, contoured surfaces against analytic area/volume.
#include "pxError.h"
#include "pxImplicitShape.h"
#include "pxMeshBoolean.h"
#include "pxMeshMeasures.h"
#include "vtkPxImplicitShapeFunction.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace parallax;

namespace
{
constexpr double Pi = 3.14159265358979323846;
}

TEST(ImplicitShape, PrimitiveDistances)
{
  const auto s = ImplicitShape::sphere({ 1, 2, 3 }, 2.0);
  EXPECT_DOUBLE_EQ(s.value({ 1, 2, 3 }), -2.0);
  EXPECT_DOUBLE_EQ(s.value({ 4, 2, 3 }), 1.0);
  const auto b = ImplicitShape::box({ 0, 0, 0 }, { 1, 2, 3 });
  EXPECT_DOUBLE_EQ(b.value({ 0, 0, 0 }), -1.0);
  EXPECT_DOUBLE_EQ(b.value({ 2, 0, 0 }), 1.0);
  EXPECT_DOUBLE_EQ(b.value({ 4, 6, 3 }), 5.0); // corner (1,2,3) to (4,6,3): 3-4-5
  const auto t = ImplicitShape::torus({ 0, 0, 0 }, 2.0, 0.5);
  EXPECT_DOUBLE_EQ(t.value({ 2, 0, 0 }), -0.5);
  EXPECT_DOUBLE_EQ(t.value({ 0, 0, 0 }), 1.5);
  const auto c = ImplicitShape::cylinder({ 0, 0, 0 }, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(c.value({ 0, 0, 0 }), -1.0);
  EXPECT_DOUBLE_EQ(c.value({ 0, 0, 3 }), 2.0);
  EXPECT_DOUBLE_EQ(c.value({ 4, 0, 5 }), 5.0);
  const auto h = ImplicitShape::halfSpace({ 0, 0, 2 }, 2.0); // z <= 1
  EXPECT_DOUBLE_EQ(h.value({ 5, 5, 3 }), 2.0);
}

TEST(ImplicitShape, CombinationsAreMinMax)
{
  const auto a = ImplicitShape::sphere({ 0, 0, 0 }, 1.0);
  const auto b = ImplicitShape::sphere({ 1, 0, 0 }, 1.0);
  const Vec3 p{ 0.25, 0.1, -0.2 };
  using K = ImplicitShape::Kind;
  EXPECT_DOUBLE_EQ(
    ImplicitShape::combine(K::Union, a, b).value(p), std::min(a.value(p), b.value(p)));
  EXPECT_DOUBLE_EQ(
    ImplicitShape::combine(K::Intersection, a, b).value(p), std::max(a.value(p), b.value(p)));
  EXPECT_DOUBLE_EQ(
    ImplicitShape::combine(K::Difference, a, b).value(p), std::max(a.value(p), -b.value(p)));
  // Smooth union: below the hard union by k/4 where a = b, equal to it far from the seam.
  const auto s = ImplicitShape::combine(K::SmoothUnion, a, b, 0.4);
  const Vec3 mid{ 0.5, 0.0, 0.0 };
  EXPECT_NEAR(s.value(mid), a.value(mid) - 0.1, 1e-15);
  const Vec3 far{ -0.9, 0.0, 0.0 };
  EXPECT_DOUBLE_EQ(s.value(far), a.value(far));
  EXPECT_THROW(ImplicitShape::combine(K::SmoothUnion, a, b, 0.0), Error);
}

TEST(ImplicitShape, SphereAreaAndVolumeConverge)
{
  const double r = 1.0;
  const auto shape = ImplicitShape::sphere({ 0.1, -0.2, 0.3 }, r);
  double previousError = 1.0;
  for (int resolution : { 32, 64, 128 })
  {
    auto mesh = contourImplicitShape(shape, resolution);
    const MeshMeasures m = measureMesh(mesh);
    EXPECT_TRUE(m.closed()) << resolution << ": " << m.BoundaryEdges << " boundary, "
                            << m.NonManifoldEdges << " non-manifold, " << m.InconsistentEdges
                            << " inconsistent edges";
    const double volumeError = std::abs(m.Volume - 4.0 / 3.0 * Pi * r * r * r) / (4.0 / 3.0 * Pi);
    const double areaError = std::abs(m.Area - 4.0 * Pi * r * r) / (4.0 * Pi);
    EXPECT_LT(volumeError, 0.01) << resolution;
    EXPECT_LT(areaError, 0.01) << resolution;
    EXPECT_LT(volumeError, previousError) << resolution;
    previousError = volumeError;
  }
  EXPECT_LT(previousError, 1e-3); // 128 cells across
}

TEST(ImplicitShape, TorusAndBoxVolumes)
{
  // Torus: V = 2 pi^2 R r^2, A = 4 pi^2 R r. Box with rounding 0: exact 2*3*4.
  const auto torus = ImplicitShape::torus({ 0, 0, 0 }, 1.0, 0.3);
  const MeshMeasures t = measureMesh(contourImplicitShape(torus, 128));
  EXPECT_TRUE(t.closed());
  EXPECT_NEAR(t.Volume, 2 * Pi * Pi * 1.0 * 0.09, 0.01 * 2 * Pi * Pi * 0.09);
  EXPECT_NEAR(t.Area, 4 * Pi * Pi * 0.3, 0.01 * 4 * Pi * Pi * 0.3);
  EXPECT_EQ(t.Points - t.Edges + t.Triangles, 0); // genus 1
  const auto box = ImplicitShape::box({ 0, 0, 0 }, { 1.0, 1.5, 2.0 });
  const MeshMeasures b = measureMesh(contourImplicitShape(box, 64));
  EXPECT_NEAR(b.Volume, 24.0, 0.01 * 24.0);
}

TEST(ImplicitShape, DifferenceVolumeAndJson)
{
  // A unit cube minus a sphere of radius 0.5 at one corner cuts out an eighth of the ball.
  const auto shape = ImplicitShape::parse(R"({"op": "difference", "children": [
      {"primitive": "box", "center": [0.5, 0.5, 0.5], "size": [1, 1, 1]},
      {"primitive": "sphere", "center": [0, 0, 0], "radius": 0.5}]})",
    "shape.json");
  const MeshMeasures m = measureMesh(contourImplicitShape(shape, 128));
  EXPECT_TRUE(m.closed());
  const double expected = 1.0 - Pi * 0.125 / 6.0;
  EXPECT_NEAR(m.Volume, expected, 0.005);
  EXPECT_EQ(shape.kind(), ImplicitShape::Kind::Difference);
  const auto b = shape.bounds();
  EXPECT_DOUBLE_EQ(b[0], 0.0);
  EXPECT_DOUBLE_EQ(b[5], 1.0);
}

TEST(ImplicitShape, SmoothBlendAddsVolume)
{
  const auto text = [](const char* op)
  {
    return std::string(R"({"op": ")") + op + R"(", "blend": 0.5, "children": [
      {"primitive": "sphere", "center": [0, 0, 0], "radius": 1},
      {"primitive": "sphere", "center": [1.5, 0, 0], "radius": 1}]})";
  };
  const double hard =
    measureMesh(contourImplicitShape(ImplicitShape::parse(text("union"), "u"), 96)).Volume;
  const double smooth =
    measureMesh(contourImplicitShape(ImplicitShape::parse(text("smooth_union"), "s"), 96)).Volume;
  // Two unit balls 1.5 apart: union = 8 pi / 3 - lens, lens = pi (4 + 1.5)(0.5)^2 / 12.
  EXPECT_NEAR(hard, 8 * Pi / 3 - Pi * 5.5 * 0.25 / 12, 0.01);
  EXPECT_GT(smooth, hard + 0.01); // the blend fills the crease
}

TEST(ImplicitShape, ContourFeedsCsg)
{
  // A contoured implicit sphere is a valid closed input for the mesh booleans.
  auto ball = contourImplicitShape(ImplicitShape::sphere({ 0, 0, 0 }, 1.0), 40);
  const SolidCheck c = checkSolid(ball, "contoured ball", true);
  EXPECT_TRUE(c.Closed);
  EXPECT_FALSE(c.SelfIntersecting);
}

TEST(ImplicitShape, ParseErrorsNameThePath)
{
  try
  {
    ImplicitShape::parse(R"({"op": "union", "children": [{"primitive": "sphere", "radius": -1},
      {"primitive": "sphere", "radius": 1}]})",
      "s.json");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_EQ(
      std::string(e.what()), "s.json: at /children/0: sphere: radius must be a positive number");
  }
  try
  {
    ImplicitShape::parse(R"({"primitive": "blob"})", "s.json");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_EQ(std::string(e.what()),
      "s.json: at /primitive: unknown primitive (sphere, box, torus, cylinder, half_space)");
  }
  EXPECT_THROW(ImplicitShape::parse(R"({"op": "union", "children": []})", "s"), Error);
  EXPECT_THROW(ImplicitShape::parse("[1,2", "s"), Error);
  // Unbounded without bounds: a clear error; with bounds it works.
  const auto half = ImplicitShape::halfSpace({ 0, 0, 1 }, 0.0);
  EXPECT_THROW(contourImplicitShape(half, 16), Error);
  const auto slab = ImplicitShape::combine(
    ImplicitShape::Kind::Intersection, half, ImplicitShape::sphere({ 0, 0, 0 }, 1.0));
  const MeshMeasures m = measureMesh(contourImplicitShape(slab, 96));
  EXPECT_NEAR(m.Volume, 2.0 * Pi / 3.0, 0.01); // a half ball
}

TEST(ImplicitShape, SamplingGridAndVtkFunction)
{
  const auto shape = ImplicitShape::sphere({ 0, 0, 0 }, 1.0);
  auto image = sampleImplicitShape(shape, { -1, 1, -1, 1, -2, 2 }, 8);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 5);
  EXPECT_EQ(dims[1], 5);
  EXPECT_EQ(dims[2], 9);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[0], 0.5);
  // Centre sample (2, 2, 4) is the sphere's centre: f = -1.
  EXPECT_FLOAT_EQ(
    static_cast<float>(image->GetPointData()->GetScalars()->GetTuple1(2 + 5 * 2 + 25 * 4)), -1.0f);
  vtkNew<vtkPxImplicitShapeFunction> f;
  f->SetShape(ImplicitShape::sphere({ 1, 0, 0 }, 0.5));
  EXPECT_DOUBLE_EQ(f->EvaluateFunction(2.0, 0.0, 0.0), 0.5);
  double x[3] = { 1.0, 2.0, 0.0 }, g[3];
  f->EvaluateGradient(x, g);
  EXPECT_NEAR(g[0], 0.0, 1e-8);
  EXPECT_NEAR(g[1], 1.0, 1e-8);
}
