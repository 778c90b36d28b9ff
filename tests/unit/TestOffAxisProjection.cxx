// SPDX-License-Identifier: GPL-3.0-or-later
// Viewer-centred projection: Kooima (2008) against the seed's six-step construction (II.6.4),
// and the geometric facts a correct stereo projection must satisfy (references.md, sec. 1).
#include "pxDisplayConfiguration.h"
#include "pxError.h"
#include "pxHeadPose.h"
#include "pxOffAxisProjection.h"
#include "pxPerception.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace parallax;

namespace
{
Vec3 lerp(const Vec3& a, const Vec3& b, double t)
{
  return { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) };
}

Vec3 along(const Vec3& p, const Vec3& dir, double s)
{
  return { p[0] + s * dir[0], p[1] + s * dir[1], p[2] + s * dir[2] };
}

/** A random rectangular screen: random centre, orientation, size. */
Screen randomScreen(std::mt19937& rng)
{
  std::uniform_real_distribution<double> pos(-2.0, 2.0), size(0.2, 3.0), angle(-180.0, 180.0);
  const Transform r = Transform::rotation(angle(rng), { 0, 1, 0 }) *
                      Transform::rotation(angle(rng) / 2, { 1, 0, 0 }) *
                      Transform::rotation(angle(rng), { 0, 0, 1 });
  const Vec3 c{ pos(rng), pos(rng), pos(rng) };
  const double w = size(rng), h = size(rng);
  Screen s;
  s.LowerLeft = r.applyPoint({ -w / 2, -h / 2, 0 });
  s.LowerRight = r.applyPoint({ w / 2, -h / 2, 0 });
  s.UpperLeft = r.applyPoint({ -w / 2, h / 2, 0 });
  for (Vec3* p : { &s.LowerLeft, &s.LowerRight, &s.UpperLeft })
  {
    *p = { (*p)[0] + c[0], (*p)[1] + c[1], (*p)[2] + c[2] };
  }
  return s;
}

Vec3 randomEyeInFront(const Screen& s, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-0.8, 1.8), d(0.1, 3.0);
  // Anywhere in front, also far outside the window's footprint (strongly oblique views).
  const Vec3 onPlane = lerp(
    lerp(s.LowerLeft, s.LowerRight, u(rng)), lerp(s.UpperLeft, s.upperRight(), u(rng)), u(rng));
  return along(onPlane, s.normal(), d(rng));
}
} // namespace

