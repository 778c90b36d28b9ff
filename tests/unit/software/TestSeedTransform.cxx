// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 1 and 3: the seed's row-vector transforms (II.2) against VTK's column-vector
// vtkTransform, and the projection into the canonical view volume against vtkCamera.
#include "pxOffAxisProjection.h"
#include "pxPerspectiveProjection.h"
#include "pxSeedTransform.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkTransform.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace parallax;

namespace
{
void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-12)
{
  EXPECT_NEAR(a[0], b[0], tol);
  EXPECT_NEAR(a[1], b[1], tol);
  EXPECT_NEAR(a[2], b[2], tol);
}

void expectSameMatrix(const Transform& a, vtkMatrix4x4* b, double tol = 1e-12)
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      EXPECT_NEAR(a(r, c), b->GetElement(r, c), tol) << r << "," << c;
    }
  }
}
} // namespace

TEST(SeedTransform, TranslationIsTheBottomRowAsPrinted)
{
  // II.2: T has (Tx, Ty, Tz, 1) as its bottom row; P' = P . T.
  const SeedTransform t = SeedTransform::translation(2, -3, 5);
  EXPECT_EQ(
    t.matrix(), (std::array<double, 16>{ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, -3, 5, 1 }));
  const Vec4 p = t.apply({ 1, 1, 1, 1 });
  EXPECT_EQ(p, (Vec4{ 3, -2, 6, 1 }));
  // The same as the column-vector Transform written for row vectors.
  EXPECT_EQ(t.matrix(), Transform::translation({ 2, -3, 5 }).seedMatrix());
}

TEST(SeedTransform, RotationsAreTheTransposedColumnMatrices)
{
  // Rz(90) for row vectors: (1, 0, 0) . R = (0, 1, 0), so R's first ROW is (0, 1, 0).
  const SeedTransform rz = SeedTransform::rotationZ(90);
  EXPECT_NEAR(rz(0, 1), 1.0, 1e-15);
  EXPECT_NEAR(rz(1, 0), -1.0, 1e-15);
  expectNear(rz.applyPoint({ 1, 0, 0 }), { 0, 1, 0 });
  expectNear(SeedTransform::rotationX(90).applyPoint({ 0, 1, 0 }), { 0, 0, 1 });
  expectNear(SeedTransform::rotationY(90).applyPoint({ 0, 0, 1 }), { 1, 0, 0 });
}

TEST(SeedTransform, ChainsAgreeWithVtkTransformOnRandomPoints)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3), a(-180, 180), s(0.2, 3);
  for (int trial = 0; trial < 50; ++trial)
  {
    const double sx = s(rng), sy = s(rng), sz = s(rng);
    const double ax = a(rng), ay = a(rng), az = a(rng);
    const double tx = u(rng), ty = u(rng), tz = u(rng);
    // Seed reading order: scale first, then rotate about x, y, z, then translate.
    const SeedTransform chain = SeedTransform::scaling(sx, sy, sz)
                                  .then(SeedTransform::rotationX(ax))
                                  .then(SeedTransform::rotationY(ay))
                                  .then(SeedTransform::rotationZ(az))
                                  .then(SeedTransform::translation(tx, ty, tz));
    // VTK: column vectors; PostMultiply makes each call apply after the previous ones.
    vtkNew<vtkTransform> vtk;
    vtk->PostMultiply();
    vtk->Scale(sx, sy, sz);
    vtk->RotateX(ax);
    vtk->RotateY(ay);
    vtk->RotateZ(az);
    vtk->Translate(tx, ty, tz);
    for (int k = 0; k < 5; ++k)
    {
      const Vec3 p{ u(rng), u(rng), u(rng) };
      double q[3];
      vtk->TransformPoint(p.data(), q);
      expectNear(chain.applyPoint(p), { q[0], q[1], q[2] }, 1e-11);
      expectNear(Transform::applyRowVector(p, chain.matrix()), { q[0], q[1], q[2] }, 1e-11);
    }
    // Its column-vector form is VTK's matrix (the seed matrix is the transpose).
    expectSameMatrix(chain.toTransform(), vtk->GetMatrix(), 1e-12);
  }
}

TEST(SeedTransform, ThenIsTheReversedColumnProduct)
{
  const Transform a = Transform::fromTRS({ 1, 2, 3 }, { 10, 20, 30 }, { 1, 2, 3 });
  const Transform b = Transform::fromTRS({ -2, 0, 1 }, { 45, 0, -60 }, { 0.5, 0.5, 2 });
  const SeedTransform ab = SeedTransform::fromTransform(a).then(SeedTransform::fromTransform(b));
  EXPECT_TRUE(ab.toTransform().isApprox(b * a, 1e-12));
}

