// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 8 and 9: the whole pipeline on small scenes with analytic answers, and the image
// partition over threads (seed IV.3).
#include "pxError.h"
#include "pxOffAxisProjection.h"
#include "pxScene.h"
#include "pxSceneFile.h"
#include "pxSoftwareImageComparison.h"
#include "pxSoftwareRenderer.h"
#include "pxSoftwareTestSupport.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace parallax;

namespace
{
const double Pi = 3.14159265358979323846;

std::size_t coveredPixels(const SoftwareFrame& f)
{
  std::size_t n = 0;
  for (int id : f.TriangleIds)
  {
    n += id >= 0 ? 1 : 0;
  }
  return n;
}

bool sameImage(vtkImageData* a, vtkImageData* b)
{
  return test::byteCount(a) == test::byteCount(b) &&
         std::memcmp(test::bytes(a), test::bytes(b), test::byteCount(a)) == 0;
}

std::size_t triangleCount(vtkPolyData* poly)
{
  std::size_t n = 0;
  const vtkIdType* ids;
  vtkIdType npts;
  for (vtkCellArray* cells : { poly->GetPolys(), poly->GetStrips() })
  {
    for (cells->InitTraversal(); cells->GetNextCell(npts, ids);)
    {
      n += npts >= 3 ? std::size_t(npts - 2) : 0;
    }
  }
  return n;
}
} // namespace

TEST(SoftwareRenderer, SphereSilhouetteCoversTheAnalyticArea)
{
  // A sphere of radius r on the axis at distance d: its outline is the circle of the cone
  // with half-angle asin(r / d), radius tan(asin(r / d)) / tan(fov / 2) * H / 2 pixels.
  const double r = 1.0, d = 6.0, fov = 30.0;
  const int w = 480, h = 480;
  const SoftwareMesh sphere = test::sphereMesh(r, 128, 64);
  const SoftwareCamera cam = test::lookAtCamera({ 0, 0, d }, { 0, 0, 0 }, fov, w, h, 4, 8);
  SoftwareOptions o;
  o.TriangleIds = true;
  const SoftwareFrame f = SoftwareRenderer::render({ sphere }, cam, o);
  const double alpha = std::asin(r / d);
  const double radius = std::tan(alpha) / std::tan(fov * Pi / 360) * h / 2;
  const double expected = Pi * radius * radius;
  EXPECT_NEAR(double(coveredPixels(f)) / expected, 1.0, 0.02);
  // The background stays untouched outside (no stray pixels in a corner).
  EXPECT_LT(f.TriangleIds[0], 0);
  EXPECT_EQ(f.Stats.TrianglesIn, triangleCount(sphere.Surface));
  EXPECT_EQ(f.Stats.Clipped, 0u);
  EXPECT_EQ(f.Stats.Rejected, 0u);
}

TEST(SoftwareRenderer, GroundPlaneCrossingTheNearPlaneFillsExactlyTheRowsBelowItsFarEdge)
{
  // Eye at the origin looking down -z, 60 degree view, a 100 x 100 ground plane at y = -1
  // reaching behind the eye (so its corners have w < 0 and must be clipped, not divided).
  // Its far edge z = -50 projects to y_ndc = -(1/50) / tan 30 deg, i.e. window row height
  // (1 + y_ndc) / 2 * H; every pixel centre below that line is covered, across the width.
  const int w = 200, h = 200;
  SoftwareCamera cam;
  cam.Projection = PerspectiveProjection::symmetric(60, 1.0, 0.1, 100);
  cam.Width = w;
  cam.Height = h;
  SoftwareMesh plane;
  plane.Surface = ProceduralSources::create("plane", { { "size", { 100.0, 100.0 } } });
  plane.World = Transform::fromTRS({ 0, -1, 0 }, { -90, 0, 0 }, { 1, 1, 1 });
  SoftwareOptions o;
  o.TriangleIds = true;
  const SoftwareFrame f = SoftwareRenderer::render({ plane }, cam, o);
  const double edge = (1.0 - (1.0 / 50.0) / std::tan(Pi / 6)) / 2 * h; // 96.54
  const int rows = int(std::ceil(edge - 0.5));                         // centres 0.5 .. 96.5
  EXPECT_EQ(rows, 97);
  EXPECT_EQ(coveredPixels(f), std::size_t(rows) * w);
  EXPECT_EQ(f.Stats.TrianglesIn, 2u);
  EXPECT_EQ(f.Stats.Clipped, 2u);
  EXPECT_EQ(f.Stats.Culled, 0u);
  // Row 96 covered, row 97 not.
  EXPECT_GE(f.TriangleIds[96 * w + 100], 0);
  EXPECT_LT(f.TriangleIds[97 * w + 100], 0);
}

