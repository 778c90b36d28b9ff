// SPDX-License-Identifier: GPL-3.0-or-later
// The threaded geometry stages (cached topology, vertices of all meshes split over the
// threads, triangles in per-thread pools) give exactly the image of the serial path: one
// thread that traverses the cells in the frame (SoftwareOptions::CacheTopology off).
#include "pxMeshTopologyCache.h"
#include "pxSceneFile.h"
#include "pxSoftwareRenderer.h"
#include "pxSoftwareTestSupport.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <thread>

using namespace parallax;

namespace
{
bool sameImage(vtkImageData* a, vtkImageData* b)
{
  return test::byteCount(a) == test::byteCount(b) &&
         std::memcmp(test::bytes(a), test::bytes(b), test::byteCount(a)) == 0;
}

void expectSameFrame(const SoftwareFrame& serial, const SoftwareFrame& f, const std::string& what)
{
  EXPECT_TRUE(sameImage(serial.Image, f.Image)) << what;
  EXPECT_EQ(serial.TriangleIds, f.TriangleIds) << what;
  EXPECT_EQ(serial.MeshFirstTriangle, f.MeshFirstTriangle) << what;
  EXPECT_EQ(serial.Stats.TrianglesIn, f.Stats.TrianglesIn) << what;
  EXPECT_EQ(serial.Stats.Culled, f.Stats.Culled) << what;
  EXPECT_EQ(serial.Stats.Rejected, f.Stats.Rejected) << what;
  EXPECT_EQ(serial.Stats.Clipped, f.Stats.Clipped) << what;
  EXPECT_EQ(serial.Stats.Rasterized, f.Stats.Rasterized) << what;
  EXPECT_EQ(serial.Stats.Lines, f.Stats.Lines) << what;
  EXPECT_EQ(serial.Stats.PixelsWritten, f.Stats.PixelsWritten) << what;
}

/**
 * Everything stage 1 reads: a large sphere (its vertices split over the threads) with RGB
 * point colours, a scalar-coloured one (the hue ramp), a translucent one, one with edges,
 * one as points, one as wireframe, and two nodes sharing one surface; the near plane cuts
 * through the first, and a user plane through all.
 */
std::vector<SoftwareMesh> everything()
{
  std::vector<SoftwareMesh> m;
  SoftwareMesh big = test::sphereMesh(1.2, 128, 64);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(big.Surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    rgb->SetTuple3(i, double(i % 256), double((7 * i) % 256), 200.0);
  }
  big.Surface->GetPointData()->SetScalars(rgb);
  m.push_back(big);
  SoftwareMesh hue =
    test::sphereMesh(0.6, 24, 12, Transform::fromTRS({ 2, 0, 0 }, {}, { 1, 1, 1 }));
  vtkNew<vtkFloatArray> value;
  value->SetNumberOfTuples(hue.Surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < value->GetNumberOfTuples(); ++i)
  {
    value->SetValue(i, float(hue.Surface->GetPoint(i)[1]));
  }
  hue.Surface->GetPointData()->SetScalars(value);
  m.push_back(hue);
  SoftwareMesh glass =
    test::sphereMesh(0.7, 32, 16, Transform::fromTRS({ -1.5, 0.5, 1 }, {}, { 1, 1, 1 }));
  glass.Look.Opacity = 0.5;
  m.push_back(glass);
  SoftwareMesh edges =
    test::sphereMesh(0.5, 16, 8, Transform::fromTRS({ 0, -1.8, 0 }, {}, { 1, 1, 1 }));
  edges.Look.Style = Representation::SurfaceWithEdges;
  m.push_back(edges);
  SoftwareMesh points =
    test::sphereMesh(0.5, 12, 6, Transform::fromTRS({ 1.8, 1.6, 0 }, {}, { 1, 1, 1 }));
  points.Look.Style = Representation::Points;
  m.push_back(points);
  SoftwareMesh wire = points;
  wire.World = Transform::fromTRS({ -1.8, -1.6, 0 }, {}, { 1, 1, 1 });
  wire.Look.Style = Representation::Wireframe;
  m.push_back(wire);
  SoftwareMesh twin = edges; // the same vtkPolyData as `edges`
  twin.World = Transform::fromTRS({ 1.2, -1.8, 0.3 }, { 0, 30, 0 }, { 1, 1, 1 });
  m.push_back(twin);
  return m;
}
} // namespace

