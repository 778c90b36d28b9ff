// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 2: backface elimination (seed II.3) on a closed sphere seen from outside.
#include "pxBackfaceCuller.h"
#include "pxSeedTransform.h"
#include "pxSoftwareRenderer.h"
#include "pxSoftwareTestSupport.h"

#include <vtkCellArray.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace parallax;

namespace
{
struct ViewMesh
{
  std::vector<Vec3> Points; // view coordinates
  std::vector<std::array<int, 3>> Triangles;
};

ViewMesh toView(const SoftwareMesh& mesh, const Transform& view)
{
  ViewMesh m;
  const SeedTransform mv = SeedTransform::fromTransform(view * mesh.World);
  vtkPolyData* poly = mesh.Surface;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    m.Points.push_back(mv.applyPoint({ p[0], p[1], p[2] }));
  }
  const vtkIdType* ids;
  vtkIdType n;
  vtkCellArray* polys = poly->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 1; k + 1 < n; ++k) // the sphere's cells are triangles
    {
      m.Triangles.push_back({ int(ids[0]), int(ids[k]), int(ids[k + 1]) });
    }
  }
  return m;
}
} // namespace

TEST(BackfaceCuller, NormalFromThreeCornersAndTheSignOfTheLineOfSight)
{
  // Counter-clockwise seen from +z: N_p = V1 x V2 = (0, 0, 1).
  const Vec3 p0{ 0, 0, -5 }, p1{ 1, 0, -5 }, p2{ 0, 1, -5 };
  const Vec3 np = BackfaceCuller::polygonNormal(p0, p1, p2);
  EXPECT_EQ(np, (Vec3{ 0, 0, 1 }));
  EXPECT_FALSE(BackfaceCuller::isBackFace(p0, p1, p2, { 0, 0, 0 })); // faces the eye
  EXPECT_TRUE(BackfaceCuller::isBackFace(p0, p2, p1, { 0, 0, 0 }));  // reversed winding
  // Edge-on (N_p . N == 0) and degenerate polygons are culled.
  EXPECT_TRUE(BackfaceCuller::isBackFace({ 0, 0, -5 }, { 1, 0, -5 }, { 0, 0, -6 }, { 0, 0, 0 }));
  EXPECT_TRUE(BackfaceCuller::isBackFace(p0, p0, p1, { 0, 0, 0 }));
}

TEST(BackfaceCuller, AboutHalfOfAClosedSphereIsCulledAndTheCountIsExact)
{
  // r = 1 seen from d = 50: the visible cap is (1 - r/d) / 2 of the area, so the culled
  // fraction is (1 + r/d) / 2 = 0.51 by area; by count on a UV sphere about the same.
  const SoftwareMesh sphere = test::sphereMesh(1.0, 64, 32);
  const double d = 50.0;
  const SoftwareCamera cam = test::lookAtCamera(
    { d * 0.3, d * 0.2, d * std::sqrt(1 - 0.13) }, { 0, 0, 0 }, 5, 256, 256, 1, 100);
  const ViewMesh vm = toView(sphere, cam.View);
  const std::size_t culled = BackfaceCuller::countBackFaces(vm.Points, vm.Triangles, { 0, 0, 0 });
  const double fraction = double(culled) / vm.Triangles.size();
  EXPECT_NEAR(fraction, 0.5 * (1 + 1 / d), 0.02);

  // A direct count by another route: the sign of each triangle's area after projection to
  // the window (counter-clockwise = front). For a perspective projection it must agree.
  std::size_t clockwise = 0;
  for (const auto& t : vm.Triangles)
  {
    WindowPoint w[3];
    for (int k = 0; k < 3; ++k)
    {
      const Vec3& p = vm.Points[t[k]];
      const Vec3 c = cam.Projection.applyPoint(p);
      w[k].X = c[0];
      w[k].Y = c[1];
    }
    const double area =
      (w[1].X - w[0].X) * (w[2].Y - w[0].Y) - (w[2].X - w[0].X) * (w[1].Y - w[0].Y);
    clockwise += area <= 0 ? 1 : 0;
  }
  EXPECT_EQ(culled, clockwise);

  // And the renderer's statistics count the same triangles.
  SoftwareOptions o;
  const SoftwareFrame f = SoftwareRenderer::render({ sphere }, cam, o);
  EXPECT_EQ(f.Stats.TrianglesIn, vm.Triangles.size());
  EXPECT_EQ(f.Stats.Culled, culled);
}

TEST(BackfaceCuller, CullingAClosedSurfaceChangesNoPixel)
{
  const SoftwareMesh sphere = test::sphereMesh(1.0, 48, 24);
  const SoftwareCamera cam =
    test::lookAtCamera({ 0.5, 1.0, 4.0 }, { 0, 0, 0 }, 40, 200, 160, 0.5, 10);
  SoftwareOptions on, off;
  off.BackfaceCulling = false;
  const SoftwareFrame a = SoftwareRenderer::render({ sphere }, cam, on);
  const SoftwareFrame b = SoftwareRenderer::render({ sphere }, cam, off);
  EXPECT_EQ(b.Stats.Culled, 0u);
  EXPECT_GT(a.Stats.Culled, a.Stats.TrianglesIn / 3);
  EXPECT_LT(a.Stats.PixelsWritten, b.Stats.PixelsWritten); // back faces were drawn, then hidden
  std::size_t differ = 0;
  const unsigned char* pa = test::bytes(a.Image);
  const unsigned char* pb = test::bytes(b.Image);
  for (std::size_t i = 0; i < test::byteCount(a.Image); i += 3)
  {
    differ += (pa[i] != pb[i] || pa[i + 1] != pb[i + 1] || pa[i + 2] != pb[i + 2]) ? 1 : 0;
  }
  EXPECT_EQ(differ, 0u);
}
