// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 4: Sutherland-Hodgman in homogeneous clip space (seed II.7), worked by hand.
#include "pxPolygonClipper.h"

#include <gtest/gtest.h>

using namespace parallax;

namespace
{
ClipVertex vertex(double x, double y, double z, double w, const Vec3& color)
{
  ClipVertex v;
  v.Clip = { x, y, z, w };
  v.Color = color;
  v.Position = { x / w, y / w, z / w };
  return v;
}

void expectVertex(const ClipVertex& v, double x, double y, const Vec3& color)
{
  EXPECT_NEAR(v.Clip[0] / v.Clip[3], x, 1e-12);
  EXPECT_NEAR(v.Clip[1] / v.Clip[3], y, 1e-12);
  EXPECT_NEAR(v.Color[0], color[0], 1e-12);
  EXPECT_NEAR(v.Color[1], color[1], 1e-12);
  EXPECT_NEAR(v.Color[2], color[2], 1e-12);
}

/** Barycentric colour of (x, y) in A(-2,0) B(2,0) C(0,3), coloured red, green, blue. */
Vec3 bary(double x, double y)
{
  const double c = y / 3.0;
  const double b = (x + 2.0 * (1.0 - c)) / 4.0; // x = -2a + 2b, a + b = 1 - c
  return { 1.0 - b - c, b, c };
}
} // namespace

TEST(PolygonClipper, DistancesAndOutcodes)
{
  const Vec4 c{ 2, -3, 0.5, 1 };
  EXPECT_DOUBLE_EQ(PolygonClipper::distance(c, PolygonClipper::Left), 3.0);
  EXPECT_DOUBLE_EQ(PolygonClipper::distance(c, PolygonClipper::Right), -1.0);
  EXPECT_DOUBLE_EQ(PolygonClipper::distance(c, PolygonClipper::Bottom), -2.0);
  EXPECT_DOUBLE_EQ(PolygonClipper::distance(c, PolygonClipper::Top), 4.0);
  EXPECT_EQ(
    PolygonClipper::outcode(c), (1 << PolygonClipper::Right) | (1 << PolygonClipper::Bottom));
  EXPECT_EQ(PolygonClipper::outcode({ 1, -1, 1, 1 }), 0); // on the boundary is inside
}