TEST(ParallelStages, EveryShadingModelGivesTheImageOfTheSerialPath)
{
  const std::vector<SoftwareMesh> meshes = everything();
  ASSERT_GT(meshes[0].Surface->GetNumberOfPoints(), 4096);
  // Close enough that the near plane cuts the big sphere.
  const SoftwareCamera cam =
    test::lookAtCamera({ 0.3, 0.2, 2.2 }, { 0, 0, 0 }, 70, 240, 160, 1.05, 12, { 0, 1, 0 });
  for (ShadingModel shading :
    { ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Hybrid })
  {
    for (bool culling : { true, false })
    {
      SoftwareOptions o;
      o.Shading = shading;
      o.BackfaceCulling = culling;
      o.TriangleIds = true;
      o.ClipPlanes = { ClipPlane{ { 1, 0.2, 0 }, 1.9, true } };
      o.Threads = 1;
      o.CacheTopology = false;
      MeshTopologyCache::instance().clear();
      const SoftwareFrame serial = SoftwareRenderer::render(meshes, cam, o);
      ASSERT_GT(serial.Stats.Clipped, 0u);
      ASSERT_GT(serial.Stats.Lines, 0u);
      const std::string name =
        std::string(shadingModelName(shading)) + (culling ? "" : " no culling");
      o.CacheTopology = true;
      for (int threads : { 1, 2, 3 })
      {
        o.Threads = threads;
        // The first frame builds the topology, the second takes it from the cache.
        for (int frame = 0; frame < 2; ++frame)
        {
          const SoftwareFrame f = SoftwareRenderer::render(meshes, cam, o);
          expectSameFrame(serial,
            f,
            name + ", " + std::to_string(threads) + " threads, frame " + std::to_string(frame));
        }
      }
      // Binned bands (the default) and the fixed interleaved bands, with a band height that
      // does not divide the image's (a short last band).
      for (bool binned : { true, false })
      {
        for (int bandRows : { 16, 7 })
        {
          SoftwareOptions b = o;
          b.BinnedBands = binned;
          b.BandRows = bandRows;
          for (int threads : { 2, 3 })
          {
            b.Threads = threads;
            expectSameFrame(serial,
              SoftwareRenderer::render(meshes, cam, b),
              name + ", " + std::to_string(threads) + " threads, " +
                (binned ? "binned" : "interleaved") + " bands of " + std::to_string(bandRows));
          }
        }
      }
    }
  }
}

TEST(ParallelStages, DemoSceneWithTheCacheEqualsTheSerialPath)
{
  const Scene demo = SceneFile::load(PARALLAX_DEMO_SCENE);
  SoftwareRenderer renderer;
  const SoftwareCamera cam = renderer.camera(demo, 320, 180);
  for (ShadingModel shading : { ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Hybrid })
  {
    SoftwareOptions o;
    o.Shading = shading;
    o.TriangleIds = true;
    o.Threads = 1;
    o.CacheTopology = false;
    const SoftwareFrame serial = renderer.render(demo, cam, o);
    ASSERT_TRUE(serial.Errors.empty());
    o.CacheTopology = true;
    o.Threads = 2;
    for (int frame = 0; frame < 3; ++frame)
    {
      expectSameFrame(serial, renderer.render(demo, cam, o), shadingModelName(shading));
    }
  }
}