TEST(SoftwareRenderer, TwoThreadsGiveTheSameImageAsOne)
{
  const Scene demo = SceneFile::load(PARALLAX_DEMO_SCENE);
  SoftwareRenderer renderer;
  const SoftwareCamera cam = renderer.camera(demo, 320, 180);
  for (ShadingModel shading : { ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Flat })
  {
    SoftwareOptions o;
    o.Shading = shading;
    o.TriangleIds = true;
    o.Threads = 1;
    const SoftwareFrame one = renderer.render(demo, cam, o);
    EXPECT_TRUE(one.Errors.empty());
    for (int threads : { 2, 3 })
    {
      for (int bandRows : { 16, 0, 1 })
      {
        o.Threads = threads;
        o.BandRows = bandRows;
        const SoftwareFrame many = renderer.render(demo, cam, o);
        EXPECT_EQ(many.Stats.Threads, threads);
        EXPECT_TRUE(sameImage(one.Image, many.Image))
          << shadingModelName(shading) << " threads " << threads << " bands " << bandRows;
        EXPECT_EQ(one.TriangleIds, many.TriangleIds);
        EXPECT_EQ(one.Stats.PixelsWritten, many.Stats.PixelsWritten);
        EXPECT_EQ(one.Stats.Culled, many.Stats.Culled);
        EXPECT_EQ(one.Stats.Clipped, many.Stats.Clipped);
        EXPECT_EQ(one.Stats.Rasterized, many.Stats.Rasterized);
      }
    }
  }
}