TEST(PolygonClipper, TriangleCrossingThreePlanesGivesTheHandWorkedList)
{
  // A(-2,0) red, B(2,0) green, C(0,3) blue, z = 0, w = 1: A sticks out left, B right, C top.
  const std::vector<ClipVertex> tri = { vertex(-2, 0, 0, 1, { 1, 0, 0 }),
    vertex(2, 0, 0, 1, { 0, 1, 0 }),
    vertex(0, 3, 0, 1, { 0, 0, 1 }) };

  // Left (w + x >= 0), d = -1, 3, 1. Edges C->A: in->out, I = C + 1/2 (A - C) = (-1, 1.5);
  // A->B: out->in, I = B + 3/4 (A - B) = (-1, 0), then B; B->C: C.
  const auto left = PolygonClipper::clipAgainst(tri, PolygonClipper::Left);
  ASSERT_EQ(left.size(), 4u);
  expectVertex(left[0], -1, 1.5, { 0.5, 0, 0.5 });
  expectVertex(left[1], -1, 0, { 0.75, 0.25, 0 });
  expectVertex(left[2], 2, 0, { 0, 1, 0 });
  expectVertex(left[3], 0, 3, { 0, 0, 1 });

  // Right (w - x >= 0), d = 2, 2, -1, 1: (-1,1.5), (-1,0), I = (1,0), I = (1,1.5), (0,3).
  const auto right = PolygonClipper::clipAgainst(left, PolygonClipper::Right);
  ASSERT_EQ(right.size(), 5u);
  expectVertex(right[0], -1, 1.5, bary(-1, 1.5));
  expectVertex(right[1], -1, 0, bary(-1, 0));
  expectVertex(right[2], 1, 0, bary(1, 0));
  expectVertex(right[3], 1, 1.5, bary(1, 1.5));
  expectVertex(right[4], 0, 3, bary(0, 3));

  // Top (w - y >= 0), d = -0.5, 1, 1, -0.5, -2: the upper part goes, the rectangle
  // [-1, 1] x [0, 1] stays, starting with the entry point on the left edge.
  const auto top = PolygonClipper::clipAgainst(right, PolygonClipper::Top);
  ASSERT_EQ(top.size(), 4u);
  expectVertex(top[0], -1, 1, { 7.0 / 12, 1.0 / 12, 1.0 / 3 });
  expectVertex(top[1], -1, 0, { 0.75, 0.25, 0 });
  expectVertex(top[2], 1, 0, { 0.25, 0.75, 0 });
  expectVertex(top[3], 1, 1, { 1.0 / 12, 7.0 / 12, 1.0 / 3 });

  // clip() does the same (bottom, near and far have nothing outside and are skipped).
  const auto all = PolygonClipper::clip(tri);
  ASSERT_EQ(all.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
  {
    EXPECT_EQ(all[i].Clip, top[i].Clip);
  }
}

TEST(PolygonClipper, HomogeneousClippingDoesNotDependOnW)
{
  // The same triangle with each corner scaled by a different w > 0 is the same triangle in
  // 3D; clipping before the division must give the same corners after it.
  const std::vector<ClipVertex> tri = { vertex(-4, 0, 0, 2, { 1, 0, 0 }),
    vertex(2, 0, 0, 1, { 0, 1, 0 }),
    vertex(0, 12, 0, 4, { 0, 0, 1 }) };
  const auto out = PolygonClipper::clip(tri);
  ASSERT_EQ(out.size(), 4u);
  const double expected[4][2] = { { -1, 1 }, { -1, 0 }, { 1, 0 }, { 1, 1 } };
  for (std::size_t i = 0; i < 4; ++i)
  {
    EXPECT_NEAR(out[i].Clip[0] / out[i].Clip[3], expected[i][0], 1e-12);
    EXPECT_NEAR(out[i].Clip[1] / out[i].Clip[3], expected[i][1], 1e-12);
    EXPECT_GT(out[i].Clip[3], 0.0);
  }
}

TEST(PolygonClipper, CornerBehindTheEyeIsCutAtTheNearPlane)
{
  // Perspective clip coordinates have w = -z_view: a corner behind the eye has w < 0.
  // Two corners in front, one behind the eye (glFrustum n = 1, f = 10 applied to the view
  // points (0, 0, -2), (0.5, 0, 1) and (-0.5, 0.5, -2)).
  const Transform proj({ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -11.0 / 9, -20.0 / 9, 0, 0, -1, 0 });
  auto projected = [&](const Vec3& p, const Vec3& color)
  {
    ClipVertex v;
    for (int r = 0; r < 4; ++r)
    {
      v.Clip[r] = proj(r, 0) * p[0] + proj(r, 1) * p[1] + proj(r, 2) * p[2] + proj(r, 3);
    }
    v.Position = p;
    v.Color = color;
    return v;
  };
  const std::vector<ClipVertex> tri = { projected({ 0, 0, -2 }, { 1, 0, 0 }),
    projected({ 0.5, 0, 1 }, { 0, 1, 0 }),
    projected({ -0.5, 0.5, -2 }, { 0, 0, 1 }) };
  EXPECT_LT(tri[1].Clip[3], 0.0);
  const auto out = PolygonClipper::clip(tri);
  ASSERT_GE(out.size(), 3u);
  for (const ClipVertex& v : out)
  {
    EXPECT_GT(v.Clip[3], 0.0);
    EXPECT_EQ(PolygonClipper::outcode(v.Clip), 0)
      << v.Clip[0] << " " << v.Clip[1] << " " << v.Clip[2] << " " << v.Clip[3];
    // The view-space position is interpolated along: the cut is at the near plane z = -1.
    EXPECT_LE(v.Position[2], -1.0 + 1e-12);
  }
}

TEST(PolygonClipper, SharedEdgesGetBitIdenticalIntersections)
{
  // Two triangles share the edge P-Q that crosses the right plane; they walk it in opposite
  // directions. The intersection is computed from the inside corner in both.
  const ClipVertex p = vertex(0.3, 0.1, 0.2, 1.0, { 1, 0, 0 });
  const ClipVertex q = vertex(1.7, 0.45, -0.3, 1.1, { 0, 1, 0 });
  const ClipVertex r = vertex(0.2, 0.9, 0.1, 1.0, { 0, 0, 1 });
  const ClipVertex s = vertex(0.4, -0.8, 0.0, 1.0, { 1, 1, 1 });
  const auto a = PolygonClipper::clipAgainst({ p, q, r }, PolygonClipper::Right);
  const auto b = PolygonClipper::clipAgainst({ q, p, s }, PolygonClipper::Right);
  auto onPlane = [](const std::vector<ClipVertex>& poly)
  {
    std::vector<Vec4> out;
    for (const ClipVertex& v : poly)
    {
      if (std::abs(v.Clip[3] - v.Clip[0]) < 1e-12)
      {
        out.push_back(v.Clip);
      }
    }
    return out;
  };
  const auto ia = onPlane(a), ib = onPlane(b);
  ASSERT_EQ(ia.size(), 2u);
  ASSERT_EQ(ib.size(), 2u);
  // The P-Q intersection appears in both, bit for bit.
  int shared = 0;
  for (const Vec4& x : ia)
  {
    for (const Vec4& y : ib)
    {
      shared += x == y ? 1 : 0;
    }
  }
  EXPECT_EQ(shared, 1);
}

TEST(PolygonClipper, TouchingAPlaneMakesNoDuplicateCorners)
{
  // C lies exactly on the top plane: nothing is cut, no corner is added.
  const std::vector<ClipVertex> tri = { vertex(-0.5, 0, 0, 1, { 1, 0, 0 }),
    vertex(0.5, 0, 0, 1, { 0, 1, 0 }),
    vertex(0, 1, 0, 1, { 0, 0, 1 }) };
  EXPECT_EQ(PolygonClipper::clipAgainst(tri, PolygonClipper::Top).size(), 3u);
  // Entirely outside: nothing left.
  const std::vector<ClipVertex> outside = { vertex(2, 0, 0, 1, { 1, 0, 0 }),
    vertex(3, 0, 0, 1, { 0, 1, 0 }),
    vertex(2, 1, 0, 1, { 0, 0, 1 }) };
  EXPECT_TRUE(PolygonClipper::clip(outside).empty());
}

TEST(PolygonClipper, SegmentsAreClippedParametrically)
{
  ClipVertex a = vertex(-3, 0, 0, 1, { 1, 0, 0 }), b = vertex(1, 0, 0, 1, { 0, 1, 0 });
  ASSERT_TRUE(PolygonClipper::clipSegment(a, b));
  expectVertex(a, -1, 0, { 0.5, 0.5, 0 });
  expectVertex(b, 1, 0, { 0, 1, 0 });
  ClipVertex c = vertex(2, 0, 0, 1, { 1, 0, 0 }), d = vertex(0, 2.5, 0, 1, { 0, 1, 0 });
  EXPECT_FALSE(PolygonClipper::clipSegment(c, d)); // passes outside the top-right corner
}