TEST(ParallelStages, BuffersKeptBetweenFramesCarryNothingOver)
{
  // The renderer keeps its buffers for the next frame: frames of other sizes, depth bits,
  // id buffers and scenes in between must not change a frame.
  const std::vector<SoftwareMesh> meshes = everything();
  const SoftwareCamera a = test::lookAtCamera({ 0, 0, 6 }, { 0, 0, 0 }, 50, 200, 120, 1, 20);
  const SoftwareCamera b = test::lookAtCamera({ 3, 2, 5 }, { 0, 0, 0 }, 30, 90, 160, 2, 15);
  SoftwareOptions o;
  o.Threads = 2;
  o.TriangleIds = true;
  const SoftwareFrame first = SoftwareRenderer::render(meshes, a, o);
  SoftwareOptions other = o;
  other.DepthBits = 16;
  other.TriangleIds = false;
  other.Threads = 3;
  SoftwareRenderer::render(meshes, b, other);
  SoftwareRenderer::render({ meshes[1] }, a, other);
  SoftwareRenderer::render({ meshes[2], meshes[0] }, a, o);
  expectSameFrame(first, SoftwareRenderer::render(meshes, a, o), "after other frames");

  // The pixels of a released image are reused; those of a held one never are.
  const std::vector<unsigned char> kept(
    test::bytes(first.Image), test::bytes(first.Image) + test::byteCount(first.Image));
  SoftwareFrame held = SoftwareRenderer::render({ meshes[1] }, a, o);
  const std::vector<unsigned char> heldBytes(
    test::bytes(held.Image), test::bytes(held.Image) + test::byteCount(held.Image));
  for (int i = 0; i < 3; ++i)
  {
    const SoftwareFrame other1 = SoftwareRenderer::render(meshes, a, o); // released at once
    EXPECT_TRUE(std::equal(kept.begin(), kept.end(), test::bytes(other1.Image)));
  }
  EXPECT_TRUE(std::equal(heldBytes.begin(), heldBytes.end(), test::bytes(held.Image)))
    << "a frame still held by the caller was overwritten";
  const vtkMTimeType before = held.Image->GetPointData()->GetScalars()->GetMTime();
  vtkDataArray* heldPixels = held.Image->GetPointData()->GetScalars();
  held = SoftwareFrame();
  // Now unheld: the next frame may reuse the array, and then it is marked modified.
  const SoftwareFrame again = SoftwareRenderer::render(meshes, a, o);
  EXPECT_TRUE(std::equal(kept.begin(), kept.end(), test::bytes(again.Image)));
  if (again.Image->GetPointData()->GetScalars() == heldPixels)
  {
    EXPECT_GT(again.Image->GetPointData()->GetScalars()->GetMTime(), before);
  }
  EXPECT_STREQ(again.Image->GetPointData()->GetScalars()->GetName(), "RGB");
}

TEST(ParallelStages, NormalsThatDoNotFitThePointsAreIgnored)
{
  // Normals with fewer tuples than points (VTK itself refuses other widths than 3): the face
  // normals are used, as without any, instead of reading past the array.
  SoftwareMesh plain = test::sphereMesh(1.0, 24, 12);
  plain.Surface->GetPointData()->SetNormals(nullptr);
  const SoftwareCamera cam = test::lookAtCamera({ 0, 0, 5 }, { 0, 0, 0 }, 40, 120, 90, 1, 10);
  SoftwareOptions o;
  o.Threads = 2;
  const SoftwareFrame reference = SoftwareRenderer::render({ plain }, cam, o);
  SoftwareMesh fine = test::sphereMesh(1.0, 24, 12);
  const vtkIdType np = fine.Surface->GetNumberOfPoints();
  EXPECT_FALSE(sameImage(reference.Image, SoftwareRenderer::render({ fine }, cam, o).Image))
    << "vertex normals should change the image";
  for (vtkIdType tuples : { vtkIdType(5), np - 1 })
  {
    SoftwareMesh bad = test::sphereMesh(1.0, 24, 12);
    vtkNew<vtkFloatArray> n;
    n->SetNumberOfComponents(3);
    n->SetNumberOfTuples(tuples);
    n->Fill(0.5);
    bad.Surface->GetPointData()->SetNormals(n);
    const SoftwareFrame f = SoftwareRenderer::render({ bad }, cam, o);
    EXPECT_TRUE(sameImage(reference.Image, f.Image)) << tuples << " normals";
  }
}

TEST(ParallelStages, RendersOnSeveralThreadsAtOnceShareTheCacheSafely)
{
  // Two callers at once (as the comparison viewports may): each gets its own buffers, both
  // use the one topology cache, and both get the serial path's image.
  const std::vector<SoftwareMesh> meshes = everything();
  const SoftwareCamera cam = test::lookAtCamera({ 0, 0, 6 }, { 0, 0, 0 }, 50, 160, 100, 1, 20);
  SoftwareOptions serial;
  serial.Threads = 1;
  serial.CacheTopology = false;
  const SoftwareFrame reference = SoftwareRenderer::render(meshes, cam, serial);
  MeshTopologyCache::instance().clear();
  bool same[2] = { true, true };
  std::vector<std::thread> callers;
  for (int c = 0; c < 2; ++c)
  {
    callers.emplace_back(
      [&, c]()
      {
        SoftwareOptions o;
        o.Threads = 2;
        for (int frame = 0; frame < 3; ++frame)
        {
          const SoftwareFrame f = SoftwareRenderer::render(meshes, cam, o);
          same[c] = same[c] && sameImage(reference.Image, f.Image);
        }
      });
  }
  for (std::thread& t : callers)
  {
    t.join();
  }
  EXPECT_TRUE(same[0]);
  EXPECT_TRUE(same[1]);
}