TEST(SeedTransform, NormalMatrixKeepsNormalsPerpendicularUnderUnevenScale)
{
  const SeedTransform m = SeedTransform::scaling(1, 4, 0.5)
                            .then(SeedTransform::rotationZ(30))
                            .then(SeedTransform::translation(1, 1, 1));
  // The plane x + y + z = 0: normal (1,1,1), tangents (1,-1,0) and (0,1,-1).
  const Vec3 n = m.normalMatrix().applyDirection({ 1, 1, 1 });
  for (const Vec3& t : { Vec3{ 1, -1, 0 }, Vec3{ 0, 1, -1 } })
  {
    const Vec3 tt = m.applyDirection(t);
    EXPECT_NEAR(n[0] * tt[0] + n[1] * tt[1] + n[2] * tt[2], 0.0, 1e-12);
  }
}

TEST(SeedTransform, SimpleCentralProjectionOfII5)
{
  // II.5: (X, Y, Z, w) = (x, y, z, 1) . T_proj, w = z / d, so x_s = x d / z.
  const double d = 2.0;
  const SeedTransform proj({ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1 / d, 0, 0, 0, 0 });
  const Vec4 h = proj.apply({ 3, -1, 4, 1 });
  EXPECT_DOUBLE_EQ(h[3], 2.0);
  expectNear(proj.applyPoint({ 3, -1, 4 }), { 3 * d / 4, -1 * d / 4, d });
  EXPECT_EQ(proj.matrix(), OffAxisProjection::simpleCentralSeedMatrix(d));
}

TEST(PerspectiveProjection, LookAtAndSymmetricMatchVtkCamera)
{
  vtkNew<vtkCamera> cam;
  cam->SetPosition(3.3, 2.1, 5.8);
  cam->SetFocalPoint(0.3, -0.2, -0.2);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(30);
  cam->OrthogonalizeViewUp();
  cam->SetClippingRange(0.5, 20);
  const Transform view =
    PerspectiveProjection::lookAt({ 3.3, 2.1, 5.8 }, { 0.3, -0.2, -0.2 }, { 0, 1, 0 });
  expectSameMatrix(view, cam->GetModelViewTransformMatrix(), 1e-12);
  const double aspect = 1280.0 / 720.0;
  const Transform proj = PerspectiveProjection::symmetric(30, aspect, 0.5, 20);
  expectSameMatrix(proj, cam->GetProjectionTransformMatrix(aspect, -1, 1), 1e-12);
}

TEST(PerspectiveProjection, FrustumCornersGoToTheCanonicalCube)
{
  const Transform p = PerspectiveProjection::frustum(-0.3, 0.5, -0.2, 0.4, 1.0, 10.0);
  auto ndc = [&](const Vec3& v) { return p.applyPoint(v); };
  expectNear(ndc({ -0.3, -0.2, -1.0 }), { -1, -1, -1 });
  expectNear(ndc({ 0.5, 0.4, -1.0 }), { 1, 1, -1 });
  expectNear(ndc({ 5.0, 4.0, -10.0 }), { 1, 1, 1 }, 1e-12);
  expectNear(PerspectiveProjection::centreOfProjection(p), { 0, 0, 0 });
  const WindowPoint w = PerspectiveProjection::toWindow({ 2.0, 2.0, -2.0, 2.0 }, 200, 100);
  EXPECT_DOUBLE_EQ(w.X, 200.0);
  EXPECT_DOUBLE_EQ(w.Y, 100.0);
  EXPECT_DOUBLE_EQ(w.Depth, 0.0);
}

TEST(PerspectiveProjection, KooimaProjectionIsAFrustumWithItsExtents)
{
  Screen s; // 0.52 m x 0.32 m at z = 0, facing +z
  const EyeProjection e = OffAxisProjection::kooima(s, { 0.1, 0.05, 0.6 }, 0.1, 10.0);
  const Frustum& f = e.Extents;
  EXPECT_TRUE(e.Projection.isApprox(
    PerspectiveProjection::frustum(f.Left, f.Right, f.Bottom, f.Top, f.Near, f.Far), 1e-12));
  expectNear(PerspectiveProjection::centreOfProjection(e.Projection), { 0, 0, 0 }, 1e-12);
  // An off-axis frustum's centre of projection is still the origin; a shifted one is not.
  const Transform shifted = e.Projection * Transform::translation({ -1, 2, 3 });
  expectNear(PerspectiveProjection::centreOfProjection(shifted), { 1, -2, -3 }, 1e-9);
}
