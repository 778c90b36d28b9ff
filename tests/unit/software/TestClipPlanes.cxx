// SPDX-License-Identifier: GPL-3.0-or-later
// User clipping planes: the plane in clip space, a hand-worked Sutherland-Hodgman pass, and
// whole renders cut where the plane says.
#include "pxClipPlane.h"
#include "pxError.h"
#include "pxPolygonClipper.h"
#include "pxSoftwareRenderer.h"
#include "pxSoftwareTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace parallax;

TEST(ClipPlanes, ParseValueAndFlip)
{
  const ClipPlane p = ClipPlane::parse("1, 0, 0, -0.25");
  EXPECT_EQ(p.Normal, (Vec3{ 1, 0, 0 }));
  EXPECT_EQ(p.D, -0.25);
  EXPECT_DOUBLE_EQ(p.value({ 0.25, 7, -3 }), 0.0);
  EXPECT_GT(p.value({ 1, 0, 0 }), 0.0);
  EXPECT_LT(p.flipped().value({ 1, 0, 0 }), 0.0);
  EXPECT_EQ(p.origin(), (Vec3{ 0.25, 0, 0 }));
  EXPECT_THROW(ClipPlane::parse("1,0,0"), Error);
  EXPECT_THROW(ClipPlane::parse("1,0,0,1,2"), Error);
  EXPECT_THROW(ClipPlane::parse("0,0,0,1"), Error);
  EXPECT_THROW(ClipPlane::parse("a,b,c,d"), Error);
  try
  {
    ClipPlane::parse("1;0;0;1");
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("--clip-plane"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nx,ny,nz,d"), std::string::npos) << e.what();
  }
}

TEST(ClipPlanes, PlaneInClipSpaceKeepsTheSamePoints)
{
  // q = M^-T (n, d): for any world point w and c = M w, q . c == n . w + d (up to rounding).
  const SoftwareCamera cam =
    test::lookAtCamera({ 1, 2, 5 }, { 0, 0, 0 }, 40, 320, 240, 0.5, 20, { 0, 1, 0 });
  const Transform m = cam.Projection * cam.View;
  const ClipPlane p = ClipPlane::parse("0.3,-1,2,0.7");
  const auto q = p.inClipSpace(m);
  for (const Vec3& w : { Vec3{ 0, 0, 0 }, Vec3{ 1, -2, 0.5 }, Vec3{ -3, 1, 2 } })
  {
    const Vec3 v = cam.View.applyPoint(w);
    Vec4 c{ 0, 0, 0, 0 };
    const double hv[4] = { v[0], v[1], v[2], 1.0 };
    for (int i = 0; i < 4; ++i)
    {
      for (int k = 0; k < 4; ++k)
      {
        c[static_cast<std::size_t>(i)] += cam.Projection(i, k) * hv[k];
      }
    }
    EXPECT_NEAR(PolygonClipper::distance(c, q), p.value(w), 1e-9);
  }
}

TEST(ClipPlanes, SutherlandHodgmanPassAgainstAUserPlaneIsHandWorked)
{
  // The square (0,0) (2,0) (2,2) (0,2) (w = 1) against x + y <= 3, i.e. q = (-1, -1, 0, 3):
  // corner (2,2) is outside (d = -1); the edges to it are cut at (2,1) and (1,2):
  // (0,0) (2,0) (2,1) (1,2) (0,2).
  std::vector<ClipVertex> square(4);
  const double xy[4][2] = { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } };
  for (int i = 0; i < 4; ++i)
  {
    square[static_cast<std::size_t>(i)].Clip = { xy[i][0], xy[i][1], 0, 1 };
  }
  const auto out = PolygonClipper::clipAgainst(square, Vec4{ -1, -1, 0, 3 });
  ASSERT_EQ(out.size(), 5u);
  const double expected[5][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 2 }, { 0, 2 } };
  for (std::size_t i = 0; i < 5; ++i)
  {
    // The pass starts with the edge (0,2) -> (0,0): the first emitted corner is (0,0).
    EXPECT_NEAR(out[i].Clip[0], expected[i][0], 1e-12) << i;
    EXPECT_NEAR(out[i].Clip[1], expected[i][1], 1e-12) << i;
  }
  // Entirely outside: nothing left; a segment crossing the plane is cut at d = 0.
  EXPECT_TRUE(PolygonClipper::clipAgainst(square, Vec4{ 0, 0, 0, -1 }).empty());
  ClipVertex a, b;
  a.Clip = { 0, 0, 0, 1 };
  b.Clip = { 4, 0, 0, 1 };
  ASSERT_TRUE(PolygonClipper::clipSegment(a, b, { Vec4{ -1, -1, 0, 3 } }));
  EXPECT_NEAR(b.Clip[0], 3.0, 1e-12);
  EXPECT_FALSE(PolygonClipper::clipSegment(a, b, { Vec4{ 1, 0, 0, -10 } }));
}

TEST(ClipPlanes, RenderIsCutAlongThePlane)
{
  // A sphere of radius 1 at the origin seen from +z, cut by x >= 0: no object pixel left of
  // the centre column, the right half as without the plane; the cut surface shows the inside.
  const SoftwareCamera cam =
    test::lookAtCamera({ 0, 0, 4 }, { 0, 0, 0 }, 40, 200, 200, 1, 10, { 0, 1, 0 });
  std::vector<SoftwareMesh> meshes{ test::sphereMesh(1.0, 48, 24) };
  SoftwareOptions options;
  options.BackfaceCulling = false;
  const SoftwareFrame whole = SoftwareRenderer::render(meshes, cam, options);
  options.ClipPlanes.push_back(ClipPlane::parse("1,0,0,0"));
  const SoftwareFrame cut = SoftwareRenderer::render(meshes, cam, options);
  for (int y = 0; y < 200; ++y)
  {
    for (int x = 0; x < 99; ++x)
    {
      ASSERT_EQ(test::pixel(cut.Image, x, y), (std::array<int, 3>{ 0, 0, 0 })) << x << ", " << y;
    }
    for (int x = 101; x < 200; ++x)
    {
      // The same surface (clipped pieces interpolate the same attributes; rounding only).
      const auto a = test::pixel(cut.Image, x, y), b = test::pixel(whole.Image, x, y);
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_LE(std::abs(a[static_cast<std::size_t>(c)] - b[static_cast<std::size_t>(c)]), 2)
          << x << ", " << y;
      }
    }
  }
  EXPECT_GT(cut.Stats.Rejected, whole.Stats.Rejected);
  // The same plane for one mesh only (SoftwareMesh::ClipPlanes), and disabled planes do
  // nothing.
  options.ClipPlanes.clear();
  meshes[0].ClipPlanes.push_back(ClipPlane::parse("1,0,0,0"));
  const SoftwareFrame perMesh = SoftwareRenderer::render(meshes, cam, options);
  EXPECT_EQ(test::countNot(perMesh.Image, { 0, 0, 0 }), test::countNot(cut.Image, { 0, 0, 0 }));
  meshes[0].ClipPlanes[0].Enabled = false;
  const SoftwareFrame disabled = SoftwareRenderer::render(meshes, cam, options);
  EXPECT_EQ(test::countNot(disabled.Image, { 0, 0, 0 }), test::countNot(whole.Image, { 0, 0, 0 }));
  // More than six planes is an error, not a silent drop.
  meshes[0].ClipPlanes.assign(7, ClipPlane::parse("0,1,0,5"));
  EXPECT_THROW(SoftwareRenderer::render(meshes, cam, options), Error);
}
