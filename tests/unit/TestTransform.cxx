// SPDX-License-Identifier: GPL-3.0-or-later
// Transform conventions: VTK's column vectors against the seed's row vectors (lecture II.2).
#include "pxError.h"
#include "pxTransform.h"

#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkTransform.h>

#include <gtest/gtest.h>

#include <cmath>

using parallax::Transform;
using parallax::Vec3;

namespace
{
void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-12)
{
  EXPECT_NEAR(a[0], b[0], tol);
  EXPECT_NEAR(a[1], b[1], tol);
  EXPECT_NEAR(a[2], b[2], tol);
}
} // namespace

TEST(Transform, SeedTranslationMatrixHasTranslationInBottomRow)
{
  // The seed, II.2: P' = P . T with T = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[Tx,Ty,Tz,1]].
  const std::array<double, 16> seedT = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, -3, 5, 1 };
  const Vec3 p{ 1, 1, 1 };
  expectNear(Transform::applyRowVector(p, seedT), { 3, -2, 6 });
  const Transform t = Transform::fromSeedMatrix(seedT);
  EXPECT_DOUBLE_EQ(t(0, 3), 2.0);
  EXPECT_DOUBLE_EQ(t(1, 3), -3.0);
  EXPECT_DOUBLE_EQ(t(2, 3), 5.0);
  expectNear(t.applyPoint(p), { 3, -2, 6 });
  EXPECT_EQ(t.seedMatrix(), seedT);
}

TEST(Transform, SeedChainOrderIsReversedInColumnConvention)
{
  // P . M1 . M2 (M1 first) == M2_col * M1_col applied to P.
  const Transform rot = Transform::rotation(90.0, { 0, 0, 1 });
  const Transform move = Transform::translation({ 1, 0, 0 });
  const auto m1 = rot.seedMatrix(), m2 = move.seedMatrix();
  const Vec3 p{ 1, 0, 0 };
  const Vec3 viaSeed = Transform::applyRowVector(Transform::applyRowVector(p, m1), m2);
  expectNear(viaSeed, { 1, 1, 0 });
  expectNear((move * rot).applyPoint(p), viaSeed);
}

TEST(Transform, RotationMatchesVtkTransform)
{
  vtkNew<vtkTransform> ref;
  ref->PostMultiply();
  ref->RotateX(10.0);
  ref->RotateY(-35.0);
  ref->RotateZ(72.0);
  ref->Translate(0.5, -2.0, 3.0);
  const Transform ours = Transform::fromTRS({ 0.5, -2.0, 3.0 }, { 10.0, -35.0, 72.0 }, { 1, 1, 1 });
  EXPECT_TRUE(ours.isApprox(Transform::fromVtk(ref->GetMatrix()), 1e-12));
}

TEST(Transform, TrsMatchesVtkActorOrder)
{
  // Our documented order T * Rz * Ry * Rx * S (X rotation first) against an explicit
  // vtkTransform built step by step, with a non-uniform scale.
  vtkNew<vtkTransform> ref;
  ref->PostMultiply();
  ref->Scale(2.0, 0.5, 3.0);
  ref->RotateX(30.0);
  ref->RotateY(45.0);
  ref->RotateZ(60.0);
  ref->Translate(1, 2, 3);
  const Transform ours = Transform::fromTRS({ 1, 2, 3 }, { 30, 45, 60 }, { 2.0, 0.5, 3.0 });
  EXPECT_TRUE(ours.isApprox(Transform::fromVtk(ref->GetMatrix()), 1e-12));
}

TEST(Transform, InverseAndIdentity)
{
  const Transform t = Transform::fromTRS({ 1, -2, 3 }, { 20, 30, 40 }, { 2, 3, 4 });
  EXPECT_TRUE((t * t.inverse()).isIdentity(1e-12));
  EXPECT_TRUE((t.inverse() * t).isIdentity(1e-12));
  EXPECT_THROW(Transform::scale({ 0, 1, 1 }).inverse(), parallax::Error);
  EXPECT_THROW(Transform::rotation(10.0, { 0, 0, 0 }), parallax::Error);
}

TEST(Transform, RotationIsRightHanded)
{
  // +90 degrees about Z takes +X to +Y.
  expectNear(Transform::rotation(90.0, { 0, 0, 1 }).applyPoint({ 1, 0, 0 }), { 0, 1, 0 });
  // Directions ignore translation.
  const Transform t = Transform::translation({ 5, 5, 5 }) * Transform::rotation(90.0, { 1, 0, 0 });
  expectNear(t.applyDirection({ 0, 1, 0 }), { 0, 0, 1 });
}

TEST(Transform, VtkRoundTrip)
{
  const Transform t = Transform::fromTRS({ 1, 2, 3 }, { 4, 5, 6 }, { 7, 8, 9 });
  vtkNew<vtkMatrix4x4> m;
  t.toVtk(m);
  EXPECT_EQ(Transform::fromVtk(m), t);
  // vtkMatrix4x4 uses column vectors too: element (0,3) is the x translation.
  EXPECT_DOUBLE_EQ(m->GetElement(0, 3), 1.0);
}