TEST(OffAxis, KooimaAndSixStepsAgreeOnRandomScreensAndEyes)
{
  std::mt19937 rng(20261212);
  double worst = 0.0;
  for (int i = 0; i < 500; ++i)
  {
    const Screen s = randomScreen(rng);
    const Vec3 eye = randomEyeInFront(s, rng);
    const double n = 0.01 + 0.05 * (i % 7), f = 10.0 + i;
    const Transform k = OffAxisProjection::kooima(s, eye, n, f).viewProjection();
    // The six steps in a frame centred on the window (the printed case) ...
    const Transform centred = OffAxisProjection::sixStep(s, eye, n, f, s.centre());
    // ... and in a frame with its origin at the lower-left corner (the general case).
    const Transform corner = OffAxisProjection::sixStep(s, eye, n, f, s.LowerLeft);
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        const double scale = std::max(1.0, std::abs(k(r, c)));
        worst = std::max(worst, std::abs(k(r, c) - centred(r, c)) / scale);
        worst = std::max(worst, std::abs(k(r, c) - corner(r, c)) / scale);
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(OffAxis, SixStepsForACentredWindowEqualThePrintedProduct)
{
  // The seed's printed final matrix (II.6.4), valid for left = -right, bottom = -top.
  const double ex = 0.1, ey = 0.05, ez = 0.6, w = 0.52, h = 0.32;
  const double l = -w / 2, r = w / 2, b = -h / 2, t = h / 2, nearZ = 0.5, farZ = -5.0;
  const std::array<double, 16> printed = { 2 * ez / (r - l),
    0,
    0,
    0, //
    0,
    2 * ez / (t - b),
    0,
    0, //
    -(2 * ex + r + l) / (r - l),
    -(2 * ey + t + b) / (t - b),
    (2 * ez - farZ - nearZ) / (farZ - nearZ),
    -1,
    -(r + l) / (r - l) * ez,
    -(t + b) / (t - b) * ez,
    (-ez * (2 * ez - farZ - nearZ) + 2 * (farZ - ez) * (nearZ - ez)) / (farZ - nearZ),
    ez };
  const auto built = OffAxisProjection::sixStepSeedMatrix({ ex, ey, ez }, w, h, 0, 0, nearZ, farZ);
  for (int i = 0; i < 16; ++i)
  {
    EXPECT_NEAR(built[i], printed[i], 1e-12) << "element " << i;
  }
}

TEST(OffAxis, TheSixStepsDoWhatTheSeedSays)
{
  const Vec3 e{ 0.1, 0.05, 0.6 };
  const auto steps = OffAxisProjection::sixSteps(e, 0.52, 0.32, 0, 0, 0.5, -5.0);
  // Step 1: the eye goes onto the z axis; points on the window plane (z = 0) stay.
  const Vec3 eye1 = Transform::applyRowVector(e, steps[0]);
  EXPECT_NEAR(eye1[0], 0.0, 1e-15);
  EXPECT_NEAR(eye1[1], 0.0, 1e-15);
  const Vec3 onWindow = Transform::applyRowVector({ 0.2, -0.1, 0.0 }, steps[0]);
  EXPECT_DOUBLE_EQ(onWindow[0], 0.2);
  // Step 2: the eye to the origin.
  const Vec3 eye2 = Transform::applyRowVector(eye1, steps[1]);
  EXPECT_NEAR(eye2[2], 0.0, 1e-15);
}

TEST(OffAxis, ScreenCornersMapToNdcCorners)
{
  Screen s;
  const Vec3 eye{ 0.13, -0.04, 0.55 };
  const EyeProjection p = OffAxisProjection::kooima(s, eye, 0.05, 100.0);
  const Vec3 ll = p.ndc(s.LowerLeft), lr = p.ndc(s.LowerRight), ul = p.ndc(s.UpperLeft),
             ur = p.ndc(s.upperRight());
  EXPECT_NEAR(ll[0], -1, 1e-12);
  EXPECT_NEAR(ll[1], -1, 1e-12);
  EXPECT_NEAR(lr[0], 1, 1e-12);
  EXPECT_NEAR(lr[1], -1, 1e-12);
  EXPECT_NEAR(ul[0], -1, 1e-12);
  EXPECT_NEAR(ul[1], 1, 1e-12);
  EXPECT_NEAR(ur[0], 1, 1e-12);
  EXPECT_NEAR(ur[1], 1, 1e-12);
  // Near plane at z_ndc = -1, far plane at +1 (OpenGL clip space).
  const Vec3 n = p.ndc(along(eye, s.normal(), -0.05));
  const Vec3 f = p.ndc(along(eye, s.normal(), -100.0));
  EXPECT_NEAR(n[2], -1.0, 1e-9);
  EXPECT_NEAR(f[2], 1.0, 1e-9);
}

TEST(OffAxis, ParallaxIsZeroOnTheScreenCrossedInFrontUncrossedBehind)
{
  Screen s; // faces +z, centred on the origin
  HeadPose head;
  head.Position = { 0.05, 0.02, 0.6 };
  const double ipd = 0.064;
  const auto left = OffAxisProjection::kooima(s, head.eye(Eye::Left, ipd), 0.05, 100.0);
  const auto right = OffAxisProjection::kooima(s, head.eye(Eye::Right, ipd), 0.05, 100.0);
  // NDC x to metres on the screen: x_screen = ndc * width / 2.
  auto disparity = [&](const Vec3& p)
  { return (right.ndc(p)[0] - left.ndc(p)[0]) * s.width() / 2; };
  EXPECT_NEAR(disparity({ 0.1, 0.05, 0.0 }), 0.0, 1e-14);
  EXPECT_LT(disparity({ 0.1, 0.05, 0.2 }), 0.0) << "in front: crossed (right image left of left)";
  EXPECT_GT(disparity({ 0.1, 0.05, -0.5 }), 0.0) << "behind: uncrossed";
  // Similar triangles: a point at depth z (towards the viewer) has disparity
  // ipd * (-z) / (D - z) with D the eye's distance from the screen.
  const double z = 0.2, D = 0.6;
  EXPECT_NEAR(disparity({ 0.1, 0.05, z }), -ipd * z / (D - z), 1e-12);
}

TEST(OffAxis, PointOnASharedCaveEdgeLandsOnTheSamePhysicalSpot)
{
  const auto cave = DisplayConfiguration::load(std::string(PARALLAX_DISPLAYS_DIR) + "/cave4.json");
  const Screen& front = cave.Screens[0];
  const Screen& left = cave.Screens[1];
  HeadPose head;
  head.Position = { 0.3, 1.7, 0.2 };
  head.Yaw = 25;
  const Vec3 eye = head.eye(Eye::Left, cave.Ipd);
  const auto pf = OffAxisProjection::kooima(front, eye, cave.Near, cave.Far);
  const auto pl = OffAxisProjection::kooima(left, eye, cave.Near, cave.Far);
  // A virtual point beyond the front-left edge, along a ray that passes through that edge.
  const Vec3 edgePoint{ -1.5, 1.2, -1.5 };
  const Vec3 dir{ edgePoint[0] - eye[0], edgePoint[1] - eye[1], edgePoint[2] - eye[2] };
  const Vec3 virtualPoint = along(eye, dir, 1.7);
  const Vec3 nf = pf.ndc(virtualPoint), nl = pl.ndc(virtualPoint);
  // Both walls show it exactly at the edge: right border of the left wall (x = +1) and
  // left border of the front wall (x = -1), at the same height on both.
  EXPECT_NEAR(nf[0], -1.0, 1e-12);
  EXPECT_NEAR(nl[0], 1.0, 1e-12);
  const double heightFront = (nf[1] + 1) / 2 * front.height();
  const double heightLeft = (nl[1] + 1) / 2 * left.height();
  EXPECT_NEAR(heightFront, heightLeft, 1e-12);
  EXPECT_NEAR(heightFront, 1.2, 1e-12);
}

TEST(OffAxis, MovingHeadKeepsTheImageOnTheRayFromTheEye)
{
  // For any head position the displayed point lies where the ray eye -> virtual point
  // crosses the screen: the virtual point stays put in the room when the head moves.
  Screen s;
  const Vec3 p{ 0.05, 0.03, -0.3 };
  for (double x : { -0.3, 0.0, 0.25 })
  {
    const Vec3 eye{ x, 0.1, 0.7 };
    const auto proj = OffAxisProjection::kooima(s, eye, 0.05, 100.0);
    const Vec3 ndc = proj.ndc(p);
    const double t = eye[2] / (eye[2] - p[2]); // ray parameter where z = 0
    const double xs = eye[0] + t * (p[0] - eye[0]), ys = eye[1] + t * (p[1] - eye[1]);
    EXPECT_NEAR(ndc[0] * s.width() / 2, xs, 1e-12);
    EXPECT_NEAR(ndc[1] * s.height() / 2, ys, 1e-12);
  }
}

TEST(OffAxis, EyeBehindTheScreenIsAnError)
{
  Screen s;
  EXPECT_THROW(OffAxisProjection::kooima(s, { 0, 0, -0.5 }, 0.05, 100.0), Error);
  EXPECT_THROW(OffAxisProjection::kooima(s, { 0, 0, 0.0 }, 0.05, 100.0), Error);
  EXPECT_THROW(OffAxisProjection::kooima(s, { 0, 0, 0.5 }, 0.5, 0.1), Error);
}

TEST(OffAxis, SimpleCentralProjection)
{
  // II.5: x_s = x_v d / z_v.
  const double d = 2.0;
  const Vec3 ps =
    Transform::applyRowVector({ 3.0, -1.0, 4.0 }, OffAxisProjection::simpleCentralSeedMatrix(d));
  EXPECT_DOUBLE_EQ(ps[0], 3.0 * d / 4.0);
  EXPECT_DOUBLE_EQ(ps[1], -1.0 * d / 4.0);
  EXPECT_DOUBLE_EQ(ps[2], d); // every point lands on the screen z = d
}

TEST(HeadPose, EyesAndOrientation)
{
  HeadPose h;
  h.Position = { 1, 1.7, 2 };
  const Vec3 l = h.eye(Eye::Left, 0.064), r = h.eye(Eye::Right, 0.064);
  EXPECT_NEAR(l[0], 1 - 0.032, 1e-15);
  EXPECT_NEAR(r[0], 1 + 0.032, 1e-15);
  // Yaw +90 about +y: the head looks along -x, its right is -z.
  h.Yaw = 90;
  const Vec3 r90 = h.eye(Eye::Right, 0.064);
  EXPECT_NEAR(r90[0], 1.0, 1e-12);
  EXPECT_NEAR(r90[2], 2 - 0.032, 1e-12);
  // Pitch after yaw is about the turned x axis: the eye axis (head x) stays horizontal.
  h.Pitch = 30;
  EXPECT_NEAR(h.eye(Eye::Right, 0.064)[1], 1.7, 1e-12);
  // Roll tilts the eye axis.
  h.Roll = 90;
  EXPECT_NEAR(h.eye(Eye::Right, 0.064)[1], 1.7 + 0.032 * std::cos(30 * M_PI / 180), 1e-12);
  const HeadPose parsed = HeadPose::parse("0.1,1.6,0.5,10,-5,2");
  EXPECT_DOUBLE_EQ(parsed.Yaw, 10);
  EXPECT_DOUBLE_EQ(parsed.Roll, 2);
  EXPECT_THROW(HeadPose::parse("1,2"), Error);
  EXPECT_THROW(HeadPose::parse("1,a,2"), Error);
}

TEST(Perception, TheRightHeadSeesThePointWhereItWasMeant)
{
  const Screen s;
  const Vec3 l{ -0.032, 0.01, 0.6 }, r{ 0.032, 0.01, 0.6 };
  for (const Vec3& p : { Vec3{ 0.05, 0.02, -0.4 }, Vec3{ -0.1, 0.03, 0.25 }, Vec3{ 0, 0, 0 } })
  {
    const auto res = Perception::perceive(s, l, r, l, r, p);
    ASSERT_TRUE(res.Valid);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(res.Perceived[k], p[k], 1e-12);
    }
    EXPECT_NEAR(res.Gap, 0.0, 1e-12);
  }
}

TEST(Perception, SidewaysHeadMovementShiftsPointsByDeltaTimesDepthOverDistance)
{
  // Screen z = 0, assumed eyes at (+-e, 0, D), true eyes moved sideways by delta: a point at
  // depth z (towards the viewer) is perceived delta * z / D further along x, at the same depth
  // (objects in front follow the viewer, objects behind move against them).
  const Screen s;
  const double e = 0.032, D = 0.6, delta = 0.1;
  const auto curve = Perception::curve(
    s, { -e, 0, D }, { e, 0, D }, { -e + delta, 0, D }, { e + delta, 0, D }, 1.0, 0.5, 31);
  ASSERT_EQ(curve.size(), 31u);
  for (const auto& sample : curve)
  {
    EXPECT_NEAR(sample.DeviationX, delta * sample.Distance / D, 1e-12) << sample.Distance;
    EXPECT_NEAR(sample.DeviationZ, 0.0, 1e-12);
    EXPECT_NEAR(sample.DeviationY, 0.0, 1e-12);
  }
}