TEST(SoftwareRenderer, DemoSceneStatisticsAddUp)
{
  const Scene demo = SceneFile::load(PARALLAX_DEMO_SCENE);
  SoftwareRenderer renderer;
  std::vector<std::string> errors;
  const std::vector<SoftwareMesh> meshes = renderer.meshes(demo, &errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(
    meshes.size(), 11u); // floor, pedestal, Spot, sun, ring, planet, moon, 3 axes, superquadric
  std::size_t triangles = 0;
  for (const SoftwareMesh& m : meshes)
  {
    triangles += triangleCount(m.Surface);
  }
  const SoftwareCamera cam = renderer.camera(demo, 320, 180);
  EXPECT_GT(cam.Projection(2, 3), -1e9);
  ASSERT_TRUE(cam.BackgroundTop.has_value());
  const SoftwareFrame f = renderer.render(demo, cam);
  EXPECT_EQ(f.Stats.TrianglesIn, triangles);
  EXPECT_LE(f.Stats.Culled + f.Stats.Rejected + f.Stats.Rasterized, f.Stats.TrianglesIn);
  EXPECT_GE(
    f.Stats.Culled + f.Stats.Rejected + f.Stats.Rasterized + f.Stats.Clipped, f.Stats.TrianglesIn);
  EXPECT_GT(f.Stats.Culled, triangles / 4);
  EXPECT_GT(f.Stats.Lines, 200u); // the floor's grid edges
  // The image: background gradient at the top-left corner, something drawn in the middle.
  const auto corner = test::pixel(f.Image, 0, 179);
  EXPECT_EQ(corner[0], std::lround((0.08 + (179.5 / 180) * (0.36 - 0.08)) * 255));
  EXPECT_GT(test::countNot(f.Image, corner), 320u * 180u / 3);
}

TEST(SoftwareRenderer, KooimaProjectionRendersLikeTheEquivalentFrustum)
{
  // A viewer-centred projection (OffAxisProjection::kooima) is a general frustum; the
  // renderer takes it as it is.
  Screen screen; // 0.52 x 0.32 m
  screen.PixelsX = 260;
  screen.PixelsY = 160;
  const Vec3 eye{ 0.08, 0.03, 0.7 };
  const EyeProjection e = OffAxisProjection::kooima(screen, eye, 0.1, 5.0);
  SoftwareCamera a;
  a.View = e.View;
  a.Projection = e.Projection;
  a.Width = 260;
  a.Height = 160;
  SoftwareCamera b = a;
  const Frustum& fr = e.Extents;
  b.Projection =
    PerspectiveProjection::frustum(fr.Left, fr.Right, fr.Bottom, fr.Top, fr.Near, fr.Far);
  const SoftwareMesh ball =
    test::sphereMesh(0.1, 32, 16, Transform::translation({ 0.05, 0, -0.2 }));
  SoftwareOptions o;
  o.TriangleIds = true;
  const SoftwareFrame fa = SoftwareRenderer::render({ ball }, a, o);
  const SoftwareFrame fb = SoftwareRenderer::render({ ball }, b, o);
  EXPECT_GT(coveredPixels(fa), 1000u);
  EXPECT_NEAR(double(coveredPixels(fa)), double(coveredPixels(fb)), 2.0);
}

TEST(SoftwareRenderer, TranslucentObjectsBlendOverWhatIsBehind)
{
  // A white opaque square behind a red 50 % square: the overlap is half red, half lit white.
  SoftwareMesh back, front;
  back.Surface = ProceduralSources::create("plane", { { "size", { 2.0, 2.0 } } });
  back.Look.Color = { 1, 1, 1 };
  back.Look.Specular = 0;
  front.Surface = ProceduralSources::create("plane", { { "size", { 1.0, 1.0 } } });
  front.World = Transform::translation({ 0, 0, 0.5 });
  front.Look.Color = { 1, 0, 0 };
  front.Look.Specular = 0;
  front.Look.Opacity = 0.5;
  const SoftwareCamera cam = test::lookAtCamera({ 0, 0, 3 }, { 0, 0, 0 }, 50, 100, 100, 1, 5);
  SoftwareOptions o;
  o.Lights = { SoftwareLight::headlight(1.0) };
  o.LocalViewer = false;
  // Listed front first: the translucent one is still drawn after the opaque one.
  const SoftwareFrame f = SoftwareRenderer::render({ front, back }, cam, o);
  const auto mid = test::pixel(f.Image, 50, 50);
  EXPECT_EQ(mid[0], 255);
  EXPECT_NEAR(mid[1], 128, 1);
  EXPECT_NEAR(mid[2], 128, 1);
}

TEST(SoftwareRenderer, RejectsBadInput)
{
  SoftwareCamera cam;
  cam.Projection = PerspectiveProjection::symmetric(30, 1, 1, 10);
  cam.Width = 0;
  EXPECT_THROW(SoftwareRenderer::render(std::vector<SoftwareMesh>{}, cam), Error);
  cam.Width = 10;
  cam.Height = 10;
  SoftwareOptions o;
  o.DepthBits = 40;
  EXPECT_THROW(SoftwareRenderer::render(std::vector<SoftwareMesh>{}, cam, o), Error);
  // An empty scene is just the background.
  cam.Background = { 1, 0, 0 };
  const SoftwareFrame f = SoftwareRenderer::render(std::vector<SoftwareMesh>{}, cam);
  EXPECT_EQ(test::countNot(f.Image, { 255, 0, 0 }), 0u);
}

TEST(SoftwareRenderer, SceneCameraEnclosesTheSceneLikeVtkClippingRange)
{
  const Scene demo = SceneFile::load(PARALLAX_DEMO_SCENE);
  SoftwareRenderer renderer;
  const SoftwareCamera cam = renderer.camera(demo, 1280, 720);
  EXPECT_TRUE(
    cam.View.isApprox(PerspectiveProjection::lookAt(
                        demo.Camera->Position, demo.Camera->FocalPoint, demo.Camera->ViewUp),
      1e-12));
  // Every vertex of every mesh lies between the near and far planes: -1 < z_ndc < 1.
  std::size_t checked = 0;
  for (const SoftwareMesh& m : renderer.meshes(demo))
  {
    const Transform t = cam.Projection * cam.View * m.World;
    for (vtkIdType i = 0; i < m.Surface->GetNumberOfPoints(); i += 7)
    {
      double p[3];
      m.Surface->GetPoint(i, p);
      const Vec3 ndc = t.applyPoint({ p[0], p[1], p[2] });
      EXPECT_GT(ndc[2], -1.0);
      EXPECT_LT(ndc[2], 1.0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
  // The scene's gradient background.
  EXPECT_EQ(cam.Background, demo.Back.Bottom);
  EXPECT_EQ(*cam.BackgroundTop, demo.Back.Top);
}

TEST(SoftwareImageComparison, LeavesOutObjectEdgesAndCountsTheRest)
{
  const SoftwareMesh sphere = test::sphereMesh(1.0, 32, 16);
  const SoftwareCamera cam = test::lookAtCamera({ 0, 0, 5 }, { 0, 0, 0 }, 30, 120, 100, 1, 10);
  SoftwareOptions o;
  o.TriangleIds = true;
  const SoftwareFrame f = SoftwareRenderer::render({ sphere }, cam, o);
  const std::vector<int> ids = SoftwareImageComparison::objectIds(f);
  ASSERT_EQ(ids.size(), 120u * 100u);
  EXPECT_EQ(ids[50 * 120 + 60], 0); // the sphere: mesh 0
  EXPECT_EQ(ids[0], -1);            // background
  auto same = SoftwareImageComparison::compare(f.Image, f.Image, ids);
  EXPECT_EQ(same.Differing, 0u);
  EXPECT_GT(same.Excluded, 100u); // the outline, grown by a pixel
  EXPECT_EQ(same.Compared + same.Excluded, same.Pixels);

  // One pixel off by 50 in the middle counts; one on the outline does not.
  vtkNew<vtkImageData> other;
  other->DeepCopy(f.Image);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(other->GetPointData()->GetScalars());
  rgb->SetComponent(50 * 120 + 60, 1, rgb->GetComponent(50 * 120 + 60, 1) > 100 ? 0 : 255);
  int edgeX = 0;
  while (ids[50 * 120 + edgeX] < 0)
  {
    ++edgeX; // the first sphere pixel on row 50: an outline pixel
  }
  rgb->SetComponent(50 * 120 + edgeX, 0, rgb->GetComponent(50 * 120 + edgeX, 0) > 100 ? 0 : 255);
  const auto r = SoftwareImageComparison::compare(f.Image, other, ids, 16, 1);
  EXPECT_EQ(r.Differing, 1u);
  EXPECT_GE(r.MaxDifference, 100);
  // Without edge information both count.
  EXPECT_EQ(SoftwareImageComparison::compare(f.Image, other, {}, 16, 1).Differing, 2u);
}

TEST(SoftwareRenderer, WireframeAndPointsStylesDrawLinesAndPointsOnly)
{
  const SoftwareCamera cam = test::lookAtCamera({ 0, 0, 5 }, { 0, 0, 0 }, 30, 160, 160, 1, 10);
  SoftwareMesh sphere = test::sphereMesh(1.0, 16, 8);
  SoftwareOptions o;
  o.TriangleIds = true;
  const std::size_t surfacePixels = coveredPixels(SoftwareRenderer::render({ sphere }, cam, o));

  sphere.Look.Style = Representation::Wireframe;
  const SoftwareFrame wire = SoftwareRenderer::render({ sphere }, cam, o);
  EXPECT_EQ(wire.Stats.TrianglesIn, 0u);
  // vtkSphereSource 16 x 8: 2 poles + 6 rings of 16 = 98 points, 192 triangles; unique
  // edges 16 x 6 on the rings + 16 x 7 along the meridians + 16 x 5 quad diagonals = 288
  // (= V + F - 2, Euler). Wireframe draws every cell edge once.
  EXPECT_EQ(wire.Stats.Lines, 288u);
  std::size_t linePixels = 0;
  for (int id : wire.TriangleIds)
  {
    linePixels += id == -2 ? 1 : 0;
  }
  EXPECT_GT(linePixels, 500u);
  EXPECT_LT(linePixels, surfacePixels / 2);

  sphere.Look.Style = Representation::Points;
  sphere.Look.PointSize = 1;
  const SoftwareFrame points = SoftwareRenderer::render({ sphere }, cam, o);
  std::size_t pointPixels = 0;
  for (int id : points.TriangleIds)
  {
    pointPixels += id == -2 ? 1 : 0;
  }
  // 98 points, none hidden (no surfaces), but a front and a back point can fall on the
  // same pixel.
  EXPECT_LE(pointPixels, 98u);
  EXPECT_GT(pointPixels, 60u);
}

TEST(SoftwareRenderer, ObjectsThatFailToLoadAreReportedAndTheRestIsDrawn)
{
  Scene scene;
  Node missing;
  missing.Name = "Missing";
  missing.Object.Type = ObjectSpec::Kind::File;
  missing.Object.File = "/nonexistent/nothing.vtp";
  scene.add(missing);
  Node ball;
  ball.Name = "Ball";
  ball.Object.Type = ObjectSpec::Kind::Source;
  ball.Object.Source = "sphere";
  scene.add(ball);
  SoftwareRenderer renderer;
  const SoftwareCamera cam = test::lookAtCamera({ 0, 0, 3 }, { 0, 0, 0 }, 30, 64, 64, 1, 10);
  SoftwareOptions o;
  o.TriangleIds = true;
  const SoftwareFrame f = renderer.render(scene, cam, o);
  ASSERT_EQ(f.Errors.size(), 1u);
  EXPECT_NE(f.Errors[0].find("Missing"), std::string::npos);
  EXPECT_GT(coveredPixels(f), 500u);
}

TEST(SoftwareRenderer, ParallelVertexStageAndCpuAccounting)
{
  // A mesh large enough (> 4096 vertices) for stage 1 to split its vertices over the threads:
  // the same image as one thread, for Gouraud (lit vertices) and Phong.
  const std::vector<SoftwareMesh> meshes{ test::sphereMesh(1.0, 128, 64) };
  ASSERT_GT(meshes[0].Surface->GetNumberOfPoints(), 4096);
  const SoftwareCamera cam =
    test::lookAtCamera({ 0, 0, 4 }, { 0, 0, 0 }, 40, 160, 120, 1, 10, { 0, 1, 0 });
  for (ShadingModel shading : { ShadingModel::Gouraud, ShadingModel::Phong })
  {
    SoftwareOptions o;
    o.Shading = shading;
    o.Threads = 1;
    const SoftwareFrame one = SoftwareRenderer::render(meshes, cam, o);
    o.Threads = 2;
    const SoftwareFrame two = SoftwareRenderer::render(meshes, cam, o);
    EXPECT_TRUE(sameImage(one.Image, two.Image)) << shadingModelName(shading);
    // One thread: all work is on the critical path. Two: the critical path is shorter than
    // the work of both threads together, and not shorter than half of it.
    EXPECT_GT(one.Stats.CpuSeconds, 0.0);
    EXPECT_DOUBLE_EQ(one.Stats.CriticalCpuSeconds, one.Stats.CpuSeconds);
    EXPECT_LT(two.Stats.CriticalCpuSeconds, two.Stats.CpuSeconds);
    EXPECT_GE(two.Stats.CriticalCpuSeconds, 0.5 * two.Stats.CpuSeconds * 0.999);
  }
}
